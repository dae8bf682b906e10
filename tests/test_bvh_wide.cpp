// The wide BVH: its slab test against the scalar one, lane by lane and bit
// for bit, and the collapse of the binary tree (every leaf once, boxes
// containing what they hold, the depth no deeper than the binary tree's).
// The queries on the wide tree against brute force are in test_bvh.cpp.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "geometry/aabb.h"
#include "geometry/bvh_build.h"
#include "geometry/bvh_wide.h"
#include "geometry/bvh_wide_slab.h"
#include "math/rng.h"
#include "synthetic_scenes.h"
#include "ray_helpers.h"

namespace ps {
namespace {


using test::add_triangle;
using test::uniform_in_box;
using test::uniform_on_sphere;

// A box with corners on a coarse grid (exact coordinates, shared planes
// between boxes), flat on an axis now and then.
Aabb grid_box(Rng& rng) {
  Aabb b;
  Vec3 lo(Real(int(rng.next_u32() % 5)), Real(int(rng.next_u32() % 5)), Real(int(rng.next_u32() % 5)));
  Vec3 size(Real(int(rng.next_u32() % 3)), Real(int(rng.next_u32() % 3)), Real(1 + int(rng.next_u32() % 2)));
  b.grow(lo * Real(0.5));
  b.grow((lo + size) * Real(0.5));
  return b;
}

// Rays that stress the slab test: aimed at a corner or an edge point of a
// box (near and far distances equal up to rounding, where kSlabFarScale
// decides), along an axis or in a coordinate plane with the origin on the
// boxes' face planes (0 * inf = NaN), starting on a face, or random.
Ray stress_ray(Rng& rng, const Aabb& target) {
  Ray r;
  int kind = int(rng.next_u32() % 4);
  Vec3 c0 = target.lo(), c1 = target.hi();
  if (kind == 0) {
    // A corner or a point on an edge of the box, from a random origin.
    Vec3 p(rng.next_u32() % 2 ? c1.x : c0.x, rng.next_u32() % 2 ? c1.y : c0.y, rng.next_u32() % 2 ? c1.z : c0.z);
    int axis = int(rng.next_u32() % 4);  // 3: a corner
    if (axis < 3) {
      Real lo = c0[axis], hi = c1[axis];
      Real v = lo + (hi - lo) * rng.uniform();
      p = Vec3(axis == 0 ? v : p.x, axis == 1 ? v : p.y, axis == 2 ? v : p.z);
    }
    r.o = uniform_in_box(rng, {-2, -2, -2}, {5, 5, 5});
    r.d = normalize(p - r.o);
  } else if (kind == 1) {
    // Grid origin (on the face planes of many boxes), zero components of
    // either sign.
    r.o = Vec3(Real(int(rng.next_u32() % 7) - 1) * Real(0.5), Real(int(rng.next_u32() % 7) - 1) * Real(0.5),
               Real(int(rng.next_u32() % 7) - 1) * Real(0.5));
    Real comp[3];
    for (Real& v : comp) {
      int pick = int(rng.next_u32() % 4);
      v = pick == 0 ? Real(0) : pick == 1 ? Real(-0.0f) : (rng.uniform() - Real(0.5));
    }
    if (comp[0] == 0 && comp[1] == 0 && comp[2] == 0) comp[rng.next_u32() % 3] = 1;
    r.d = Vec3(comp[0], comp[1], comp[2]);
  } else if (kind == 2) {
    // Starting on a face of the box.
    Vec3 p = uniform_in_box(rng, c0, c1);
    int axis = int(rng.next_u32() % 3);
    Real side = rng.next_u32() % 2 ? c1[axis] : c0[axis];
    r.o = Vec3(axis == 0 ? side : p.x, axis == 1 ? side : p.y, axis == 2 ? side : p.z);
    r.d = uniform_on_sphere(rng);
  } else {
    r.o = uniform_in_box(rng, {-2, -2, -2}, {5, 5, 5});
    r.d = uniform_on_sphere(rng);
  }
  r.tmin = 0;
  r.tmax = kInfinity;
  int interval = int(rng.next_u32() % 4);
  if (interval == 1) r.tmax = rng.uniform() * 6;
  if (interval == 2) r.tmin = rng.uniform() * 3;
  return r;
}

TEST(WideSlabTest, MatchesTheScalarTestLaneByLane) {
  Rng rng(31);
  int hits = 0, misses = 0;
  for (int n = 0; n < 40000; ++n) {
    BvhWideNode node;
    Aabb boxes[kBvhWidth];
    for (int i = 0; i < kBvhWidth; ++i) {
      boxes[i] = grid_box(rng);
      for (int axis = 0; axis < 3; ++axis) {
        node.bounds[axis][0][i] = boxes[i].lo()[axis];
        node.bounds[axis][1][i] = boxes[i].hi()[axis];
      }
    }
    node.children = kBvhWidth;
    Ray ray = stress_ray(rng, boxes[rng.next_u32() % kBvhWidth]);
    SlabRay scalar(ray);
    WideSlabRay wide(ray, ray.tmin);
    float entry[kBvhWidth];
    int mask = wide_slab_test(node, wide, ray.tmax, entry);
    for (int i = 0; i < kBvhWidth; ++i) {
      Real scalar_entry;
      bool scalar_hit = slab_test(boxes[i], scalar, ray.tmin, ray.tmax, &scalar_entry);
      bool wide_hit = (mask >> i & 1) != 0;
      ASSERT_EQ(wide_hit, scalar_hit) << "node " << n << " lane " << i;
      ASSERT_EQ(real_to_bits(entry[i]), real_to_bits(scalar_entry)) << "node " << n << " lane " << i;
      (scalar_hit ? hits : misses) += 1;
    }
  }
  // Both outcomes are common, so the comparison means something.
  EXPECT_GT(hits, 20000);
  EXPECT_GT(misses, 20000);
}

TEST(WideSlabTest, ZeroDirectionOnAFacePlaneStillOverlaps) {
  // The NaN case of the scalar test, in every lane: the ray runs in the
  // planes y = 0 and z = 3 of the box [0,1]x[0,2]x[0,3], +0 and -0 alike.
  BvhWideNode node;
  for (int i = 0; i < kBvhWidth; ++i) {
    Real hi[3] = {1, 2, 3};
    for (int axis = 0; axis < 3; ++axis) {
      node.bounds[axis][0][i] = 0;
      node.bounds[axis][1][i] = hi[axis];
    }
  }
  for (Real zero : {0.0f, -0.0f}) {
    Ray r;
    r.o = Vec3(-1, 0, 3);
    r.d = Vec3(1, zero, zero);
    float entry[kBvhWidth];
    int all = (1 << kBvhWidth) - 1;
    EXPECT_EQ(wide_slab_test(node, WideSlabRay(r, 0), kInfinity, entry), all);
    EXPECT_EQ(entry[0], 1.0f);
    r.o.y = 2.5f;  // parallel to the y slab but outside it
    EXPECT_EQ(wide_slab_test(node, WideSlabRay(r, 0), kInfinity, entry), 0);
  }
}

std::vector<uint32_t> all_numbers(const Scene& s) {
  std::vector<uint32_t> numbers;
  for (uint32_t i = 0; i < s.triangles.size(); ++i) numbers.push_back(i);
  return numbers;
}

bool contains(const Aabb& outer, const Aabb& inner) {
  return outer.lo().x <= inner.lo().x && outer.lo().y <= inner.lo().y && outer.lo().z <= inner.lo().z &&
         outer.hi().x >= inner.hi().x && outer.hi().y >= inner.hi().y && outer.hi().z >= inner.hi().z;
}

Aabb child_box(const BvhWideNode& node, int i) {
  Aabb b;
  b.corner[0] = Vec3(node.bounds[0][0][i], node.bounds[1][0][i], node.bounds[2][0][i]);
  b.corner[1] = Vec3(node.bounds[0][1][i], node.bounds[1][1][i], node.bounds[2][1][i]);
  return b;
}

// Every leaf of the binary tree exactly once, as a leaf child with the same
// triangles; every box contains what it holds; unused slots are empty
// boxes; interior children come after their parent; no more than
// kBvhWidth children, and at least 2 but for a root that is a leaf.
void expect_well_formed(const Scene& s, const std::string& name) {
  BvhTree tree = build_bvh(s.triangles, all_numbers(s), false);
  std::vector<BvhWideNode> wide = collapse_bvh(tree.nodes);
  ASSERT_FALSE(wide.empty()) << name;
  std::vector<int> seen(s.triangles.size(), 0);
  size_t binary_leaves = 0;
  for (const BvhNode& n : tree.nodes) binary_leaves += n.count > 0 ? 1 : 0;
  size_t wide_leaves = 0;
  for (size_t w = 0; w < wide.size(); ++w) {
    const BvhWideNode& node = wide[w];
    ASSERT_GE(node.children, 1u) << name;
    ASSERT_LE(node.children, uint32_t(kBvhWidth)) << name;
    if (node.children == 1) {
      EXPECT_EQ(w, 0u) << name;
      EXPECT_GT(node.count[0], 0) << name;
    }
    for (int i = 0; i < kBvhWidth; ++i) {
      Aabb box = child_box(node, i);
      if (uint32_t(i) >= node.children) {
        EXPECT_TRUE(box.empty()) << name;
        continue;
      }
      if (node.count[i] > 0) {
        ++wide_leaves;
        for (uint32_t k = node.offset[i]; k < node.offset[i] + node.count[i]; ++k) {
          uint32_t t = tree.triangles[k];
          ++seen[t];
          Aabb tri;
          for (const Vec3& p : s.triangles[t].p) tri.grow(p);
          EXPECT_TRUE(contains(box, tri)) << name;
        }
      } else {
        ASSERT_LT(node.offset[i], wide.size()) << name;
        EXPECT_GT(node.offset[i], w) << name;
        const BvhWideNode& child = wide[node.offset[i]];
        for (uint32_t j = 0; j < child.children; ++j) EXPECT_TRUE(contains(box, child_box(child, int(j)))) << name;
      }
    }
  }
  EXPECT_EQ(wide_leaves, binary_leaves) << name;
  for (int count : seen) EXPECT_EQ(count, 1) << name;
  EXPECT_LE(bvh_wide_depth(wide), bvh_depth(tree.nodes)) << name;
}

TEST(BvhWide, CollapseKeepsEveryLeafOnce) {
  for (int n : {1, 2, 3, 4, 5, 8, 9, 17, 64, 2000}) {
    expect_well_formed(test::make_triangle_soup(n, Real(0.05), uint64_t(40 + n)), "soup " + std::to_string(n));
  }
  expect_well_formed(test::scene_of(test::make_icosphere(3)), "icosphere");
}

TEST(BvhWide, EmptyTreeCollapsesToNothing) {
  EXPECT_TRUE(collapse_bvh({}).empty());
  EXPECT_EQ(bvh_wide_depth({}), 0);
}

TEST(BvhWide, FullerNodesAndFewerLevelsOnALargeSoup) {
  // The collapse puts more than 3 children in a node on average (the
  // bottom of a greedy top-down collapse leaves some nodes with 2 or 3)
  // and halves the depth at least.
  Scene s = test::make_triangle_soup(2000, Real(0.05), 3);
  BvhTree tree = build_bvh(s.triangles, all_numbers(s), false);
  std::vector<BvhWideNode> wide = collapse_bvh(tree.nodes);
  size_t children = 0;
  for (const BvhWideNode& node : wide) children += node.children;
  EXPECT_GT(children, 3 * wide.size());
  EXPECT_LT(bvh_wide_depth(wide), bvh_depth(tree.nodes) / 2);
}

TEST(BvhWide, DepthOfAPathologicalTreeStaysWithinTheStack) {
  // Triangles at x = 2^i (as in test_bvh.cpp): a binary tree of about 35
  // levels, which the wide tree may not deepen.
  Scene s;
  for (int i = 0; i < 120; ++i) {
    Real x = std::ldexp(Real(1), i);
    add_triangle(&s, {x, 0, 0}, {x, 1, 0}, {x, 0, 1});
  }
  BvhTree tree = build_bvh(s.triangles, all_numbers(s), false);
  std::vector<BvhWideNode> wide = collapse_bvh(tree.nodes);
  EXPECT_LE(bvh_wide_depth(wide), bvh_depth(tree.nodes));
  EXPECT_LE(bvh_wide_depth(wide), kBvhStackSize);
  expect_well_formed(s, "pathological");
}

}  // namespace
}  // namespace ps
