#include "geometry/triangle_intersect.h"

namespace ps {

bool has_unit_normal(const Triangle& tri) {
  Vec3 n = triangle_normal(tri);
  if (!is_finite(n)) return false;
  return max_component(abs(n)) > 0;
}

Vec3 unit_normal(const Triangle& tri) {
  // Scaled by its largest component first: length() of the raw cross
  // product underflows for tiny triangles and overflows for huge ones.
  Vec3 n = triangle_normal(tri);
  n = n / max_component(abs(n));
  return n / length(n);
}

void fill_hit(const Triangle& tri, int32_t number, const TriangleHit& th, Hit* hit) {
  fill_hit(tri, unit_normal(tri), number, th, hit);
}

void fill_hit(const Triangle& tri, const Vec3& unit_ng, int32_t number, const TriangleHit& th, Hit* hit) {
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
