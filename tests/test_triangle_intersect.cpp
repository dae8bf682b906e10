// The watertight ray-triangle test against hand-computed hits, exact edge
// cases and an independent double-precision Moller-Trumbore test.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/triangle_intersect.h"
#include "math/rng.h"
#include "synthetic_scenes.h"
#include "ray_helpers.h"

namespace ps {
namespace {

using test::make_ray;

const Triangle kUnit{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}};

bool trace(const Ray& ray, const Triangle& tri, TriangleHit* hit) {
  WatertightRay wr;
  if (!make_watertight_ray(ray, &wr)) return false;
  return intersect_triangle(wr, ray.tmin, ray.tmax, tri, hit);
}

bool hits(const Ray& ray, const Triangle& tri) {
  TriangleHit h;
  return trace(ray, tri, &h);
}

TEST(TriangleIntersect, HandComputedAxisAlignedHit) {
  // Every intermediate is a dyadic rational: the result is exact.
  TriangleHit h;
  ASSERT_TRUE(trace(make_ray({0.25f, 0.25f, 1}, {0, 0, -1}), kUnit, &h));
  EXPECT_EQ(h.t, 1.0f);
  EXPECT_EQ(h.b0, 0.5f);
  EXPECT_EQ(h.b1, 0.25f);
  EXPECT_EQ(h.b2, 0.25f);

  Hit hit;
  fill_hit(kUnit, 7, h, &hit);
  EXPECT_EQ(hit.triangle, 7);
  EXPECT_EQ(hit.t, 1.0f);
  EXPECT_EQ(hit.p, Vec3(0.25f, 0.25f, 0));
  EXPECT_EQ(hit.ng, Vec3(0, 0, 1));
  // gamma(7) (|b0 p0| + |b1 p1| + |b2 p2|) = gamma(7) (0.25, 0.25, 0).
  EXPECT_FLOAT_EQ(hit.p_error.x, gamma(7) * 0.25f);
  EXPECT_FLOAT_EQ(hit.p_error.y, gamma(7) * 0.25f);
  EXPECT_EQ(hit.p_error.z, 0.0f);
}

TEST(TriangleIntersect, HandComputedObliqueHit) {
  // Plane z = 2, ray from the origin towards (0.5, 0.5, 2): t = sqrt(4.5),
  // (0.5, 0.5) = 0.25 (2,0) + 0.25 (0,2) + 0.5 (0,0).
  Triangle tri{{Vec3(0, 0, 2), Vec3(2, 0, 2), Vec3(0, 2, 2)}};
  TriangleHit h;
  ASSERT_TRUE(trace(make_ray({0, 0, 0}, normalize(Vec3(0.5f, 0.5f, 2))), tri, &h));
  EXPECT_NEAR(h.t, std::sqrt(4.5), 1e-6);
  EXPECT_NEAR(h.b0, 0.5, 1e-6);
  EXPECT_NEAR(h.b1, 0.25, 1e-6);
  EXPECT_NEAR(h.b2, 0.25, 1e-6);
  EXPECT_NEAR(h.b0 + h.b1 + h.b2, 1.0, 1e-6);
}

TEST(TriangleIntersect, MissJustOutsideTheHypotenuseHitJustInside) {
  // x + y = 1 + 2^-23 is one float step outside the edge x + y = 1.
  Real out = next_up(0.5f);
  EXPECT_FALSE(hits(make_ray({out, out, 1}, {0, 0, -1}), kUnit));
  Real in = next_down(0.5f);
  EXPECT_TRUE(hits(make_ray({in, in, 1}, {0, 0, -1}), kUnit));
  // Exactly on the edge counts (edges are inclusive).
  EXPECT_TRUE(hits(make_ray({0.5f, 0.5f, 1}, {0, 0, -1}), kUnit));
}

TEST(TriangleIntersect, MissJustOutsideALegHitOnIt) {
  Real out = -0x1p-24f;
  EXPECT_FALSE(hits(make_ray({out, 0.25f, 1}, {0, 0, -1}), kUnit));
  EXPECT_FALSE(hits(make_ray({0.25f, out, 1}, {0, 0, -1}), kUnit));
  EXPECT_TRUE(hits(make_ray({0, 0.25f, 1}, {0, 0, -1}), kUnit));
  EXPECT_TRUE(hits(make_ray({0, 0, 1}, {0, 0, -1}), kUnit));  // a vertex
}

TEST(TriangleIntersect, ParallelAndCoplanarRaysMiss) {
  // Above the plane, parallel to it: the projection is a segment, det = 0.
  EXPECT_FALSE(hits(make_ray({-1, 0.25f, 1}, {1, 0, 0}), kUnit));
  // In the plane, crossing the triangle: still det = 0 (documented: misses).
  EXPECT_FALSE(hits(make_ray({-1, 0.25f, 0}, {1, 0, 0}), kUnit));
  EXPECT_FALSE(hits(make_ray({-1, -1, 0}, normalize(Vec3(1, 1, 0))), kUnit));
}

TEST(TriangleIntersect, RayFromInsideThePlaneDoesNotHitItsOwnTriangle) {
  // Origin on the triangle: t = 0 is within the error bound, never a hit.
  EXPECT_FALSE(hits(make_ray({0.25f, 0.25f, 0}, {0, 0, 1}), kUnit));
  EXPECT_FALSE(hits(make_ray({0.25f, 0.25f, 0}, {0, 0, -1}), kUnit));
  EXPECT_FALSE(hits(make_ray({0.25f, 0.25f, 0}, normalize(Vec3(1, 2, -3))), kUnit));
  // A tilted triangle: the origin computed from barycentrics is off the
  // plane by rounding, and the deltaT bound still rejects the hit.
  Triangle tilted{{Vec3(0.1f, 0.2f, 0.3f), Vec3(1.7f, 0.4f, -0.2f), Vec3(0.3f, 1.9f, 0.8f)}};
  Rng rng(3);
  int self_hits = 0;
  for (int i = 0; i < 1000; ++i) {
    Real b1 = rng.uniform() * 0.5f, b2 = rng.uniform() * 0.5f, b0 = 1 - b1 - b2;
    Vec3 o = b0 * tilted.p[0] + b1 * tilted.p[1] + b2 * tilted.p[2];
    self_hits += hits(make_ray(o, test::uniform_on_sphere(rng)), tilted) ? 1 : 0;
  }
  EXPECT_EQ(self_hits, 0);
}

TEST(TriangleIntersect, IntervalIsInclusiveAtBothEnds) {
  Triangle tri{{Vec3(0.1f, 0.2f, 0.3f), Vec3(1.7f, 0.4f, -0.2f), Vec3(0.3f, 1.9f, 0.8f)}};
  Ray ray = make_ray({0.4f, 0.5f, 3}, normalize(Vec3(0.1f, 0.2f, -1)));
  TriangleHit h;
  ASSERT_TRUE(trace(ray, tri, &h));
  Real t = h.t;
  EXPECT_TRUE(hits(make_ray(ray.o, ray.d, 0, t), tri));
  EXPECT_FALSE(hits(make_ray(ray.o, ray.d, 0, next_down(t)), tri));
  EXPECT_TRUE(hits(make_ray(ray.o, ray.d, t, kInfinity), tri));
  EXPECT_FALSE(hits(make_ray(ray.o, ray.d, next_up(t), kInfinity), tri));
  EXPECT_TRUE(hits(make_ray(ray.o, ray.d, t, t), tri));
}

TEST(TriangleIntersect, BackfacesAreHit) {
  TriangleHit h;
  Ray from_below = make_ray({0.25f, 0.25f, -1}, {0, 0, 1});
  ASSERT_TRUE(trace(from_below, kUnit, &h));
  EXPECT_EQ(h.t, 1.0f);
  Hit hit;
  fill_hit(kUnit, 0, h, &hit);
  // The normal follows the winding, not the ray: it faces away from it here.
  EXPECT_EQ(hit.ng, Vec3(0, 0, 1));
  EXPECT_GT(dot(hit.ng, from_below.d), 0);
}

TEST(TriangleIntersect, DoublePrecisionDecidesAnEdgeThatFloatRoundsToZero) {
  // Ray down the z axis from (0,0,1): ray space is the xy plane itself. For
  // the edge p0-p1 below, e2 = p0.x p1.y - p0.y p1.x rounds to exactly 0 in
  // float, while its exact value is -2^-24: the origin lies strictly on the
  // side of p2 = (-1, 1), not of p2 = (1, -1).
  Vec3 p0(1 + 0x1p-12f, 1 + 0x1p-11f, 0);
  Vec3 p1(-1, -(1 + 0x1p-12f), 0);
  float e2_float = p0.x * p1.y - p0.y * p1.x;
  ASSERT_EQ(e2_float, 0.0f);
  Ray down = make_ray({0, 0, 1}, {0, 0, -1});
  EXPECT_TRUE(hits(down, Triangle{{p0, p1, Vec3(-1, 1, 0)}}));
  EXPECT_FALSE(hits(down, Triangle{{p0, p1, Vec3(1, -1, 0)}}));
}

TEST(TriangleIntersect, ZeroOrNonFiniteDirectionIsRefused) {
  WatertightRay wr;
  EXPECT_FALSE(make_watertight_ray(make_ray({0, 0, 0}, {0, 0, 0}), &wr));
  EXPECT_FALSE(make_watertight_ray(make_ray({0, 0, 0}, {std::nanf(""), 0, 1}), &wr));
  EXPECT_FALSE(make_watertight_ray(make_ray({0, 0, 0}, {kInfinity, 0, 0}), &wr));
  ASSERT_TRUE(make_watertight_ray(make_ray({0, 0, 0}, {0, -2, 1}), &wr));
  EXPECT_EQ(wr.kz, 1);
  EXPECT_EQ(wr.kx, 2);
  EXPECT_EQ(wr.ky, 0);
}

TEST(TriangleIntersect, UnitNormalSurvivesTinyAndHugeTriangles) {
  // length() of the raw cross product underflows (1e-20^2 squared) or
  // overflows (1e20^2 squared) in float; the scaled normalization does not.
  for (Real s : {Real(1e-20), Real(1), Real(1e19)}) {
    Triangle t{{Vec3(0, 0, 0), Vec3(s, 0, 0), Vec3(0, s, 0)}};
    ASSERT_TRUE(has_unit_normal(t)) << s;
    EXPECT_EQ(unit_normal(t), Vec3(0, 0, 1)) << s;
  }
  // Collinear, below the float range, or beyond it: no normal, not traced.
  EXPECT_FALSE(has_unit_normal(Triangle{{Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)}}));
  EXPECT_FALSE(has_unit_normal(Triangle{{Vec3(0, 0, 0), Vec3(1e-30f, 0, 0), Vec3(0, 1e-30f, 0)}}));
  EXPECT_FALSE(has_unit_normal(Triangle{{Vec3(0, 0, 0), Vec3(1e30f, 0, 0), Vec3(0, 1e30f, 0)}}));
}

