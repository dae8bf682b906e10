#include "geometry/triangle_sampling.h"

#include "geometry/triangle_intersect.h"
#include "math/sampling.h"

namespace ps {

Hit sample_point_on_triangle(const Triangle& tri, int32_t number, Real u1, Real u2) {
  return sample_point_on_triangle(tri, unit_normal(tri), number, u1, u2);
}

Hit sample_point_on_triangle(const Triangle& tri, const Vec3& unit_ng, int32_t number, Real u1, Real u2) {
  TriangleHit at;
  sample_uniform_triangle(u1, u2, &at.b0, &at.b1);
  at.b2 = 1 - at.b0 - at.b1;
  at.t = 0;
  Hit hit;
  fill_hit(tri, unit_ng, number, at, &hit);
  return hit;
}

}  // namespace ps
