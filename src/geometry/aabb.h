// Axis-aligned bounding boxes and the robust ray-box slab test (pbrt-v3
// section 3.9.2, "Robust ray-bounds intersection").
#pragma once

#include <algorithm>

#include "geometry/ray.h"
#include "math/vec3.h"

namespace ps {

struct Aabb {
  // corner[0] is the minimum, corner[1] the maximum: an array, so that the
  // slab test can pick the near corner of each axis by the ray's sign as an
  // index instead of a branch. Empty (min > max): the first point grown
  // into it becomes the box.
  Vec3 corner[2] = {{kInfinity, kInfinity, kInfinity}, {-kInfinity, -kInfinity, -kInfinity}};

  const Vec3& lo() const { return corner[0]; }
  const Vec3& hi() const { return corner[1]; }
  void grow(const Vec3& p) {
    corner[0] = min(corner[0], p);
    corner[1] = max(corner[1], p);
  }
  void grow(const Aabb& b) {
    corner[0] = min(corner[0], b.corner[0]);
    corner[1] = max(corner[1], b.corner[1]);
  }
  bool empty() const { return lo().x > hi().x || lo().y > hi().y || lo().z > hi().z; }
  Vec3 extent() const { return empty() ? Vec3() : hi() - lo(); }
  // Halves first so that boxes near the float range do not overflow.
  Vec3 center() const { return lo() * Real(0.5) + hi() * Real(0.5); }
  Real surface_area() const {
    Vec3 e = extent();
    return 2 * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
};

// What the slab test needs from a ray, computed once per ray.
struct SlabRay {
  Vec3 o;
  Vec3 inv_d;      // 1/d per axis: +-inf for a zero component
  int is_neg[3];   // 1 when the direction is negative on the axis (-0 counts): the near corner

  explicit SlabRay(const Ray& ray) : o(ray.o), inv_d(1 / ray.d.x, 1 / ray.d.y, 1 / ray.d.z) {
    is_neg[0] = inv_d.x < 0;
    is_neg[1] = inv_d.y < 0;
    is_neg[2] = inv_d.z < 0;
  }
};

// Far slab distances are scaled up by 1 + 2 gamma(3): the computed near and
// far distances each carry a relative error of at most gamma(3) (one
// subtraction, one multiplication, rounding of 1/d), so the scaling keeps a
// ray that grazes the box from being rejected (pbrt-v3 section 3.9.2).
constexpr Real kSlabFarScale = 1 + 2 * gamma(3);

// True when the ray's segment [tmin, tmax] (both inclusive) overlaps the
// box: the intersection of the three slab intervals with [tmin, tmax] is
// not empty. Branch-free (min/max), since the outcome is hard to predict.
// A zero direction component gives 0 * inf = NaN when the origin lies on
// the slab's plane; std::max(t0, x) and std::min(t1, x) keep t0 / t1 when x
// is NaN, so such a slab leaves the interval unchanged (it does not
// constrain the ray), which is the conservative answer. *entry receives
// the start of that intersection, max(tmin, the near slab distances). The
// BVH's SSE test (geometry/bvh_wide_slab.h) makes these operations lane by
// lane and is tested against this one.
inline bool slab_test(const Aabb& b, const SlabRay& r, Real tmin, Real tmax, Real* entry) {
  const Vec3& near_x = b.corner[r.is_neg[0]];
  const Vec3& far_x = b.corner[1 - r.is_neg[0]];
  const Vec3& near_y = b.corner[r.is_neg[1]];
  const Vec3& far_y = b.corner[1 - r.is_neg[1]];
  const Vec3& near_z = b.corner[r.is_neg[2]];
  const Vec3& far_z = b.corner[1 - r.is_neg[2]];
  Real t0 = tmin, t1 = tmax;
  t0 = std::max(t0, (near_x.x - r.o.x) * r.inv_d.x);
  t0 = std::max(t0, (near_y.y - r.o.y) * r.inv_d.y);
  t0 = std::max(t0, (near_z.z - r.o.z) * r.inv_d.z);
  t1 = std::min(t1, (far_x.x - r.o.x) * r.inv_d.x * kSlabFarScale);
  t1 = std::min(t1, (far_y.y - r.o.y) * r.inv_d.y * kSlabFarScale);
  t1 = std::min(t1, (far_z.z - r.o.z) * r.inv_d.z * kSlabFarScale);
  *entry = t0;
  return t0 <= t1;
}

inline bool slab_test(const Aabb& b, const SlabRay& r, Real tmin, Real tmax) {
  Real entry;
  return slab_test(b, r, tmin, tmax, &entry);
}

}  // namespace ps
