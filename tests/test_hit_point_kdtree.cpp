// The hit point kd-tree against brute force: every query's set of hit
// points must be exactly the set a loop over all points finds, on random
// inputs and on the degenerate ones (empty, single, coincident, radius 0,
// points exactly on the radius).
#include "hitpoints/hit_point_kdtree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "math/real.h"
#include "math/rng.h"

namespace ps {
namespace {

// The containment rule written out again (closed ball, Real arithmetic,
// the same order of operations as in_ball), so the tree is checked against
// the definition, not against itself.
bool contains(const Vec3& p, Real r, const Vec3& q) {
  Real dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
  return dx * dx + dy * dy + dz * dz <= r * r;
}

struct HitPoints {
  std::vector<Vec3> p;
  std::vector<Real> r;
};

std::vector<uint32_t> brute_containing(const HitPoints& h, const Vec3& q) {
  std::vector<uint32_t> out;
  for (uint32_t j = 0; j < h.p.size(); ++j)
    if (contains(h.p[j], h.r[j], q)) out.push_back(j);
  return out;
}

std::vector<uint32_t> brute_within(const HitPoints& h, const Vec3& q, Real d) {
  std::vector<uint32_t> out;
  for (uint32_t j = 0; j < h.p.size(); ++j)
    if (contains(h.p[j], d, q)) out.push_back(j);
  return out;
}

// The tree's answers, sorted (the tree visits in its own order). Visiting
// a point twice would show up as a duplicate and fail the comparison.
std::vector<uint32_t> tree_containing(const HitPointKdTree& t, const Vec3& q) {
  std::vector<uint32_t> out;
  t.for_each_containing(q, [&](uint32_t j) { out.push_back(j); });
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<uint32_t> tree_within(const HitPointKdTree& t, const Vec3& q, Real d) {
  std::vector<uint32_t> out;
  t.for_each_within(q, d, [&](uint32_t j) { out.push_back(j); });
  std::sort(out.begin(), out.end());
  return out;
}

// The early-exit queries with every hit point accepted.
bool any_containing(const HitPointKdTree& t, const Vec3& q) {
  return t.any_containing_if(q, [](uint32_t) { return true; });
}
bool any_within(const HitPointKdTree& t, const Vec3& q, Real d) {
  return t.any_within_if(q, d, [](uint32_t) { return true; });
}

Vec3 random_point(Rng& rng, Real lo, Real hi) {
  Real s = hi - lo;
  return {lo + s * rng.uniform(), lo + s * rng.uniform(), lo + s * rng.uniform()};
}

// 10^4 hit points: a uniform cloud, a dense cluster, and a flat sheet (a
// wall seen by the camera), with radii over two decades and a few zeros.
HitPoints random_hit_points(uint64_t seed) {
  Rng rng(seed);
  HitPoints h;
  for (int k = 0; k < 10000; ++k) {
    Vec3 p;
    if (k % 3 == 0) p = random_point(rng, 0, 1);
    else if (k % 3 == 1) p = Vec3(0.3f, 0.6f, 0.2f) + random_point(rng, -0.02f, 0.02f);
    else p = Vec3(rng.uniform(), rng.uniform(), 0.75f);
    Real u = rng.uniform();
    h.p.push_back(p);
    h.r.push_back(k % 97 == 0 ? Real(0) : Real(0.001) + Real(0.08) * u * u * u);
  }
  return h;
}

// Queries: random in a box a little larger than the points', and at the
// hit points themselves (where radius-0 points must be found).
std::vector<Vec3> random_queries(const HitPoints& h, uint64_t seed, int count) {
  Rng rng(seed);
  std::vector<Vec3> q;
  for (int k = 0; k < count; ++k) {
    if (k % 4 == 0) q.push_back(h.p[rng.next_u32() % h.p.size()]);
    else q.push_back(random_point(rng, -0.1f, 1.1f));
  }
  return q;
}

TEST(HitPointKdTree, RandomContainingMatchesBruteForce) {
  HitPoints h = random_hit_points(1);
  HitPointKdTree tree(h.p, h.r);
  ASSERT_EQ(tree.size(), h.p.size());
  size_t found = 0, mismatches = 0, any_mismatches = 0;
  for (const Vec3& q : random_queries(h, 2, 10000)) {
    std::vector<uint32_t> want = brute_containing(h, q);
    if (tree_containing(tree, q) != want) ++mismatches;
    if (any_containing(tree, q) != !want.empty()) ++any_mismatches;
    found += want.size();
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(any_mismatches, 0u);
  EXPECT_GT(found, 10000u);  // the queries do hit something: the test is not vacuous
}

// The filtered early-exit queries (RAPT's and the paper's visibility tests)
// agree with brute force filtered by the same predicate.
TEST(HitPointKdTree, FilteredAnyQueriesMatchBruteForce) {
  HitPoints h = random_hit_points(5);
  HitPointKdTree tree(h.p, h.r);
  auto odd = [](uint32_t j) { return j % 2 == 1; };
  size_t mismatches = 0, positives = 0;
  const Real d = Real(0.01);
  for (const Vec3& q : random_queries(h, 6, 10000)) {
    bool want_containing = false, want_within = false;
    for (uint32_t j : brute_containing(h, q)) want_containing |= odd(j);
    for (uint32_t j : brute_within(h, q, d)) want_within |= odd(j);
    mismatches += tree.any_containing_if(q, odd) != want_containing;
    mismatches += tree.any_within_if(q, d, odd) != want_within;
    positives += want_containing + want_within;
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(positives, 1000u);
  EXPECT_FALSE(tree.any_containing_if(h.p[1], [](uint32_t) { return false; }));
}

TEST(HitPointKdTree, RandomWithinMatchesBruteForce) {
  HitPoints h = random_hit_points(3);
  HitPointKdTree tree(h.p, h.r);
  std::vector<Vec3> queries = random_queries(h, 4, 10000);
  const Real distances[] = {0, 0.005f, 0.03f, 0.2f};
  size_t found = 0, mismatches = 0, any_mismatches = 0, any_true = 0;
  for (size_t k = 0; k < queries.size(); ++k) {
    Real d = distances[k % 4];
    std::vector<uint32_t> want = brute_within(h, queries[k], d);
    if (tree_within(tree, queries[k], d) != want) ++mismatches;
    bool any = any_within(tree, queries[k], d);
    if (any != !want.empty()) ++any_mismatches;
    any_true += any;
    found += want.size();
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(any_mismatches, 0u);
  EXPECT_GT(found, 10000u);
  EXPECT_GT(any_true, 1000u);
  EXPECT_LT(any_true, queries.size());  // and some find nothing
}

TEST(HitPointKdTree, PointExactlyOnTheRadiusCounts) {
  // 1^2 = 1 and 3^2 + 4^2 = 5^2 are exact in float.
  HitPoints h;
  h.p = {Vec3(0, 0, 0), Vec3(10, 0, 0)};
  h.r = {1, 5};
  // Embed them among far-away points so the pruning of inner nodes is
  // exercised too, not only a single leaf.
  Rng rng(5);
  for (int k = 0; k < 500; ++k) {
    h.p.push_back(random_point(rng, 100, 200));
    h.r.push_back(1);
  }
  for (size_t n : {size_t(2), h.p.size()}) {
    HitPoints sub{{h.p.begin(), h.p.begin() + long(n)}, {h.r.begin(), h.r.begin() + long(n)}};
    HitPointKdTree tree(sub.p, sub.r);
    EXPECT_EQ(tree_containing(tree, Vec3(1, 0, 0)), std::vector<uint32_t>{0});
    EXPECT_EQ(tree_containing(tree, Vec3(0, -1, 0)), std::vector<uint32_t>{0});
    EXPECT_TRUE(tree_containing(tree, Vec3(next_up(1), 0, 0)).empty());
    EXPECT_EQ(tree_containing(tree, Vec3(13, 4, 0)), std::vector<uint32_t>{1});
    EXPECT_TRUE(tree_containing(tree, Vec3(13, next_up(4), 0)).empty());
    EXPECT_TRUE(any_containing(tree, Vec3(7, 0, 4)));  // (-3, 0, 4) from point 1
    // Fixed radius: q = (3, 4, 0) is exactly 5 from point 0 and 7.6 from point 1.
    EXPECT_EQ(tree_within(tree, Vec3(3, 4, 0), 5), std::vector<uint32_t>{0});
    EXPECT_TRUE(tree_within(tree, Vec3(3, 4, 0), next_down(5)).empty());
    EXPECT_TRUE(any_within(tree, Vec3(3, 4, 0), 5));
    EXPECT_FALSE(any_within(tree, Vec3(3, 4, 0), next_down(5)));
    // The brute force agrees on all of them.
    EXPECT_EQ(brute_containing(sub, Vec3(1, 0, 0)), std::vector<uint32_t>{0});
    EXPECT_TRUE(brute_within(sub, Vec3(3, 4, 0), next_down(5)).empty());
  }
}

TEST(HitPointKdTree, EmptyTreeFindsNothing) {
  HitPointKdTree default_tree;
  HitPointKdTree built(std::vector<Vec3>{}, std::vector<Real>{});
  for (const HitPointKdTree* t : {&default_tree, &built}) {
    EXPECT_TRUE(t->empty());
    EXPECT_EQ(t->node_count(), 0u);
    EXPECT_TRUE(tree_containing(*t, Vec3(0, 0, 0)).empty());
    EXPECT_TRUE(tree_within(*t, Vec3(0, 0, 0), 1e30f).empty());
    EXPECT_FALSE(any_containing(*t, Vec3(0, 0, 0)));
    EXPECT_FALSE(any_within(*t, Vec3(0, 0, 0), 1e30f));
    EXPECT_EQ(t->max_radius(), 0);
  }
}

TEST(HitPointKdTree, SinglePoint) {
  HitPointKdTree tree({Vec3(1, 2, 3)}, {0.5f});
  EXPECT_EQ(tree.node_count(), 1u);
  EXPECT_EQ(tree_containing(tree, Vec3(1, 2, 3.5f)), std::vector<uint32_t>{0});
  EXPECT_TRUE(tree_containing(tree, Vec3(1, 2, 3.6f)).empty());
  EXPECT_TRUE(any_within(tree, Vec3(1, 2, 5), 2));
  EXPECT_FALSE(any_within(tree, Vec3(1, 2, 5), 1.9f));
  EXPECT_EQ(tree.max_radius(), 0.5f);
}

TEST(HitPointKdTree, CoincidentPointsWithDifferentRadii) {
  // 1000 hit points at one place, radius j / 1000: a query at distance d
  // finds exactly those with r_j >= d, each once.
  HitPoints h;
  for (int j = 0; j < 1000; ++j) {
    h.p.push_back(Vec3(0.25f, 0.5f, 0.75f));
    h.r.push_back(Real(j) / 1000);
  }
  HitPointKdTree tree(h.p, h.r);
  // Median splits still halve (by hit point number): a complete tree.
  size_t leaves = 1;
  while (1000 > leaves * HitPointKdTree::kLeafSize) leaves *= 2;
  EXPECT_EQ(tree.node_count(), 2 * leaves - 1);
  for (Real d : {0.0f, 0.1f, 0.5f, 0.999f, 1.5f}) {
    Vec3 q(0.25f + d, 0.5f, 0.75f);
    std::vector<uint32_t> want = brute_containing(h, q);
    EXPECT_EQ(tree_containing(tree, q), want) << "d = " << d;
    EXPECT_EQ(tree_within(tree, q, d), brute_within(h, q, d)) << "d = " << d;
  }
  EXPECT_EQ(tree_containing(tree, Vec3(0.25f, 0.5f, 0.75f)).size(), 1000u);
  EXPECT_EQ(tree_containing(tree, Vec3(0.25f, 0.5f, 0.75f + 0.5f)).size(), 500u);
  EXPECT_TRUE(tree_containing(tree, Vec3(0.25f, 0.5f, 0.75f + 1.5f)).empty());
}

TEST(HitPointKdTree, AllPointsIdentical) {
  HitPoints h{std::vector<Vec3>(777, Vec3(-3, 0, 8)), std::vector<Real>(777, 0.125f)};
  HitPointKdTree tree(h.p, h.r);
  std::vector<uint32_t> all(777);
  for (uint32_t j = 0; j < 777; ++j) all[j] = j;
  EXPECT_EQ(tree_containing(tree, Vec3(-3, 0.125f, 8)), all);
  EXPECT_TRUE(tree_containing(tree, Vec3(-3, next_up(0.125f), 8)).empty());
  EXPECT_EQ(tree_within(tree, Vec3(-3, 0, 8), 0), all);
}

TEST(HitPointKdTree, RadiusZeroPointsOnlyAtTheirPosition) {
  HitPoints h = random_hit_points(6);
  std::fill(h.r.begin(), h.r.end(), Real(0));
  HitPointKdTree tree(h.p, h.r);
  size_t mismatches = 0, found = 0;
  for (uint32_t j = 0; j < h.p.size(); j += 7) {
    std::vector<uint32_t> at = tree_containing(tree, h.p[j]);
    if (at != brute_containing(h, h.p[j])) ++mismatches;
    found += std::count(at.begin(), at.end(), j);
    Vec3 beside(next_up(h.p[j].x), h.p[j].y, h.p[j].z);
    if (tree_containing(tree, beside) != brute_containing(h, beside)) ++mismatches;
    if (any_containing(tree, beside)) ++mismatches;  // no other point sits there
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(found, (h.p.size() + 6) / 7);
}

// The largest radius, which the chain pass checks r_vis against (Section
// 4.3): the maximum over every point, wherever it sits in the tree.
TEST(HitPointKdTree, MaxRadiusIsTheLargestOfAllPoints) {
  HitPoints h = random_hit_points(8);
  EXPECT_EQ(HitPointKdTree(h.p, h.r).max_radius(), *std::max_element(h.r.begin(), h.r.end()));
  for (size_t at : {size_t(0), size_t(4321), h.r.size() - 1}) {
    HitPoints with = h;
    with.r[at] = Real(0.5);  // above every other radius (at most 0.081)
    HitPointKdTree tree(with.p, with.r);
    EXPECT_EQ(tree.max_radius(), Real(0.5)) << "at " << at;
  }
  std::fill(h.r.begin(), h.r.end(), Real(0));
  EXPECT_EQ(HitPointKdTree(h.p, h.r).max_radius(), 0);
}

TEST(HitPointKdTree, SameInputSameVisitingOrder) {
  HitPoints h = random_hit_points(11);
  HitPointKdTree a(h.p, h.r), b;
  b.build(h.p, h.r);
  b.build(h.p, h.r);  // rebuilding reuses the tree and gives the same one
  ASSERT_EQ(a.node_count(), b.node_count());
  for (const Vec3& q : random_queries(h, 12, 500)) {
    std::vector<uint32_t> va, vb;
    a.for_each_within(q, 0.1f, [&](uint32_t j) { va.push_back(j); });
    b.for_each_within(q, 0.1f, [&](uint32_t j) { vb.push_back(j); });
    ASSERT_EQ(va, vb);
  }
}

// The tree the header specifies, built the slow way: per node the bounds
// by a loop, the widest axis (max_dimension's tie rule), a full sort by
// (coordinate, number), the first half to the first child; leaves in hit
// point order. Appends the leaves' hit points in depth-first order (the
// order every query visits them in) and counts the nodes.
void reference_tree(const HitPoints& h, std::vector<uint32_t> points, std::vector<uint32_t>* order,
                    size_t* nodes) {
  ++*nodes;
  if (points.size() <= HitPointKdTree::kLeafSize) {
    std::sort(points.begin(), points.end());
    order->insert(order->end(), points.begin(), points.end());
    return;
  }
  Vec3 lo = h.p[points[0]], hi = lo;
  for (uint32_t j : points) {
    lo = Vec3(std::min(lo.x, h.p[j].x), std::min(lo.y, h.p[j].y), std::min(lo.z, h.p[j].z));
    hi = Vec3(std::max(hi.x, h.p[j].x), std::max(hi.y, h.p[j].y), std::max(hi.z, h.p[j].z));
  }
  Vec3 e = hi - lo;
  int axis = (e.x > e.y) ? (e.x > e.z ? 0 : 2) : (e.y > e.z ? 1 : 2);
  std::sort(points.begin(), points.end(), [&](uint32_t a, uint32_t b) {
    Real ca = h.p[a][axis], cb = h.p[b][axis];
    return ca < cb || (ca == cb && a < b);
  });
  size_t mid = points.size() / 2;
  reference_tree(h, std::vector<uint32_t>(points.begin(), points.begin() + mid), order, nodes);
  reference_tree(h, std::vector<uint32_t>(points.begin() + mid, points.end()), order, nodes);
}

// Points with negative coordinates, -0 beside +0, and many equal
// coordinates (a grid), where the median order's ties decide the halves.
HitPoints signed_grid_hit_points(uint64_t seed) {
  Rng rng(seed);
  HitPoints h;
  const Real values[] = {-0.5f, -0.25f, -0.0f, 0.0f, 0.125f, 0.5f};
  for (int k = 0; k < 3000; ++k) {
    Vec3 p(values[rng.next_u32() % 6], values[rng.next_u32() % 6], values[rng.next_u32() % 6]);
    if (k % 5 == 0) p = random_point(rng, -1, 1);
    h.p.push_back(p);
    h.r.push_back(Real(0.01) + Real(0.2) * rng.uniform());
  }
  return h;
}

TEST(HitPointKdTree, VisitingOrderIsTheSpecifiedTree) {
  for (const HitPoints& h : {random_hit_points(13), signed_grid_hit_points(14)}) {
    std::vector<uint32_t> all(h.p.size()), want;
    for (uint32_t j = 0; j < all.size(); ++j) all[j] = j;
    size_t nodes = 0;
    reference_tree(h, all, &want, &nodes);
    for (Tier tier : {Tier::fast, Tier::plain}) {
      HitPointKdTree tree(h.p, h.r, tier);
      EXPECT_EQ(tree.node_count(), nodes);
      std::vector<uint32_t> got;
      tree.for_each_within(Vec3(0, 0, 0), Real(10), [&](uint32_t j) { got.push_back(j); });
      EXPECT_EQ(got, want) << (tier == Tier::plain ? "plain" : "fast") << " build";
    }
  }
}

// Every size from one point to a few levels: a root that is a leaf, a
// node whose halves are both leaves (made straight from its split order),
// and their mix, each the specified tree with brute force's answers.
TEST(HitPointKdTree, SmallTreesAreTheSpecifiedTree) {
  const HitPoints cloud = signed_grid_hit_points(21);
  for (size_t count = 1; count <= 5 * HitPointKdTree::kLeafSize; ++count) {
    HitPoints h;
    h.p.assign(cloud.p.begin(), cloud.p.begin() + count);
    h.r.assign(cloud.r.begin(), cloud.r.begin() + count);
    std::vector<uint32_t> all(count), want;
    for (uint32_t j = 0; j < count; ++j) all[j] = j;
    size_t nodes = 0;
    reference_tree(h, all, &want, &nodes);
    for (Tier tier : {Tier::fast, Tier::plain}) {
      const char* name = tier == Tier::plain ? " points, plain build" : " points, fast build";
      HitPointKdTree tree(h.p, h.r, tier);
      EXPECT_EQ(tree.node_count(), nodes) << count << name;
      std::vector<uint32_t> got;
      tree.for_each_within(Vec3(0, 0, 0), Real(10), [&](uint32_t j) { got.push_back(j); });
      EXPECT_EQ(got, want) << count << name;
      EXPECT_EQ(tree.max_radius(), *std::max_element(h.r.begin(), h.r.end())) << count << name;
      size_t mismatches = 0;
      for (const Vec3& q : random_queries(h, 22, 200)) {
        Vec3 shifted = q - Vec3(0.5f, 0.5f, 0.5f);  // the points' box is [-1, 1]^3
        if (tree_containing(tree, shifted) != brute_containing(h, shifted)) ++mismatches;
      }
      EXPECT_EQ(mismatches, 0u) << count << name;
    }
  }
}

// The two builds (the plain tier's median splits by nth_element, the fast
// tier's presorted orders) make one tree, node for node and point for
// point, on clouds with ties of every kind; and the plain tree answers as
// brute force does.
TEST(HitPointKdTree, PlainAndFastBuildsMakeTheSameTree) {
  std::vector<HitPoints> clouds = {random_hit_points(31), signed_grid_hit_points(32)};
  HitPoints identical{std::vector<Vec3>(777, Vec3(-3, 0, 8)), std::vector<Real>(777, 0.125f)};
  clouds.push_back(identical);
  const HitPoints grid = signed_grid_hit_points(33);
  for (size_t count : {1, 2, 16, 17, 32, 33, 100}) {
    HitPoints h;
    h.p.assign(grid.p.begin(), grid.p.begin() + count);
    h.r.assign(grid.r.begin(), grid.r.begin() + count);
    clouds.push_back(h);
  }
  for (const HitPoints& h : clouds) {
    const HitPointKdTree fast(h.p, h.r, Tier::fast), plain(h.p, h.r, Tier::plain);
    EXPECT_TRUE(plain.same_tree_as(fast)) << h.p.size() << " points";
    EXPECT_TRUE(fast.same_tree_as(plain)) << h.p.size() << " points";
  }
  // A different tree is told apart: one radius changed by an ulp.
  HitPoints h = random_hit_points(34);
  const HitPointKdTree fast(h.p, h.r, Tier::fast);
  h.r[1234] = next_up(h.r[1234]);
  EXPECT_FALSE(HitPointKdTree(h.p, h.r, Tier::plain).same_tree_as(fast));
  size_t mismatches = 0;
  const HitPointKdTree plain(h.p, h.r, Tier::plain);
  for (const Vec3& q : random_queries(h, 35, 2000)) {
    if (tree_containing(plain, q) != brute_containing(h, q)) ++mismatches;
    if (tree_within(plain, q, 0.05f) != brute_within(h, q, 0.05f)) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(HitPointKdTree, SignedGridMatchesBruteForce) {
  HitPoints h = signed_grid_hit_points(15);
  HitPointKdTree tree(h.p, h.r);
  size_t mismatches = 0, found = 0;
  for (const Vec3& q : random_queries(h, 16, 3000)) {
    Vec3 shifted = q - Vec3(0.5f, 0.5f, 0.5f);  // the points' box is [-1, 1]^3
    std::vector<uint32_t> want = brute_containing(h, shifted);
    found += want.size();
    if (tree_containing(tree, shifted) != want) ++mismatches;
    if (tree_within(tree, shifted, 0.1f) != brute_within(h, shifted, 0.1f)) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(found, 1000u);
}

// The renderer's build reads each hit point through two functions: the
// same tree as from the two vectors, visit for visit.
TEST(HitPointKdTree, BuildFromFunctionsIsTheSameTree) {
  HitPoints h = random_hit_points(17);
  HitPointKdTree from_vectors(h.p, h.r), from_functions;
  from_functions.build(
      h.p.size(), [&](size_t j) { return h.p[j]; }, [&](size_t j) { return h.r[j]; });
  ASSERT_EQ(from_functions.size(), h.p.size());
  EXPECT_EQ(from_functions.max_radius(), from_vectors.max_radius());
  for (const Vec3& q : random_queries(h, 18, 300)) {
    std::vector<uint32_t> a, b;
    from_vectors.for_each_containing(q, [&](uint32_t j) { a.push_back(j); });
    from_functions.for_each_containing(q, [&](uint32_t j) { b.push_back(j); });
    ASSERT_EQ(a, b);
  }
}

// A build that throws leaves no tree behind (not the old one, not a part).
TEST(HitPointKdTree, FailedBuildLeavesTheTreeEmpty) {
  for (Tier tier : {Tier::fast, Tier::plain}) {
    HitPoints h = random_hit_points(19);
    HitPointKdTree tree(h.p, h.r, tier);
    h.p[5000].y = std::numeric_limits<Real>::quiet_NaN();
    EXPECT_THROW(tree.build(h.p, h.r, tier), std::invalid_argument);
    EXPECT_TRUE(tree.empty());
    EXPECT_EQ(tree.node_count(), 0u);
    EXPECT_FALSE(any_within(tree, h.p[0], 1));
    h.p[5000].y = 0;
    h.r[7000] = -1;
    tree.build(h.p, std::vector<Real>(h.p.size(), 0.1f), tier);
    EXPECT_THROW(tree.build(h.p, h.r, tier), std::invalid_argument);
    EXPECT_TRUE(tree.empty());
    EXPECT_FALSE(any_within(tree, h.p[0], 1));
  }
}

TEST(HitPointKdTree, BadInputThrows) {
  Real nan = std::numeric_limits<Real>::quiet_NaN();
  HitPointKdTree tree;
  EXPECT_THROW(tree.build({Vec3(0, 0, 0)}, {}), std::invalid_argument);
  EXPECT_THROW(tree.build({Vec3(nan, 0, 0)}, {1}), std::invalid_argument);
  EXPECT_THROW(tree.build({Vec3(0, 0, 0)}, {-1}), std::invalid_argument);
  EXPECT_THROW(tree.build({Vec3(0, 0, 0)}, {kInfinity}), std::invalid_argument);
  tree.build({Vec3(0, 0, 0), Vec3(1, 0, 0)}, {1, 1});
  EXPECT_THROW(any_within(tree, Vec3(0, 0, 0), -1), std::invalid_argument);
  EXPECT_THROW(tree.for_each_within(Vec3(0, 0, 0), nan, [](uint32_t) {}), std::invalid_argument);
}

}  // namespace
}  // namespace ps
