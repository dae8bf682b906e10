// A helper the ray and triangle tests share: a ray from its four fields.
// (A float's bits for bit-for-bit comparisons: math/real.h's real_to_bits.)
#pragma once

#include "geometry/ray.h"
#include "math/real.h"

namespace ps::test {

inline Ray make_ray(const Vec3& o, const Vec3& d, Real tmin = 0, Real tmax = kInfinity) {
  Ray r;
  r.o = o;
  r.d = d;
  r.tmin = tmin;
  r.tmax = tmax;
  return r;
}

}  // namespace ps::test
