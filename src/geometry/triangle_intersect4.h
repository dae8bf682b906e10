// The watertight ray-triangle test (triangle_intersect.h) on 4 triangles at
// once, one per SSE lane: lane by lane the same float operations in the
// same order as intersect_triangle_along<kz>, so the same t and
// barycentrics bit for bit. SSE2 mul/add/sub/div and compares round like
// the scalar SSE code the compiler emits; there is no FMA without a -march
// flag. std::max(a, b) is (a < b) ? b : a, which is _mm_max_ps(b, a) for
// every input (NaN and signed zeros included). The rare lane whose edge
// function is exactly zero in float (a ray through an edge or a vertex) is
// not decided here: the scalar test redoes it, in double as it does.
// Embree's reason for leaves of 4: one test serves 4 triangles, and the
// tree has about a quarter of the leaves.
#pragma once

#if !defined(__SSE2__)
#error "triangle_intersect4.h needs SSE2 (every x86-64 CPU has it); no scalar fallback is kept"
#endif

#include <emmintrin.h>

#include "geometry/triangle.h"
#include "geometry/triangle_intersect.h"

namespace ps {

// 4 triangles structure-of-arrays: p[vertex][axis][lane]. A block not full
// repeats its first triangle in the unused lanes, which the lane mask hides.
struct alignas(16) TriangleBlock4 {
  float p[3][3][4];
};
static_assert(sizeof(TriangleBlock4) == 144, "TriangleBlock4 should stay 9 SSE registers");

// Lane `lane` of the block set to `tri`.
inline void set_lane(TriangleBlock4* block, int lane, const Triangle& tri) {
  for (int v = 0; v < 3; ++v)
    for (int a = 0; a < 3; ++a) block->p[v][a][lane] = tri.p[v][a];
}

// Per lane: the hit, if lane bit set in the returned mask.
struct TriangleHit4 {
  alignas(16) float t[4];
  alignas(16) float b0[4];
  alignas(16) float b1[4];
  alignas(16) float b2[4];
};

// The ray's constants in all 4 lanes, permuted (ox is the origin on kx),
// made once per ray rather than once per block.
struct WatertightRay4 {
  __m128 ox, oy, oz, sx, sy, sz;
  explicit WatertightRay4(const WatertightRay& r)
      : ox(_mm_set1_ps(r.o[r.kx])),
        oy(_mm_set1_ps(r.o[r.ky])),
        oz(_mm_set1_ps(r.o[r.kz])),
        sx(_mm_set1_ps(r.sx)),
        sy(_mm_set1_ps(r.sy)),
        sz(_mm_set1_ps(r.sz)) {}
};

namespace detail {
inline __m128 abs4(__m128 x) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), x); }
// std::max(a, b) for every input.
inline __m128 std_max4(__m128 a, __m128 b) { return _mm_max_ps(b, a); }
}  // namespace detail

