// An image of one value in every pixel and channel, for the comparison
// tests' images made by hand.
#pragma once

#include "image/image.h"

namespace ps::testing {

inline Image constant_image(int w, int h, float v) {
  Image image(w, h);
  for (float& x : image.rgb) x = v;
  return image;
}

}  // namespace ps::testing
