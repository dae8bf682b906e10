// The BVH against brute force on synthetic scenes (bit for bit), the shape
// of the built tree, the tie rule, and watertightness of closed meshes.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "geometry/aabb.h"
#include "geometry/bvh.h"
#include "scene/gltf_reader.h"
#include "geometry/bvh_build.h"
#include "geometry/triangle_intersect.h"
#include "math/rng.h"
#include "synthetic_scenes.h"
#include "ray_helpers.h"

namespace ps {
namespace {


using test::add_triangle;
using test::Mesh;
using test::uniform_in_box;
using test::uniform_on_sphere;

bool same_bits(const Vec3& a, const Vec3& b) {
  return real_to_bits(a.x) == real_to_bits(b.x) && real_to_bits(a.y) == real_to_bits(b.y) &&
         real_to_bits(a.z) == real_to_bits(b.z);
}

Aabb scene_bounds(const Scene& s) {
  Aabb b;
  for (const Triangle& t : s.triangles) {
    for (const Vec3& p : t.p) b.grow(p);
  }
  if (b.empty()) {
    b.grow(Vec3(0, 0, 0));
    b.grow(Vec3(1, 1, 1));
  }
  return b;
}

struct Comparison {
  int rays = 0, hits = 0, mismatches = 0;
  std::string first_mismatch;
};

// Everything the two queries return for each ray must agree with brute
// force, bit for bit, on both tiers: the 8-wide walk and the plain walk of
// the binary tree (bvh_plain.h).
Comparison compare_rays(const Scene& scene, const std::vector<Ray>& rays) {
  Comparison c;
  for (Tier tier : {Tier::fast, Tier::plain}) {
    const Bvh bvh(scene.triangles, scene.degenerate, tier);
    const std::string tier_name = tier == Tier::plain ? "plain" : "fast";
    for (size_t i = 0; i < rays.size(); ++i) {
      const Ray& ray = rays[i];
      Hit h_bvh, h_brute;
      bool f_bvh = bvh.intersect(ray, &h_bvh);
      bool f_brute = intersect_brute_force(scene.triangles, scene.degenerate, ray, &h_brute);
      bool o_bvh = bvh.occluded(ray);
      bool o_brute = occluded_brute_force(scene.triangles, scene.degenerate, ray);
      bool same = f_bvh == f_brute && o_bvh == f_bvh && o_brute == f_brute;
      if (same && f_bvh) {
        same = h_bvh.triangle == h_brute.triangle && real_to_bits(h_bvh.t) == real_to_bits(h_brute.t) &&
               real_to_bits(h_bvh.b0) == real_to_bits(h_brute.b0) && real_to_bits(h_bvh.b1) == real_to_bits(h_brute.b1) &&
               real_to_bits(h_bvh.b2) == real_to_bits(h_brute.b2) && same_bits(h_bvh.p, h_brute.p) &&
               same_bits(h_bvh.p_error, h_brute.p_error) && same_bits(h_bvh.ng, h_brute.ng) &&
               h_bvh.t >= ray.tmin && h_bvh.t <= ray.tmax;
      }
      ++c.rays;
      c.hits += f_brute ? 1 : 0;
      if (!same) {
        if (c.mismatches == 0) {
          c.first_mismatch = tier_name + " tier, ray " + std::to_string(i) + ": bvh " + std::to_string(h_bvh.triangle) + " t=" +
                             std::to_string(h_bvh.t) + " brute " + std::to_string(h_brute.triangle) + " t=" +
                             std::to_string(h_brute.t) + " occluded bvh/brute " + std::to_string(o_bvh) + "/" +
                             std::to_string(o_brute);
        }
        ++c.mismatches;
      }
    }
  }
  return c;
}

// Random rays from around the scene in random directions; one in ten gets a
// random finite [tmin, tmax].
Comparison compare_with_brute_force(const Scene& scene, int rays, uint64_t seed) {
  Aabb b = scene_bounds(scene);
  Vec3 margin = b.extent() * Real(0.2);
  Rng rng(seed);
  std::vector<Ray> list;
  for (int i = 0; i < rays; ++i) {
    Ray ray;
    ray.o = uniform_in_box(rng, b.lo() - margin, b.hi() + margin);
    ray.d = uniform_on_sphere(rng);
    if (i % 10 == 0) {
      Real size = length(b.extent());
      ray.tmin = rng.uniform() * size * Real(0.5);
      ray.tmax = ray.tmin + rng.uniform() * size;
    }
    list.push_back(ray);
  }
  return compare_rays(scene, list);
}

// Copies of a few triangles, exact and with rotated vertex order, plus
// coplanar overlapping ones: many exact ties and near-ties in t.
Scene make_coincident_scene() {
  Scene s;
  s.path = "coincident";
  Rng rng(5);
  for (int group = 0; group < 20; ++group) {
    Vec3 a = uniform_in_box(rng, {0, 0, 0}, {1, 1, 1});
    Vec3 b = a + uniform_on_sphere(rng) * Real(0.3);
    Vec3 c = a + uniform_on_sphere(rng) * Real(0.3);
    for (int copy = 0; copy < 6; ++copy) {
      if (copy % 3 == 0) add_triangle(&s, a, b, c);
      if (copy % 3 == 1) add_triangle(&s, b, c, a);
      if (copy % 3 == 2) add_triangle(&s, c, b, a);  // reversed winding
    }
    // Same plane, shifted inside it: overlaps the copies.
    Vec3 shift = (b - a) * Real(0.25) + (c - a) * Real(0.1);
    add_triangle(&s, a + shift, b + shift, c + shift);
  }
  return s;
}

Scene make_scene_with_degenerates() {
  Scene s = test::make_triangle_soup(300, Real(0.1), 9);
  Rng rng(10);
  for (int i = 0; i < 100; ++i) {
    Vec3 a = uniform_in_box(rng, {0, 0, 0}, {1, 1, 1});
    Vec3 d = uniform_on_sphere(rng) * Real(0.1);
    // The reader flags these; the collinear one may keep a tiny nonzero
    // float area, and must be left out all the same.
    if (i % 3 == 0) add_triangle(&s, a, a, a);              // a point
    if (i % 3 == 1) add_triangle(&s, a, a + d, a + d * 2);  // collinear
    if (i % 3 == 2) add_triangle(&s, a, a + d, a);          // repeated vertex
    s.degenerate.back() = 1;
    add_triangle(&s, a, a + Vec3(0.05f, 0, 0), a + Vec3(0, 0.05f, 0.01f));  // a real one after it
  }
  return s;
}

TEST(SlabTest, BoundaryCasesAreInclusive) {
  Aabb box;
  box.grow(Vec3(0, 0, 0));
  box.grow(Vec3(1, 2, 3));
  auto ray = [](const Vec3& o, const Vec3& d) {
    Ray r;
    r.o = o;
    r.d = d;
    return r;
  };
  // Along +x inside the slab y, z: enters at t = 1, leaves at t = 2.
  SlabRay r(ray({-1, 1, 1}, {1, 0, 0}));
  EXPECT_TRUE(slab_test(box, r, 0, kInfinity));
  EXPECT_TRUE(slab_test(box, r, 0, 1));   // tmax exactly at the entry
  EXPECT_FALSE(slab_test(box, r, 0, next_down(1.0f)));
  EXPECT_TRUE(slab_test(box, r, 2, 5));   // tmin exactly at the exit
  EXPECT_FALSE(slab_test(box, r, 2.01f, 5));
  // Lying exactly in the face planes y = 0 and z = 3 with a zero direction
  // component there (0 * inf = NaN): still overlaps; +0 and -0 alike.
  EXPECT_TRUE(slab_test(box, SlabRay(ray({-1, 0, 3}, {1, 0, 0})), 0, kInfinity));
  EXPECT_TRUE(slab_test(box, SlabRay(ray({-1, 2, 0}, {1, -0.0f, -0.0f})), 0, kInfinity));
  // Parallel to a slab but outside it: misses, with either zero sign.
  EXPECT_FALSE(slab_test(box, SlabRay(ray({-1, 2.5f, 1}, {1, 0, 0})), 0, kInfinity));
  EXPECT_FALSE(slab_test(box, SlabRay(ray({-1, -0.5f, 1}, {1, -0.0f, 0})), 0, kInfinity));
  // Pointing away, and an origin inside (t0 < 0 < t1).
  EXPECT_FALSE(slab_test(box, SlabRay(ray({-1, 1, 1}, {-1, 0, 0})), 0, kInfinity));
  EXPECT_TRUE(slab_test(box, SlabRay(ray({0.5f, 1, 1}, normalize(Vec3(-1, 2, -3)))), 0, kInfinity));
}

TEST(Bvh, SyntheticScenesHaveTheExpectedShape) {
  // Guards the generators the other tests rely on: outward windings, closed.
  for (const Mesh& m : {test::make_icosphere(3), test::make_box_mesh({-1, -2, -3}, {4, 5, 6})}) {
    Vec3 center;
    for (const Vec3& v : m.vertices) center += v / Real(m.vertices.size());
    for (const auto& f : m.faces) {
      Triangle t{{m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]}};
      EXPECT_GT(dot(triangle_normal(t), (t.p[0] + t.p[1] + t.p[2]) / 3 - center), 0);
    }
  }
  EXPECT_EQ(test::make_icosphere(3).faces.size(), 1280u);
  EXPECT_EQ(test::make_icosphere(3).vertices.size(), 642u);  // V - E + F = 2: closed
}

TEST(Bvh, MatchesBruteForceOnTriangleSoup) {
  Scene s = test::make_triangle_soup(2000, Real(0.05), 1);
  Comparison c = compare_with_brute_force(s, 10000, 100);
  EXPECT_EQ(c.mismatches, 0) << c.first_mismatch;
  EXPECT_GT(c.hits, c.rays / 10);
}

// From kBvhBlockLeavesFrom triangles the SAH makes leaves of up to 8
// triangles, two blocks of 4 (padded lanes in most).
TEST(Bvh, MatchesBruteForceOnLargeTreesOfBigLeaves) {
  for (const Scene& s : {test::scene_of(test::make_icosphere(6)), test::make_triangle_soup(40000, Real(0.02), 3)}) {
    ASSERT_GE(s.triangles.size(), kBvhBlockLeavesFrom);
    Comparison c = compare_with_brute_force(s, 400, 17);
    EXPECT_EQ(c.mismatches, 0) << c.first_mismatch;
    EXPECT_GT(c.hits, c.rays / 10);
  }
}

TEST(Bvh, MatchesBruteForceOnClosedBox) {
  Scene s = test::scene_of(test::make_box_mesh({-1, -2, -3}, {4, 5, 6}));
  Comparison c = compare_with_brute_force(s, 25000, 101);
  EXPECT_EQ(c.mismatches, 0) << c.first_mismatch;
  EXPECT_GT(c.hits, c.rays / 2);
}

TEST(Bvh, MatchesBruteForceOnIcosphere) {
  Scene s = test::scene_of(test::make_icosphere(3));
  Comparison c = compare_with_brute_force(s, 25000, 102);
  EXPECT_EQ(c.mismatches, 0) << c.first_mismatch;
  EXPECT_GT(c.hits, c.rays / 5);
}

TEST(Bvh, MatchesBruteForceOnCoincidentAndOverlappingTriangles) {
  Scene s = make_coincident_scene();
  Comparison c = compare_with_brute_force(s, 15000, 103);
  EXPECT_EQ(c.mismatches, 0) << c.first_mismatch;
  EXPECT_GT(c.hits, c.rays / 20);
}

TEST(Bvh, MatchesBruteForceWithDegenerateTriangles) {
  Scene s = make_scene_with_degenerates();
  size_t flagged = 0;
  for (uint8_t d : s.degenerate) flagged += d;
  ASSERT_EQ(flagged, 100u);
  Bvh bvh(s.triangles, s.degenerate);
  EXPECT_EQ(bvh.triangle_count(), s.triangles.size() - flagged);
  Comparison c = compare_with_brute_force(s, 10000, 104);
  EXPECT_EQ(c.mismatches, 0) << c.first_mismatch;
  EXPECT_GT(c.hits, c.rays / 10);
}

TEST(Bvh, DegenerateTrianglesAreNeverHitAndKeepTheNumbering) {
  // A degenerate triangle flagged by the reader, even one with a nonzero
  // float area, is left out; the triangle after it keeps number 1.
  Scene s;
  add_triangle(&s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  s.degenerate[0] = 1;
  add_triangle(&s, {0, 0, 1}, {1, 0, 1}, {0, 1, 1});
  // Not flagged, but its normal underflows in float: left out too.
  add_triangle(&s, {0, 0, 2}, {1e-30f, 0, 2}, {0, 1e-30f, 2});
  s.degenerate[2] = 0;
  Bvh bvh(s.triangles, s.degenerate);
  EXPECT_EQ(bvh.triangle_count(), 1u);
  Ray up;
  up.o = Vec3(0.1f, 0.1f, -1);
  up.d = Vec3(0, 0, 1);
  Hit h;
  ASSERT_TRUE(bvh.intersect(up, &h));
  EXPECT_EQ(h.triangle, 1);
  EXPECT_EQ(h.t, 2.0f);
  ASSERT_TRUE(intersect_brute_force(s.triangles, s.degenerate, up, &h));
  EXPECT_EQ(h.triangle, 1);
}

TEST(Bvh, EmptySceneMisses) {
  Scene s;
  Bvh bvh(s.triangles, s.degenerate);
  EXPECT_EQ(bvh.node_count(), 0u);
  EXPECT_EQ(bvh.triangle_count(), 0u);
  Comparison c = compare_with_brute_force(s, 1000, 105);
  EXPECT_EQ(c.mismatches, 0) << c.first_mismatch;
  EXPECT_EQ(c.hits, 0);
  Ray r;
  r.d = Vec3(0, 0, 1);
  Hit h;
  EXPECT_FALSE(bvh.intersect(r, &h));
  EXPECT_FALSE(bvh.occluded(r));
  // All triangles degenerate: the same empty tree.
  Scene only_degenerate;
  add_triangle(&only_degenerate, {0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  EXPECT_EQ(Bvh(only_degenerate.triangles, only_degenerate.degenerate).node_count(), 0u);
}

TEST(Bvh, TiesGoToTheLowerTriangleNumber) {
  // Twenty exact copies: all centroids coincide, so the build halves them
  // into several leaves (of at most 4, or 8 in blocks), and every ray
  // meets all twenty at the same t.
  Scene s;
  add_triangle(&s, {5, 5, 5}, {6, 5, 5}, {5, 6, 5});  // elsewhere: number 0
  for (int i = 0; i < 20; ++i) add_triangle(&s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  std::vector<uint32_t> numbers;
  for (uint32_t i = 0; i < s.triangles.size(); ++i) numbers.push_back(i);
  ASSERT_GT(build_bvh(s.triangles, numbers, false).nodes.size(), 5u);
  for (Tier tier : {Tier::fast, Tier::plain}) {
    const Bvh bvh(s.triangles, s.degenerate, tier);
    Rng rng(6);
    for (int i = 0; i < 200; ++i) {
      Ray r;
      Real b1 = rng.uniform() * 0.5f, b2 = rng.uniform() * 0.5f;
      Vec3 target(b1, b2, 0);
      r.o = target + uniform_on_sphere(rng) * 3;
      r.d = normalize(target - r.o);
      Hit a, b;
      ASSERT_TRUE(bvh.intersect(r, &a));
      ASSERT_TRUE(intersect_brute_force(s.triangles, s.degenerate, r, &b));
      EXPECT_EQ(a.triangle, 1) << (tier == Tier::plain ? "plain" : "fast");
      EXPECT_EQ(b.triangle, 1);
    }
  }
}

TEST(Bvh, TreeIsWellFormed) {
  Scene s = test::make_triangle_soup(2000, Real(0.05), 2);
  std::vector<uint32_t> numbers;
  for (uint32_t i = 0; i < s.triangles.size(); ++i) numbers.push_back(i);
  BvhTree tree = build_bvh(s.triangles, numbers, false);
  std::vector<int> seen(s.triangles.size(), 0);
  for (size_t i = 0; i < tree.nodes.size(); ++i) {
    const BvhNode& n = tree.nodes[i];
    auto contains = [&](const Aabb& box) {
      const Vec3 &lo = n.bounds.lo(), &hi = n.bounds.hi();
      return lo.x <= box.lo().x && lo.y <= box.lo().y && lo.z <= box.lo().z && hi.x >= box.hi().x &&
             hi.y >= box.hi().y && hi.z >= box.hi().z;
    };
    if (n.count > 0) {
      EXPECT_LE(n.count, kBvhMaxScalarLeafTriangles);
      for (uint32_t k = n.offset; k < n.offset + n.count; ++k) {
        uint32_t t = tree.triangles[k];
        ++seen[t];
        Aabb box;
        for (const Vec3& p : s.triangles[t].p) box.grow(p);
        EXPECT_TRUE(contains(box));
      }
    } else {
      // The two children side by side, after their parent.
      ASSERT_LT(n.offset + 1, tree.nodes.size());
      EXPECT_GT(n.offset, i);
      EXPECT_TRUE(contains(tree.nodes[n.offset].bounds));
      EXPECT_TRUE(contains(tree.nodes[n.offset + 1].bounds));
    }
  }
  for (int count : seen) EXPECT_EQ(count, 1);
  EXPECT_LE(bvh_depth(tree.nodes), 30);
}

TEST(Bvh, DepthStaysWithinTheStackOnPathologicalInput) {
  // Triangles at x = 2^i: every SAH split cuts off only the farthest one,
  // which alone would give a tree 120 levels deep.
  Scene s;
  for (int i = 0; i < 120; ++i) {
    Real x = std::ldexp(Real(1), i);
    add_triangle(&s, {x, 0, 0}, {x, 1, 0}, {x, 0, 1});
  }
  std::vector<uint32_t> numbers;
  for (uint32_t i = 0; i < s.triangles.size(); ++i) numbers.push_back(i);
  int depth = bvh_depth(build_bvh(s.triangles, numbers, false).nodes);
  EXPECT_LE(depth, kBvhStackSize);
  EXPECT_GT(depth, 20);  // the input is pathological indeed
  // Rays along +x through every triangle, and back.
  Bvh bvh(s.triangles, s.degenerate);
  for (Real y : {0.1f, 0.3f}) {
    Ray r;
    r.o = Vec3(0.5f, y, 0.2f);
    r.d = Vec3(1, 0, 0);
    Hit h;
    ASSERT_TRUE(bvh.intersect(r, &h));
    EXPECT_EQ(h.triangle, 0);
    r.o.x = 3;
    ASSERT_TRUE(bvh.intersect(r, &h));
    EXPECT_EQ(h.triangle, 2);
    r.d = Vec3(-1, 0, 0);
    ASSERT_TRUE(bvh.intersect(r, &h));
    EXPECT_EQ(h.triangle, 1);
  }
}

TEST(Bvh, MovedBvhStillAnswers) {
  Scene s = test::scene_of(test::make_box_mesh({0, 0, 0}, {1, 1, 1}));
  Bvh a(s.triangles, s.degenerate);
  Bvh b(std::move(a));
  Ray r;
  r.o = Vec3(0.5f, 0.5f, 0.5f);
  r.d = Vec3(0, 0, 1);
  Hit h;
  EXPECT_TRUE(b.intersect(r, &h));
  EXPECT_EQ(h.t, 0.5f);
  Bvh c({}, {});
  c = std::move(b);
  EXPECT_TRUE(c.occluded(r));
}

// Rays aimed exactly at vertices and at points on edges (lerps of two
// vertices of one face) of a closed convex mesh: from a point inside, and
// from outside along the line through such a point (so that the ray truly
// enters the mesh there and does not just graze its silhouette). Either
// way the only possible first hit is the target itself.
int slipped_rays(const Mesh& m, const Vec3& inside_lo, const Vec3& inside_hi, Real outside_distance, int rays,
                 uint64_t seed) {
  Scene s = test::scene_of(m);
  Bvh bvh(s.triangles, s.degenerate);
  Rng rng(seed);
  int slipped = 0;
  for (int i = 0; i < rays; ++i) {
    const auto& f = m.faces[rng.next_u32() % m.faces.size()];
    int k = int(rng.next_u32() % 3);
    Vec3 a = m.vertices[f[size_t(k)]], b = m.vertices[f[size_t((k + 1) % 3)]];
    Vec3 target = (i % 4 == 0) ? a : a + (b - a) * rng.uniform();
    Vec3 inside = uniform_in_box(rng, inside_lo, inside_hi);
    Ray r;
    r.o = (i % 2 == 0) ? inside : target + normalize(target - inside) * outside_distance;
    Real distance = length(target - r.o);
    r.d = (target - r.o) / distance;
    Hit h, brute;
    bool bvh_ok = bvh.intersect(r, &h) && std::abs(h.t - distance) <= 1e-4f * distance;
    bool brute_ok = intersect_brute_force(s.triangles, s.degenerate, r, &brute) &&
                    std::abs(brute.t - distance) <= 1e-4f * distance;
    if (!bvh_ok || !brute_ok) ++slipped;
  }
  return slipped;
}

TEST(Bvh, WatertightAtEdgesAndVerticesOfIcosphere) {
  EXPECT_EQ(slipped_rays(test::make_icosphere(3), {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, 3, 10000, 7), 0);
}

TEST(Bvh, WatertightAtEdgesAndVerticesOfBox) {
  Mesh box = test::make_box_mesh({-1.3f, -0.7f, -2.1f}, {0.9f, 1.1f, 0.3f});
  EXPECT_EQ(slipped_rays(box, {-1.2f, -0.6f, -2}, {0.8f, 1, 0.2f}, 5, 10000, 8), 0);
  // Far from the origin, where the floats are coarse.
  Mesh far = test::transformed(box, 1, {1000, -2000, 3000});
  EXPECT_EQ(slipped_rays(far, Vec3(-1.2f, -0.6f, -2) + Vec3(1000, -2000, 3000),
                         Vec3(0.8f, 1, 0.2f) + Vec3(1000, -2000, 3000), 5, 10000, 9),
            0);
}

TEST(Bvh, MatchesBruteForceOnOneToAFewNodesOfTriangles) {
  // A root that is a leaf (1 triangle), one wide node with some or all
  // slots used, and two levels; large triangles, so that they overlap.
  for (int n : {1, 2, 3, 4, 5, 7, 8, 9, 17, 65}) {
    for (uint64_t seed : {1u, 2u, 3u}) {
      Scene s = test::make_triangle_soup(n, Real(0.3), 60 + seed * 100 + uint64_t(n));
      Comparison c = compare_with_brute_force(s, 2000, seed);
      EXPECT_EQ(c.mismatches, 0) << n << " triangles, seed " << seed << ": " << c.first_mismatch;
      EXPECT_GT(c.hits, 0) << n;
    }
  }
}

// Squares of side 0.5 on a lattice, in the planes x, y or z = i / 2, each
// present with probability 0.35: many boxes share face planes, and many
// triangles share their edges with those planes.
Scene make_lattice_scene(uint64_t seed) {
  Scene s;
  Rng rng(seed);
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 3; ++k) {
          if (rng.uniform() >= Real(0.35)) continue;
          auto at = [&](int u, int v) {
            Real p[3];
            p[axis] = Real(i) * Real(0.5);
            p[(axis + 1) % 3] = Real(j + u) * Real(0.5);
            p[(axis + 2) % 3] = Real(k + v) * Real(0.5);
            return Vec3(p[0], p[1], p[2]);
          };
          add_triangle(&s, at(0, 0), at(1, 0), at(1, 1));
          add_triangle(&s, at(0, 0), at(1, 1), at(0, 1));
        }
      }
    }
  }
  return s;
}

// Rays from lattice points (on the face planes of the boxes and often on
// the squares themselves) along an axis, in a coordinate plane or in any
// direction, zero components of either sign: the slab test's 0 * inf =
// NaN case wherever the origin lies on a box's face plane.
std::vector<Ray> lattice_rays(int count, uint64_t seed) {
  Rng rng(seed);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    Ray r;
    Real o[3], d[3];
    for (int a = 0; a < 3; ++a) {
      // Lattice coordinates (-0.5 to 2) and points halfway between them.
      o[a] = Real(int(rng.next_u32() % 11) - 2) * Real(0.25);
      int pick = int(rng.next_u32() % 3);
      d[a] = pick == 0 ? Real(0) : pick == 1 ? Real(-0.0f) : rng.uniform() - Real(0.5);
    }
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) d[rng.next_u32() % 3] = rng.next_u32() % 2 ? 1 : -1;
    r.o = Vec3(o[0], o[1], o[2]);
    r.d = Vec3(d[0], d[1], d[2]);
    if (i % 7 == 0) r.tmax = rng.uniform() * 2;
    rays.push_back(r);
  }
  return rays;
}

