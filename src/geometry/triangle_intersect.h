// The watertight ray-triangle test (Woop, Benthin and Wald 2013, "Watertight
// Ray/Triangle Intersection"; as in pbrt-v3 section 3.6.2 and pbrt-v4
// section 6.5.3), written once for closest-hit and any-hit queries, and the
// filling of a Hit from its result.
//
// The ray is mapped once to a space where it starts at the origin and runs
// along +z (translate, permute, shear). The triangle's projection on the xy
// plane then contains the origin exactly when the three 2D edge functions
// have one sign. Two triangles sharing an edge compute that edge's function
// from the same two vertices, so a ray through the edge can never slip
// between them. A ray that lies in the triangle's plane (det == 0) misses.
//
// Hits are accepted on tmin <= t <= tmax (both inclusive,
// notes/formats.md, "Rays and hits") and only when t is also conservatively greater
// than 0 (pbrt's deltaT bound), which rejects a hit on the surface the ray
// starts from.
#pragma once

#include <cmath>
#include <cstdint>

#include "geometry/hit.h"
#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "math/vec3.h"

namespace ps {

// A ray in the form the test uses; built once per ray.
struct WatertightRay {
  Vec3 o;
  int kx = 0, ky = 1, kz = 2;  // cyclic permutation: kz is the axis of the largest |d|
  Real sx = 0, sy = 0, sz = 1;  // shear that maps the permuted direction to (0, 0, 1)
};

// False (nothing to trace) when the direction is zero or not finite:
// the shear divides by the largest direction component. Inline: every
// query makes one, and the scenes are small enough for it to count.
inline bool make_watertight_ray(const Ray& ray, WatertightRay* out) {
  if (!is_finite(ray.d)) return false;
  int kz = max_dimension(abs(ray.d));
  if (ray.d[kz] == 0) return false;
  // Cyclic (kx, ky, kz) keeps the handedness, so det's sign follows the winding.
  int kx = kz == 2 ? 0 : kz + 1;
  int ky = kx == 2 ? 0 : kx + 1;
  out->o = ray.o;
  out->kx = kx;
  out->ky = ky;
  out->kz = kz;
  // One division: the shear is the same for every triangle of the ray, so
  // its rounding cannot open gaps between them.
  out->sz = 1 / ray.d[kz];
  out->sx = -ray.d[kx] * out->sz;
  out->sy = -ray.d[ky] * out->sz;
  return true;
}

struct TriangleHit {
  Real t = kInfinity;
  Real b0 = 0, b1 = 0, b2 = 0;  // p = b0 p0 + b1 p1 + b2 p2
};

// Triangles the tests can trace: the scene reader's degenerate flag aside,
// the geometric normal must be finite and nonzero in float, so that every
// hit has a unit normal (fill_hit divides by its length).
bool has_unit_normal(const Triangle& tri);

// Unit geometric normal, front side by winding; requires has_unit_normal.
Vec3 unit_normal(const Triangle& tri);

// The hit of the ray on the triangle with tmin <= t <= tmax, if any, for
// a ray whose largest direction component is on axis kz (r.kz == kz): the
// permutation is a template parameter so that every coordinate is picked
// at compile time; intersect_triangle below picks kz at run time.
// Inline: it is the innermost loop of every traversal.
template <int kz>
inline bool intersect_triangle_along(const WatertightRay& r, Real tmin, Real tmax, const Triangle& tri,
                                     TriangleHit* hit) {
  constexpr int kx = kz == 2 ? 0 : kz + 1;  // as make_watertight_ray
  constexpr int ky = kx == 2 ? 0 : kx + 1;
  // Vertices relative to the ray origin, permuted; x and y sheared now, z
  // only once the edge tests have passed (Woop et al. Sec. 3).
  Vec3 a = tri.p[0] - r.o, b = tri.p[1] - r.o, c = tri.p[2] - r.o;
  Real az = a[kz], bz = b[kz], cz = c[kz];
  Real ax = a[kx] + r.sx * az, ay = a[ky] + r.sy * az;
  Real bx = b[kx] + r.sx * bz, by = b[ky] + r.sy * bz;
  Real cx = c[kx] + r.sx * cz, cy = c[ky] + r.sy * cz;

  // Edge functions: e0 for edge b-c, e1 for c-a, e2 for a-b (the weights of a, b, c).
  Real e0 = bx * cy - by * cx;
  Real e1 = cx * ay - cy * ax;
  Real e2 = ax * by - ay * bx;
  // Exactly zero in float may be a rounded nonzero: decide the sign of a ray
  // through an edge or vertex in double, where these products are exact.
  if (e0 == 0 || e1 == 0 || e2 == 0) {
    e0 = Real(double(bx) * double(cy) - double(by) * double(cx));
    e1 = Real(double(cx) * double(ay) - double(cy) * double(ax));
    e2 = Real(double(ax) * double(by) - double(ay) * double(bx));
  }
  // No backface culling: both all-negative and all-positive count.
  if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) return false;
  Real det = e0 + e1 + e2;
  if (det == 0) return false;  // the ray lies in the triangle's plane

