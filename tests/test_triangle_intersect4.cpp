// The 4-lane watertight test against the scalar one, lane by lane, bit for
// bit: random triangles and rays, rays through edges and vertices (the
// exact-zero lanes the scalar test redoes), rays in a triangle's plane, t
// at tmin and tmax exactly, and lanes outside the mask.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "geometry/triangle_intersect.h"
#include "geometry/triangle_intersect4.h"
#include "math/rng.h"
#include "ray_helpers.h"

namespace ps {
namespace {

using test::make_ray;

struct Tally {
  int lanes = 0, hits = 0, redone = 0;
};

template <int kz>
int test4(const WatertightRay& wr, Real tmin, Real tmax, const TriangleBlock4& block, int lanes, TriangleHit4* h4,
          int* redo) {
  return intersect_triangles4_along<kz>(WatertightRay4(wr), tmin, tmax, block, lanes, h4, redo);
}

// Tests tris (up to 4) in one block with the lanes in `lanes`, the other
// lanes holding `filler`, and compares each lane with the scalar test.
void expect_same_as_scalar(const Ray& ray, const std::vector<Triangle>& tris, int lanes, const Triangle& filler,
                           Tally* tally) {
  WatertightRay wr;
  ASSERT_TRUE(make_watertight_ray(ray, &wr));
  TriangleBlock4 block;
  for (int j = 0; j < 4; ++j) set_lane(&block, j, j < int(tris.size()) && (lanes >> j & 1) ? tris[size_t(j)] : filler);
  TriangleHit4 h4;
  int redo = -1;
  int hit = wr.kz == 0   ? test4<0>(wr, ray.tmin, ray.tmax, block, lanes, &h4, &redo)
            : wr.kz == 1 ? test4<1>(wr, ray.tmin, ray.tmax, block, lanes, &h4, &redo)
                         : test4<2>(wr, ray.tmin, ray.tmax, block, lanes, &h4, &redo);
  EXPECT_EQ(hit & ~lanes, 0) << "a lane outside the mask answered";
  EXPECT_EQ(redo & ~lanes, 0) << "a lane outside the mask asked for the scalar test";
  EXPECT_EQ(hit & redo, 0);
  for (int j = 0; j < 4; ++j) {
    if ((lanes >> j & 1) == 0) continue;
    ++tally->lanes;
    TriangleHit scalar;
    bool scalar_hit = intersect_triangle(wr, ray.tmin, ray.tmax, tris[size_t(j)], &scalar);
    if (redo >> j & 1) {
      ++tally->redone;
      continue;  // the caller runs the scalar test itself
    }
    ASSERT_EQ(bool(hit >> j & 1), scalar_hit) << "lane " << j;
    if (!scalar_hit) continue;
    ++tally->hits;
    EXPECT_EQ(real_to_bits(h4.t[j]), real_to_bits(scalar.t)) << "lane " << j;
    EXPECT_EQ(real_to_bits(h4.b0[j]), real_to_bits(scalar.b0)) << "lane " << j;
    EXPECT_EQ(real_to_bits(h4.b1[j]), real_to_bits(scalar.b1)) << "lane " << j;
    EXPECT_EQ(real_to_bits(h4.b2[j]), real_to_bits(scalar.b2)) << "lane " << j;
  }
}

Vec3 random_point(Rng& rng, Real scale) {
  return Vec3(scale * (2 * rng.uniform() - 1), scale * (2 * rng.uniform() - 1), scale * (2 * rng.uniform() - 1));
}

const Triangle kFiller{{Vec3(-5, -5, 0), Vec3(5, -5, 0), Vec3(0, 5, 0)}};

TEST(TriangleIntersect4, RandomTrianglesAndRaysMatchTheScalarTestBitForBit) {
  Rng rng(13);
  Tally tally;
  for (int iter = 0; iter < 20000; ++iter) {
    std::vector<Triangle> tris;
    for (int j = 0; j < 4; ++j) tris.push_back(Triangle{{random_point(rng, 1), random_point(rng, 1), random_point(rng, 1)}});
    // Aim at a random point of the first triangle (barycentrics possibly
    // outside it) so that lanes both hit and miss.
    const Triangle& aim = tris[size_t(iter % 4)];
    Real u = 1.4f * rng.uniform() - 0.2f, v = 1.4f * rng.uniform() - 0.2f;
    Vec3 target = aim.p[0] + u * (aim.p[1] - aim.p[0]) + v * (aim.p[2] - aim.p[0]);
    Vec3 o = random_point(rng, 3);
    Real tmin = iter % 3 == 0 ? rng.uniform() * 0.5f : 0;
    Real tmax = iter % 5 == 0 ? 0.5f + rng.uniform() : kInfinity;
    int lanes = 1 + int(rng.next_u32() % 15);
    if (iter % 2 == 0) lanes = 0xF;
    expect_same_as_scalar(make_ray(o, target - o, tmin, tmax), tris, lanes, kFiller, &tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.hits, 5000);  // both answers seen often
  EXPECT_GT(tally.lanes - tally.hits - tally.redone, 10000);
}

TEST(TriangleIntersect4, RaysThroughEdgesAndVerticesAreLeftToTheScalarTest) {
  // A grid of triangles on small integers, rays down through its vertices
  // and edge midpoints: edge functions exactly zero, in several lanes.
  Tally tally;
  std::vector<Triangle> tris = {
      Triangle{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}},
      Triangle{{Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}},
      Triangle{{Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 0)}},
      Triangle{{Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(0, 2, 0)}},
  };
  for (int i = 0; i <= 4; ++i) {
    for (int k = 0; k <= 4; ++k) {
      Vec3 o(Real(i) * 0.5f, Real(k) * 0.5f, 2);
      expect_same_as_scalar(make_ray(o, Vec3(0, 0, -1)), tris, 0xF, kFiller, &tally);
      expect_same_as_scalar(make_ray(o, Vec3(0.25f, -0.5f, -1)), tris, 0xF, kFiller, &tally);
    }
  }
  // The edge that float rounds to zero and double decides (as in
  // test_triangle_intersect.cpp), next to ordinary lanes.
  Vec3 p0(1 + 0x1p-12f, 1 + 0x1p-11f, 0), p1(-1, -(1 + 0x1p-12f), 0);
  std::vector<Triangle> rounding = {Triangle{{p0, p1, Vec3(-1, 1, 0)}}, Triangle{{p0, p1, Vec3(1, -1, 0)}},
                                    Triangle{{Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0)}}, kFiller};
  Tally before = tally;
  expect_same_as_scalar(make_ray({0, 0, 1}, {0, 0, -1}), rounding, 0xF, kFiller, &tally);
  EXPECT_EQ(tally.redone - before.redone, 2);
  EXPECT_EQ(tally.hits - before.hits, 2);  // the two ordinary lanes, in SIMD
  EXPECT_GT(tally.redone, 20);
}

