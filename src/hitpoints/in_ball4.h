// The kd-tree's in_ball() (hitpoints/hit_point_kdtree.h) for four points at
// once, one point per SSE lane: lane by lane the same float operations in
// the same order (q - p, then (dx dx + dy dy) + dz dz <= r r), so the same
// answers bit for bit. SSE2 is part of every x86-64 CPU and the build uses
// no -march flag, so neither side is contracted into FMA (see
// geometry/bvh_wide_slab.h). A NaN coordinate leaves its lane out.
#pragma once

#if !defined(__SSE2__)
#error "in_ball4.h needs SSE2 (every x86-64 CPU has it); no scalar fallback is kept"
#endif

#include <emmintrin.h>

#include <type_traits>

#include "math/vec3.h"

namespace ps {

static_assert(std::is_same_v<Real, float>, "in_ball4 computes in float lanes, as in_ball in Real");

// q and r * r in all four lanes, computed once per query.
struct Ball4 {
  __m128 qx, qy, qz, r2;

  Ball4(const Vec3& q, Real r)
      : qx(_mm_set1_ps(q.x)), qy(_mm_set1_ps(q.y)), qz(_mm_set1_ps(q.z)), r2(_mm_set1_ps(r * r)) {}
};

// length_squared(q - p) of the four points, as in_ball computes it.
inline __m128 squared_distances4(const Ball4& b, const float* x, const float* y, const float* z) {
  const __m128 dx = _mm_sub_ps(b.qx, _mm_loadu_ps(x));
  const __m128 dy = _mm_sub_ps(b.qy, _mm_loadu_ps(y));
  const __m128 dz = _mm_sub_ps(b.qz, _mm_loadu_ps(z));
  return _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
}

// Bit i set when in_ball(q, (x[i], y[i], z[i]), r).
inline int in_ball4(const Ball4& b, const float* x, const float* y, const float* z) {
  return _mm_movemask_ps(_mm_cmple_ps(squared_distances4(b, x, y, z), b.r2));
}

// Bit i set when in_ball(q, (x[i], y[i], z[i]), r[i]): each point its own
// radius (an SPPM gather radius), r[i] * r[i] in float as in_ball's r * r;
// b's own r is not used.
inline int in_ball4_own_radii(const Ball4& b, const float* x, const float* y, const float* z, const float* r) {
  const __m128 radii = _mm_loadu_ps(r);
  return _mm_movemask_ps(_mm_cmple_ps(squared_distances4(b, x, y, z), _mm_mul_ps(radii, radii)));
}

}  // namespace ps