// Tests the lanes in `lanes` (bit i: lane i) of the block. Returns the
// lanes hit (their t and barycentrics in *hit), for a ray whose r.kz == kz, and sets *redo to the lanes
// the scalar test must decide (an edge function exactly zero in float).
template <int kz>
inline int intersect_triangles4_along(const WatertightRay4& r, Real tmin, Real tmax, const TriangleBlock4& block,
                                      int lanes, TriangleHit4* hit, int* redo) {
  using detail::abs4;
  using detail::std_max4;
  constexpr int kx = kz == 2 ? 0 : kz + 1;  // as make_watertight_ray
  constexpr int ky = kx == 2 ? 0 : kx + 1;
  const __m128 ox = r.ox, oy = r.oy, oz = r.oz, sx = r.sx, sy = r.sy, sz = r.sz;
  __m128 az = _mm_sub_ps(_mm_load_ps(block.p[0][kz]), oz);
  __m128 bz = _mm_sub_ps(_mm_load_ps(block.p[1][kz]), oz);
  __m128 cz = _mm_sub_ps(_mm_load_ps(block.p[2][kz]), oz);
  __m128 ax = _mm_add_ps(_mm_sub_ps(_mm_load_ps(block.p[0][kx]), ox), _mm_mul_ps(sx, az));
  __m128 ay = _mm_add_ps(_mm_sub_ps(_mm_load_ps(block.p[0][ky]), oy), _mm_mul_ps(sy, az));
  __m128 bx = _mm_add_ps(_mm_sub_ps(_mm_load_ps(block.p[1][kx]), ox), _mm_mul_ps(sx, bz));
  __m128 by = _mm_add_ps(_mm_sub_ps(_mm_load_ps(block.p[1][ky]), oy), _mm_mul_ps(sy, bz));
  __m128 cx = _mm_add_ps(_mm_sub_ps(_mm_load_ps(block.p[2][kx]), ox), _mm_mul_ps(sx, cz));
  __m128 cy = _mm_add_ps(_mm_sub_ps(_mm_load_ps(block.p[2][ky]), oy), _mm_mul_ps(sy, cz));

  __m128 e0 = _mm_sub_ps(_mm_mul_ps(bx, cy), _mm_mul_ps(by, cx));
  __m128 e1 = _mm_sub_ps(_mm_mul_ps(cx, ay), _mm_mul_ps(cy, ax));
  __m128 e2 = _mm_sub_ps(_mm_mul_ps(ax, by), _mm_mul_ps(ay, bx));
  const __m128 zero = _mm_setzero_ps();
  int exact_zero = _mm_movemask_ps(
      _mm_or_ps(_mm_or_ps(_mm_cmpeq_ps(e0, zero), _mm_cmpeq_ps(e1, zero)), _mm_cmpeq_ps(e2, zero)));
  *redo = exact_zero & lanes;
  lanes &= ~exact_zero;
  if (lanes == 0) return 0;

  __m128 neg = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(e0, zero), _mm_cmplt_ps(e1, zero)), _mm_cmplt_ps(e2, zero));
  __m128 pos = _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(e0, zero), _mm_cmpgt_ps(e1, zero)), _mm_cmpgt_ps(e2, zero));
  __m128 reject = _mm_and_ps(neg, pos);
  __m128 det = _mm_add_ps(_mm_add_ps(e0, e1), e2);
  reject = _mm_or_ps(reject, _mm_cmpeq_ps(det, zero));

  az = _mm_mul_ps(az, sz);
  bz = _mm_mul_ps(bz, sz);
  cz = _mm_mul_ps(cz, sz);
  __m128 t_scaled = _mm_add_ps(_mm_add_ps(_mm_mul_ps(e0, az), _mm_mul_ps(e1, bz)), _mm_mul_ps(e2, cz));
  __m128 det_negative = _mm_cmplt_ps(det, zero);
  // det < 0 ? t_scaled >= 0 : t_scaled <= 0
  __m128 wrong_side = _mm_or_ps(_mm_and_ps(det_negative, _mm_cmpge_ps(t_scaled, zero)),
                                _mm_andnot_ps(det_negative, _mm_cmple_ps(t_scaled, zero)));
  reject = _mm_or_ps(reject, wrong_side);
  lanes &= ~_mm_movemask_ps(reject);
  if (lanes == 0) return 0;

  __m128 t = _mm_div_ps(t_scaled, det);
  __m128 inside = _mm_and_ps(_mm_cmpge_ps(t, _mm_set1_ps(tmin)), _mm_cmple_ps(t, _mm_set1_ps(tmax)));
  lanes &= _mm_movemask_ps(inside);
  if (lanes == 0) return 0;

  __m128 max_z = std_max4(abs4(az), std_max4(abs4(bz), abs4(cz)));
  __m128 max_x = std_max4(abs4(ax), std_max4(abs4(bx), abs4(cx)));
  __m128 max_y = std_max4(abs4(ay), std_max4(abs4(by), abs4(cy)));
  __m128 max_e = std_max4(abs4(e0), std_max4(abs4(e1), abs4(e2)));
  const __m128 g2 = _mm_set1_ps(gamma(2)), g3 = _mm_set1_ps(gamma(3)), g5 = _mm_set1_ps(gamma(5));
  __m128 delta_z = _mm_mul_ps(g3, max_z);
  __m128 delta_x = _mm_mul_ps(g5, _mm_add_ps(max_x, max_z));
  __m128 delta_y = _mm_mul_ps(g5, _mm_add_ps(max_y, max_z));
  __m128 delta_e = _mm_mul_ps(
      _mm_set1_ps(2),
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_mul_ps(g2, max_x), max_y), _mm_mul_ps(delta_y, max_x)),
                 _mm_mul_ps(delta_x, max_y)));
  __m128 delta_t = _mm_div_ps(
      _mm_mul_ps(_mm_set1_ps(3),
                 _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_mul_ps(g3, max_e), max_z), _mm_mul_ps(delta_e, max_z)),
                            _mm_mul_ps(delta_z, max_e))),
      abs4(det));
  lanes &= _mm_movemask_ps(_mm_cmpnle_ps(t, delta_t));  // !(t <= delta_t)
  if (lanes == 0) return 0;

  _mm_store_ps(hit->t, t);
  _mm_store_ps(hit->b0, _mm_div_ps(e0, det));
  _mm_store_ps(hit->b1, _mm_div_ps(e1, det));
  _mm_store_ps(hit->b2, _mm_div_ps(e2, det));
  return lanes;
}

// The lanes of the block starting at triangle `base` that belong to the
// leaf [first, first + count), as a mask for intersect_triangles4_along
// (bit i: lane i); the leaf's last block may be partly padding.
inline int leaf_lanes(uint32_t base, uint32_t first, uint32_t count) {
  uint32_t left = first + count - base;
  return left >= 4 ? 0xF : (1 << left) - 1;
}

}  // namespace ps