TEST(TriangleIntersect4, RaysInATrianglesPlaneMatch) {
  Tally tally;
  Rng rng(7);
  for (int iter = 0; iter < 2000; ++iter) {
    std::vector<Triangle> tris;
    for (int j = 0; j < 4; ++j) {
      // z = 0 plane, ray in it: det == 0 or edges of one sign only by rounding.
      tris.push_back(Triangle{{Vec3(rng.uniform(), rng.uniform(), 0), Vec3(rng.uniform(), rng.uniform(), 0),
                               Vec3(rng.uniform(), rng.uniform(), 0)}});
    }
    Vec3 o(2 * rng.uniform() - 0.5f, 2 * rng.uniform() - 0.5f, 0);
    Vec3 d(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, iter % 2 ? 0.0f : 1e-7f);
    expect_same_as_scalar(make_ray(o, d), tris, 0xF, kFiller, &tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(tally.lanes, 8000);
}

TEST(TriangleIntersect4, TAtTminAndTmaxExactlyMatch) {
  Rng rng(21);
  Tally tally;
  for (int iter = 0; iter < 2000; ++iter) {
    std::vector<Triangle> tris;
    for (int j = 0; j < 4; ++j) tris.push_back(Triangle{{random_point(rng, 1), random_point(rng, 1), random_point(rng, 1)}});
    Vec3 target = (tris[0].p[0] + tris[0].p[1] + tris[0].p[2]) / 3;
    Vec3 o = random_point(rng, 3);
    Ray ray = make_ray(o, target - o);
    WatertightRay wr;
    ASSERT_TRUE(make_watertight_ray(ray, &wr));
    TriangleHit h;
    if (!intersect_triangle(wr, 0, kInfinity, tris[0], &h)) continue;
    // The interval closed exactly at t, and just short of it, on each side.
    for (Real lo : {h.t, std::nextafter(h.t, kInfinity), Real(0)}) {
      for (Real hi : {h.t, std::nextafter(h.t, Real(0)), kInfinity}) {
        ray.tmin = lo;
        ray.tmax = hi;
        expect_same_as_scalar(ray, tris, 0xF, kFiller, &tally);
      }
    }
  }
  EXPECT_GT(tally.hits, 2000);
}

TEST(TriangleIntersect4, LanesOutsideTheMaskNeverAnswer) {
  // The filler lanes hold a triangle every ray below hits.
  Tally tally;
  std::vector<Triangle> tris(4, Triangle{{Vec3(10, 10, 0), Vec3(11, 10, 0), Vec3(10, 11, 0)}});
  for (int lanes = 1; lanes < 16; ++lanes) {
    expect_same_as_scalar(make_ray({0, 0, 1}, {0, 0, -1}), tris, lanes, kFiller, &tally);
    // The filler with an exactly zero edge function: no redo outside the mask either.
    expect_same_as_scalar(make_ray({0, -5, 1}, {0, 0, -1}), tris, lanes, kFiller, &tally);
  }
  EXPECT_EQ(tally.hits, 0);
}

}  // namespace
}  // namespace ps
