// Small helpers the ray and triangle tests share: a ray from its four
// fields, and a float's bits (for bit-for-bit comparisons).
#pragma once

#include <cstdint>
#include <cstring>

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

inline uint32_t bits(Real v) {
  uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

}  // namespace ps::test
