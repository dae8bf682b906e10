// The slab test of a wide node's child boxes at once, one box per SSE
// lane, 4 lanes at a time: lane by lane the same operations, in the same
// order, as the scalar slab_test of geometry/aabb.h, so the same
// conservative answers (the far distances scaled by kSlabFarScale, a NaN
// slab leaving the interval as it was). SSE2 is part of every x86-64 CPU,
// so the build needs no -march flag (one would also let the compiler
// contract a * b + c into FMA and change bits elsewhere).
#pragma once

#if !defined(__SSE2__)
#error "bvh_wide_slab.h needs SSE2 (every x86-64 CPU has it); no scalar fallback is kept"
#endif

#include <emmintrin.h>

#include <cstddef>

#include "geometry/aabb.h"
#include "geometry/bvh_wide.h"
#include "geometry/ray.h"

namespace ps {

// What the wide test needs from a ray, computed once per ray: the origin
// and inverse direction in all 4 lanes, per axis which side of a box the
// ray meets first (its near side: the maximum for a negative direction),
// and the start of the segment tested, tmin, in all 4 lanes.
struct WideSlabRay {
  __m128 o[3];
  __m128 inv_d[3];
  __m128 tmin;
  int near_side[3];

  WideSlabRay(const Ray& ray, float segment_tmin) {
    SlabRay s(ray);  // the same 1/d and signs as the scalar test
    tmin = _mm_set1_ps(segment_tmin);
    o[0] = _mm_set1_ps(s.o.x);
    o[1] = _mm_set1_ps(s.o.y);
    o[2] = _mm_set1_ps(s.o.z);
    inv_d[0] = _mm_set1_ps(s.inv_d.x);
    inv_d[1] = _mm_set1_ps(s.inv_d.y);
    inv_d[2] = _mm_set1_ps(s.inv_d.z);
    for (int axis = 0; axis < 3; ++axis) near_side[axis] = s.is_neg[axis];
  }
};

// Tests the node's boxes against [r's tmin, tmax] (both inclusive);
// returns a bit per box that the ray's segment overlaps (bit i for child
// i, unused slots included: the caller masks them) and stores each box's
// entry distance max(tmin, near slab distances) in entry[].
//
// Operand order matters for NaN: _mm_max_ps(a, b) and _mm_min_ps(a, b)
// return b when either is NaN, so the slab's distance goes first and the
// running t0 / t1 second, and a NaN distance (0 * inf, an origin on the
// slab's plane with a zero direction component) keeps the running value,
// as std::max(t0, x) / std::min(t1, x) do in the scalar test. Otherwise
// _mm_max_ps(x, t0) is x > t0 ? x : t0, the value std::max gives.
inline int wide_slab_test(const BvhWideNode& node, const WideSlabRay& r, float tmax, float entry[kBvhWidth]) {
  const __m128 far_scale = _mm_set1_ps(kSlabFarScale);
  const __m128 tmax4 = _mm_set1_ps(tmax);
  int hit = 0;
  for (int group = 0; group < kBvhWidth; group += 4) {
    __m128 t0 = r.tmin, t1 = tmax4;
    for (int axis = 0; axis < 3; ++axis) {
      __m128 near_plane = _mm_load_ps(node.bounds[axis][r.near_side[axis]] + group);
      __m128 far_plane = _mm_load_ps(node.bounds[axis][1 - r.near_side[axis]] + group);
      __m128 t_near = _mm_mul_ps(_mm_sub_ps(near_plane, r.o[axis]), r.inv_d[axis]);
      __m128 t_far = _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(far_plane, r.o[axis]), r.inv_d[axis]), far_scale);
      t0 = _mm_max_ps(t_near, t0);
      t1 = _mm_min_ps(t_far, t1);
    }
    _mm_storeu_ps(entry + group, t0);
    hit |= _mm_movemask_ps(_mm_cmple_ps(t0, t1)) << group;
  }
  return hit;
}

// Asks for the cache lines of [p, p + bytes) ahead of their use: a hint that
// changes no answer (the traversal asks it for the children it defers, so
// that their loads overlap with the walk of the nearest one).
inline void prefetch_line(const void* p) { _mm_prefetch(static_cast<const char*>(p), _MM_HINT_T0); }
inline void prefetch_lines(const void* p, size_t bytes) {
  for (size_t line = 0; line < bytes; line += 64) prefetch_line(static_cast<const char*>(p) + line);
}

}  // namespace ps
