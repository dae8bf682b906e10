// A ray-triangle hit with the conservative error bound of its position.
#pragma once

#include <cstdint>

#include "math/vec3.h"

namespace ps {

struct Hit {
  Real t = kInfinity;   // ray parameter of the hit
  int32_t triangle = -1;  // triangle number (notes/formats.md), -1: miss
  Real b0 = 0, b1 = 0, b2 = 0;  // barycentrics of the hit on the triangle
  Vec3 p;               // hit position from the barycentrics
  Vec3 p_error;         // absolute error bound of p, per axis (pbrt 3.9.4)
  Vec3 ng;              // unit geometric normal, from the triangle's winding (front side)

  bool found() const { return triangle >= 0; }
};

}  // namespace ps