  // Scaled distance t * det; a sign different from det's means t <= 0,
  // which the deltaT test below would reject anyway: skip the divisions.
  az *= r.sz;
  bz *= r.sz;
  cz *= r.sz;
  Real t_scaled = e0 * az + e1 * bz + e2 * cz;
  if (det < 0 ? t_scaled >= 0 : t_scaled <= 0) return false;
  // Divisions, not a reciprocal: 1/det overflows for a ray nearly in the
  // plane, while each ratio below stays finite (|e_i| <= |det|, |t_scaled| <= |det| max|z|).
  Real t = t_scaled / det;
  if (!(t >= tmin && t <= tmax)) return false;

  // Conservative bound on the error of t (pbrt-v3 section 3.9.6): a hit
  // closer than it may lie on the ray's own surface.
  Real max_z = std::max(std::abs(az), std::max(std::abs(bz), std::abs(cz)));
  Real max_x = std::max(std::abs(ax), std::max(std::abs(bx), std::abs(cx)));
  Real max_y = std::max(std::abs(ay), std::max(std::abs(by), std::abs(cy)));
  Real max_e = std::max(std::abs(e0), std::max(std::abs(e1), std::abs(e2)));
  Real delta_z = gamma(3) * max_z;
  Real delta_x = gamma(5) * (max_x + max_z);
  Real delta_y = gamma(5) * (max_y + max_z);
  Real delta_e = 2 * (gamma(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
  Real delta_t = 3 * (gamma(3) * max_e * max_z + delta_e * max_z + delta_z * max_e) / std::abs(det);
  if (t <= delta_t) return false;

  hit->t = t;
  hit->b0 = e0 / det;
  hit->b1 = e1 / det;
  hit->b2 = e2 / det;
  return true;
}

inline bool intersect_triangle(const WatertightRay& r, Real tmin, Real tmax, const Triangle& tri,
                               TriangleHit* hit) {
  switch (r.kz) {
    case 0: return intersect_triangle_along<0>(r, tmin, tmax, tri, hit);
    case 1: return intersect_triangle_along<1>(r, tmin, tmax, tri, hit);
    default: return intersect_triangle_along<2>(r, tmin, tmax, tri, hit);
  }
}

// Position, error bound and normal of a hit on triangle `number`, shared
// by the BVH and the brute-force queries so that both fill the same bits.
void fill_hit(const Triangle& tri, int32_t number, const TriangleHit& th, Hit* hit);
// The same with the triangle's unit_normal computed beforehand (the BVH
// keeps one per triangle): the same bits. Inline: a call returned through
// memory, and reading the TriangleHit back stalled on its stores
// (notes/speed.md, "Path tracer").
inline void fill_hit(const Triangle& tri, const Vec3& unit_ng, int32_t number, const TriangleHit& th, Hit* hit) {
  const Vec3 &p0 = tri.p[0], &p1 = tri.p[1], &p2 = tri.p[2];
  hit->t = th.t;
  hit->triangle = number;
  hit->b0 = th.b0;
  hit->b1 = th.b1;
  hit->b2 = th.b2;
  hit->p = th.b0 * p0 + th.b1 * p1 + th.b2 * p2;
  // Error of the barycentric interpolation (pbrt-v3 section 3.9.4).
  hit->p_error = gamma(7) * (abs(th.b0 * p0) + abs(th.b1 * p1) + abs(th.b2 * p2));
  hit->ng = unit_ng;
}

}  // namespace ps
