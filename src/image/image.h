// A linear RGB float image, row-major from the top-left pixel, with the
// run metadata (key, value) that the EXR header carries and, for a
// path-traced image, the standard error of every value.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace ps {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;  // 3 * width * height
  // The standard error of each value's mean, laid out as rgb, or empty
  // (an image without a noise estimate; notes/formats.md).
  std::vector<float> sigma;
  std::vector<std::pair<std::string, std::string>> metadata;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(size_t(3) * size_t(w) * size_t(h), 0.0f) {}

  float* pixel(int x, int y) { return &rgb[3 * (size_t(y) * size_t(width) + size_t(x))]; }
  const float* pixel(int x, int y) const { return &rgb[3 * (size_t(y) * size_t(width) + size_t(x))]; }
};

}  // namespace ps
