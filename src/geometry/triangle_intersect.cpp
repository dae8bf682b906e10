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

}  // namespace ps