TEST(Bvh, MatchesBruteForceForRaysInTheBoxesFacePlanes) {
  for (uint64_t seed : {1u, 2u, 3u, 4u}) {
    Scene s = make_lattice_scene(seed);
    Comparison c = compare_rays(s, lattice_rays(20000, seed));
    EXPECT_EQ(c.mismatches, 0) << "seed " << seed << ": " << c.first_mismatch;
    EXPECT_GT(c.hits, c.rays / 10);
  }
}

TEST(Bvh, MatchesBruteForceOnThePathologicalTree) {
  // The unbalanced tree of DepthStaysWithinTheStackOnPathologicalInput,
  // walked by rays along +-x from between its first 22 triangles (the
  // deepest levels; farther out a triangle of size 1 is below the error
  // bound of t at its distance, and even brute force finds no hit).
  Scene s;
  for (int i = 0; i < 120; ++i) {
    Real x = std::ldexp(Real(1), i);
    add_triangle(&s, {x, 0, 0}, {x, 1, 0}, {x, 0, 1});
  }
  Rng rng(12);
  std::vector<Ray> rays;
  for (int i = 0; i < 5000; ++i) {
    Ray r;
    r.o = Vec3(std::ldexp(Real(1), int(rng.next_u32() % 22)) * Real(1.5), rng.uniform() * Real(0.6),
               rng.uniform() * Real(0.6));
    Real slope = i % 4 < 2 ? 0 : (rng.uniform() - Real(0.5)) * Real(1e-3);  // half exactly along x
    r.d = normalize(Vec3(i % 2 ? 1 : -1, slope, 0));
    rays.push_back(r);
  }
  Comparison c = compare_rays(s, rays);
  EXPECT_EQ(c.mismatches, 0) << c.first_mismatch;
  EXPECT_GT(c.hits, c.rays / 2);
}

}  // namespace
}  // namespace ps

namespace ps {
namespace {

// The three committed scenes: 100,000 random rays each, BVH against brute force.
TEST(Bvh, MatchesBruteForceOnTheProjectScenes) {
  for (const char* name : {"door", "darkroom", "cornell"}) {
    Scene s = read_gltf(std::string(PHOTONSHOOT_SOURCE_DIR) + "/scenes/" + name + ".gltf");
    Comparison c = compare_with_brute_force(s, 100000, 7);
    EXPECT_EQ(c.mismatches, 0) << name << ": " << c.first_mismatch;
    EXPECT_GT(c.hits, c.rays / 4) << name;  // rays start around the scene too, so some miss it
  }
}

}  // namespace
}  // namespace ps
