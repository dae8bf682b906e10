// Rays leaving surfaces: the offset origin by hand, and no self-intersection
// over scene scales and far from the origin (pbrt's re-intersection test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "geometry/bvh.h"
#include "geometry/spawn.h"
#include "geometry/triangle_sampling.h"
#include "math/rng.h"
#include "math/sampling.h"
#include "synthetic_scenes.h"

namespace ps {
namespace {

using test::Mesh;
using test::uniform_in_box;
using test::uniform_on_sphere;

// next_up / next_down against libm's nextafter, bit for bit: the signed
// zeros, denormals, the ends of the normal range, infinities, quiet and
// signalling NaNs of both signs, then random bit patterns (NaNs included).
TEST(Spawn, NextUpAndDownAreNextafterBitForBit) {
  auto check = [](uint32_t bits) {
    const Real v = bits_to_real(bits);
    ASSERT_EQ(real_to_bits(next_up(v)), real_to_bits(std::nextafter(v, kInfinity))) << std::hex << bits;
    ASSERT_EQ(real_to_bits(next_down(v)), real_to_bits(std::nextafter(v, -kInfinity))) << std::hex << bits;
  };
  const uint32_t edges[] = {0x00000000u, 0x00000001u, 0x00000002u, 0x007fffffu, 0x00800000u, 0x00800001u,
                            0x3f7fffffu, 0x3f800000u, 0x7f7ffffeu, 0x7f7fffffu, 0x7f800000u, 0x7f800001u,
                            0x7fbfffffu, 0x7fc00000u, 0x7fffffffu};
  for (uint32_t e : edges) {
    check(e);
    check(e | 0x80000000u);  // the same magnitude, negative
  }
  Rng rng(13);
  for (int i = 0; i < 1000000; ++i) check(rng.next_u32());
}

TEST(Spawn, OffsetRayOriginByHand) {
  // d = dot(|ng|, p_error) = 0.125 along z; every step below is exact.
  Vec3 p(1, 2, 3), err(0.5f, 0.25f, 0.125f), ng(0, 0, 1);
  Vec3 below = offset_ray_origin(p, err, ng, Vec3(0, 0, -1));
  EXPECT_EQ(below, Vec3(1, 2, next_down(2.875f)));
  Vec3 above = offset_ray_origin(p, err, ng, Vec3(0.3f, 0, 0.1f));
  EXPECT_EQ(above, Vec3(1, 2, next_up(3.125f)));
  // A normal along -x: the side is still chosen by w.
  Vec3 side = offset_ray_origin(p, err, Vec3(-1, 0, 0), Vec3(1, 0, 0));
  EXPECT_EQ(side, Vec3(next_up(1.5f), 2, 3));
  // No error bound, no offset: rounding happens only along a nonzero offset.
  EXPECT_EQ(offset_ray_origin(p, Vec3(), ng, ng), p);
}

TEST(Spawn, OffsetLeavesTheErrorBoxOnTheSideOfW) {
  Rng rng(1);
  for (int i = 0; i < 10000; ++i) {
    Vec3 p = uniform_in_box(rng, {-100, -100, -100}, {100, 100, 100});
    Vec3 err = uniform_in_box(rng, {0, 0, 0}, {1e-4f, 1e-4f, 1e-4f});
    Vec3 ng = uniform_on_sphere(rng);
    Vec3 w = uniform_on_sphere(rng);
    Vec3 po = offset_ray_origin(p, err, ng, w);
    Real side = dot(w, ng) < 0 ? -1 : 1;
    // Moved by at least the distance that clears the error box along ng.
    ASSERT_GE(side * dot(po - p, ng), dot(abs(ng), err) * Real(0.999)) << i;
  }
}

TEST(Spawn, SpawnRayFields) {
  Hit h;
  h.p = Vec3(1, 2, 3);
  h.p_error = Vec3(1e-6f, 1e-6f, 1e-6f);
  h.ng = Vec3(0, 1, 0);
  Vec3 d = normalize(Vec3(0.2f, 0.9f, -0.1f));
  Ray r = spawn_ray(h, d);
  EXPECT_EQ(r.d, d);
  EXPECT_EQ(r.tmin, 0.0f);
  EXPECT_EQ(r.tmax, kInfinity);
  EXPECT_GT(r.o.y, h.p.y);
  EXPECT_EQ(r.o, offset_ray_origin(h.p, h.p_error, h.ng, d));
}

TEST(Spawn, SpawnRayToStopsShortOfTheTarget) {
  Hit h;
  h.p = Vec3(0, 0, 0);
  h.p_error = Vec3(1e-6f, 1e-6f, 1e-6f);
  h.ng = Vec3(0, 0, 1);
  Vec3 to(0, 0, 2), to_error(1e-6f, 1e-6f, 1e-6f), to_ng(0, 0, -1);
  Ray r = spawn_ray_to(h, to, to_error, to_ng);
  EXPECT_NEAR(length(r.d), 1, 1e-6);
  Vec3 o = offset_ray_origin(h.p, h.p_error, h.ng, to - h.p);
  Vec3 target = offset_ray_origin(to, to_error, to_ng, o - to);
  EXPECT_EQ(r.o, o);
  Real distance = length(target - o);
  EXPECT_LT(r.tmax, distance);
  EXPECT_NEAR(r.tmax, distance * (1 - 1e-4), 1e-6);
  EXPECT_EQ(r.tmin, 0.0f);
}

TEST(Spawn, SpawnRayToTheSamePointIsAnEmptyRay) {
  // Guard of the division by the distance: both ends in one place.
  Hit h;
  h.p = Vec3(1, 1, 1);
  h.ng = Vec3(0, 0, 1);
  Ray r = spawn_ray_to(h, h.p, Vec3(), Vec3(0, 0, -1));
  EXPECT_TRUE(is_finite(r.d));
  EXPECT_EQ(r.tmax, 0.0f);
  Scene s = test::scene_of(test::make_box_mesh({0, 0, 0}, {2, 2, 2}));
  EXPECT_FALSE(Bvh(s.triangles, s.degenerate).occluded(r));
}

struct Config {
  const char* mesh;
  Real scale;
  bool far;
};

Mesh config_mesh(const Config& c) {
  Mesh m = std::string(c.mesh) == "box" ? test::make_box_mesh({-1, -0.8f, -0.6f}, {1, 0.8f, 0.6f})
                                        : test::make_icosphere(3);
  Vec3 offset = c.far ? Vec3(1000, -700, 400) * c.scale : Vec3();
  return test::transformed(m, c.scale, offset);
}

std::string describe(const Config& c) {
  return std::string(c.mesh) + " scale " + std::to_string(c.scale) + (c.far ? " far" : " centered");
}

const Config kConfigs[] = {
    {"icosphere", 1e-3f, false}, {"icosphere", 1, false}, {"icosphere", 1e3f, false},
    {"icosphere", 1e-3f, true},  {"icosphere", 1, true},  {"icosphere", 1e3f, true},
    {"box", 1e-3f, false},       {"box", 1, false},       {"box", 1e3f, false},
    {"box", 1e-3f, true},        {"box", 1, true},        {"box", 1e3f, true},
};

TEST(Spawn, SpawnedRaysNeverHitTheirOwnTriangle) {
  for (const Config& config : kConfigs) {
    Mesh m = config_mesh(config);
    Scene s = test::scene_of(m);
    Bvh bvh(s.triangles, s.degenerate);
    Vec3 center;
    for (const Vec3& v : m.vertices) center += v / Real(m.vertices.size());
    Rng rng(42);
    int spawned = 0, reflected_self = 0, transmitted_self = 0;
    for (int i = 0; i < 3000; ++i) {
      // Primary rays from inside (even) and from outside (odd).
      Ray primary;
      Vec3 target = center + uniform_on_sphere(rng) * config.scale * Real(0.5);
      primary.o = (i % 2 == 0) ? center + uniform_on_sphere(rng) * config.scale * Real(0.3)
                               : center + uniform_on_sphere(rng) * config.scale * Real(4);
      primary.d = normalize(target - primary.o);
      Hit hit;
      if (!bvh.intersect(primary, &hit)) continue;
      ++spawned;
      Vec3 n_in = face_forward(hit.ng, -primary.d);  // the side the ray came from
      Vec3 up = sample_cosine_hemisphere(rng.uniform(), rng.uniform());
      Hit next;
      if (bvh.intersect(spawn_ray(hit, Frame(n_in).to_world(up)), &next) && next.triangle == hit.triangle) {
        ++reflected_self;
      }
      Vec3 down = sample_cosine_hemisphere(rng.uniform(), rng.uniform());
      if (bvh.intersect(spawn_ray(hit, Frame(-n_in).to_world(down)), &next) && next.triangle == hit.triangle) {
        ++transmitted_self;
      }
    }
    EXPECT_GT(spawned, 2700) << describe(config);
    EXPECT_EQ(reflected_self, 0) << describe(config);
    EXPECT_EQ(transmitted_self, 0) << describe(config);
  }
}

// A hit at a uniformly chosen point of triangle t.
Hit point_on(const Scene& s, uint32_t t, Rng& rng) {
  Real u1 = rng.uniform(), u2 = rng.uniform();
  return sample_point_on_triangle(s.triangles[t], int32_t(t), u1, u2);
}

TEST(Spawn, ShadowRaysBetweenFacingTrianglesAreNotOccludedByTheirEnds) {
  // Inside a closed convex mesh any two surface points see each other: the
  // only candidates for occluders are the two end triangles.
  for (const Config& config : kConfigs) {
    Scene s = test::scene_of(config_mesh(config));
    Bvh bvh(s.triangles, s.degenerate);
    bool box = std::string(config.mesh) == "box";
    Rng rng(43);
    int occluded = 0, tested = 0;
    for (int i = 0; i < 3000; ++i) {
      uint32_t a = rng.next_u32() % uint32_t(s.triangles.size());
      uint32_t b = rng.next_u32() % uint32_t(s.triangles.size());
      // Two points of one plane would make a ray along the surface, which
      // no longer "faces"; on the box that is the same face (2 triangles).
      if (a == b || (box && a / 2 == b / 2)) continue;
      Hit from = point_on(s, a, rng), to = point_on(s, b, rng);
      ++tested;
      occluded += bvh.occluded(spawn_ray_to(from, to.p, to.p_error, to.ng)) ? 1 : 0;
      occluded += bvh.occluded(spawn_ray_to(to, from.p, from.p_error, from.ng)) ? 1 : 0;
    }
    EXPECT_GT(tested, 2000) << describe(config);
    EXPECT_EQ(occluded, 0) << describe(config);
  }
}

TEST(Spawn, ShadowRayToAPointBehindAWallIsOccluded) {
  // The test above cannot pass by never reporting occlusion.
  Scene s;
  test::add_triangle(&s, {-1, -1, 1}, {1, -1, 1}, {0, 2, 1});
  Hit from;
  from.p = Vec3(0, 0, 0);
  from.ng = Vec3(0, 0, 1);
  Ray r = spawn_ray_to(from, Vec3(0, 0, 2), Vec3(), Vec3(0, 0, -1));
  EXPECT_TRUE(Bvh(s.triangles, s.degenerate).occluded(r));
  EXPECT_TRUE(occluded_brute_force(s.triangles, s.degenerate, r));
}

}  // namespace
}  // namespace ps