// Moller-Trumbore in double: an independent test for rays that pass clearly
// inside or outside (barycentrics away from 0 by a margin).
bool moller_trumbore(const Ray& r, const Triangle& tri, double* t, double* b1, double* b2) {
  double o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
  double p[3][3];
  for (int i = 0; i < 3; ++i) {
    p[i][0] = tri.p[size_t(i)].x;
    p[i][1] = tri.p[size_t(i)].y;
    p[i][2] = tri.p[size_t(i)].z;
  }
  double e1[3], e2[3], s[3];
  for (int k = 0; k < 3; ++k) {
    e1[k] = p[1][k] - p[0][k];
    e2[k] = p[2][k] - p[0][k];
    s[k] = o[k] - p[0][k];
  }
  auto cross3 = [](const double* a, const double* b, double* c) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
  };
  auto dot3 = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  double pv[3], qv[3];
  cross3(d, e2, pv);
  double det = dot3(e1, pv);
  if (det == 0) return false;
  *b1 = dot3(s, pv) / det;
  cross3(s, e1, qv);
  *b2 = dot3(d, qv) / det;
  *t = dot3(e2, qv) / det;
  return true;
}

TEST(TriangleIntersect, AgreesWithDoublePrecisionMollerTrumbore) {
  Rng rng(11);
  int checked = 0, hit_count = 0, disagreements = 0;
  for (int i = 0; i < 20000; ++i) {
    Triangle tri{{test::uniform_in_box(rng, {-1, -1, -1}, {1, 1, 1}), test::uniform_in_box(rng, {-1, -1, -1}, {1, 1, 1}),
                  test::uniform_in_box(rng, {-1, -1, -1}, {1, 1, 1})}};
    // Aimed at a point of the triangle's plane in and around it.
    Real u = 1.5f * rng.uniform() - 0.25f, v = 1.5f * rng.uniform() - 0.25f;
    Vec3 target = tri.p[0] + u * (tri.p[1] - tri.p[0]) + v * (tri.p[2] - tri.p[0]);
    Vec3 origin = test::uniform_in_box(rng, {-3, -3, -3}, {3, 3, 3});
    if (length(target - origin) == 0) continue;
    Ray ray = make_ray(origin, normalize(target - origin));
    double t, b1, b2;
    if (!moller_trumbore(ray, tri, &t, &b1, &b2)) continue;
    double b0 = 1 - b1 - b2;
    const double margin = 1e-3;
    bool inside = b0 > margin && b1 > margin && b2 > margin && t > margin;
    bool outside = b0 < -margin || b1 < -margin || b2 < -margin || t < -margin;
    if (!inside && !outside) continue;
    ++checked;
    TriangleHit h;
    bool found = trace(ray, tri, &h);
    if (found != inside) {
      ++disagreements;
      continue;
    }
    if (!found) continue;
    ++hit_count;
    if (std::abs(h.t - t) > 1e-4 * std::max(1.0, t) || std::abs(h.b1 - b1) > 1e-3 || std::abs(h.b2 - b2) > 1e-3) {
      ++disagreements;
    }
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(checked, 15000);
  EXPECT_GT(hit_count, 4000);  // the comparison is not vacuous
}

}  // namespace
}  // namespace ps
