// An SPPM hit point (visible point): where one pixel's eye ray first meets a
// diffuse surface in one iteration (Section 3: "hit points are stored on
// non-specular surfaces"), with what Eq. (3) needs to weigh a photon there.
#pragma once

#include <cstdint>

#include "math/rgb.h"
#include "math/vec3.h"

namespace ps {

struct HitPoint {
  Vec3 p;            // x_i, world position
  Vec3 n;            // unit geometric normal turned to the eye's side
  Rgb beta;          // eye-path throughput up to x_i (specular bounces, roulette)
  uint32_t material = 0;
  int32_t pixel = 0;  // y * width + x
};

}  // namespace ps
