// The max-m query of the paper's M(p) (hitpoints/max_importance_grid.h)
// against brute force: every hit point visited, in_ball() and the facing
// test applied, the largest m kept. Equality is exact (EXPECT_EQ on
// doubles): the grid must return the very value, not a close one. Random
// clouds and surfaces, ties, all-zero m, points exactly at the radius,
// lattices whose points sit on cell boundaries, tiny and huge radii, queries
// far outside, the empty grid, and the refusals; and the layout's own
// cases: in_ball4 against in_ball, m between two floats (the rounded-up
// copies), padding lanes of partial blocks, buckets shared by many cells.
// The plain tier's M(p) (max_importance_plain.h) is held to the grid's
// answer, bit for bit, on the same clouds, lattices, radii and points at
// the radius (BothTiers).
// The grid's gather (for_each_containing_facing, each hit point with its own
// radius) against the brute force of Eq. (3)'s rule: every point visited
// exactly once, none twice, on the same clouds, at the radius, with two
// corners of a query in one bucket, and in_ball4_own_radii lane by lane.
#include "hitpoints/max_importance_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "hitpoints/hit_point_kdtree.h"
#include "hitpoints/in_ball4.h"
#include "hitpoints/max_importance_plain.h"
#include "math/rng.h"

namespace ps {
namespace {

double brute_force(const std::vector<HitPoint>& hps, const std::vector<double>& m, Real r, const Vec3& q,
                   const Vec3& w, double best) {
  for (const HitPoint& hp : hps)
    if (in_ball(q, hp.p, r) && dot(w, hp.n) > 0) best = std::max(best, m[size_t(hp.pixel)]);
  return best;
}

Vec3 random_unit(Rng& rng) {
  for (;;) {
    Vec3 v(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1);
    Real l = length(v);
    if (l > Real(0.1) && l <= 1) return v / l;
  }
}

// n hit points, one per pixel, m from `levels` distinct values (ties when
// levels < n; level 0 is m = 0).
struct Cloud {
  std::vector<HitPoint> hps;
  std::vector<double> m;
};

Cloud random_cloud(Rng& rng, int n, int levels, bool on_planes) {
  Cloud c;
  for (int j = 0; j < n; ++j) {
    HitPoint hp;
    hp.pixel = j;
    if (on_planes) {  // two facing walls and a floor, as a room's surfaces
      int wall = int(rng.uniform() * 3);
      Real a = rng.uniform() * 4 - 2, b = rng.uniform() * 4 - 2;
      hp.p = wall == 0 ? Vec3(a, 0, b) : wall == 1 ? Vec3(-1, a, b) : Vec3(Real(-0.95), a, b);
      hp.n = wall == 0 ? Vec3(0, 1, 0) : wall == 1 ? Vec3(-1, 0, 0) : Vec3(1, 0, 0);
    } else {
      hp.p = Vec3(rng.uniform() * 3 - 1, rng.uniform() * 2, rng.uniform() - 5);
      hp.n = random_unit(rng);
    }
    c.hps.push_back(hp);
    c.m.push_back(double(int(rng.uniform() * levels)) / levels);
  }
  return c;
}

// The grid and the plain tier's M(p) over the same hit points
// (max_importance_plain.h: every hit point within r visited through the
// kd-tree): ask() checks that the two agree bit for bit, then returns the
// grid's answer.
struct BothTiers {
  MaxImportanceGrid grid;
  HitPointKdTree tree;
  const std::vector<HitPoint>& hps;
  const std::vector<double>& m;
  Real r;
  BothTiers(const std::vector<HitPoint>& h, const std::vector<double>& mm, Real rr) : hps(h), m(mm), r(rr) {
    grid.build(hps, m, r);
    std::vector<Vec3> positions;
    for (const HitPoint& hp : hps) positions.push_back(hp.p);
    tree.build(positions, std::vector<Real>(positions.size(), Real(0)), Tier::plain);
  }
  double ask(const Vec3& q, const Vec3& w, double best) const {
    const double from_grid = grid.max_facing_within(q, w, best);
    const double plain = max_importance_within(tree, hps, m, q, w, r, best);
    EXPECT_EQ(from_grid, plain) << "grid and plain tier differ at q = (" << q.x << ", " << q.y << ", " << q.z << ")";
    return from_grid;
  }
};

// Compares grid and brute force on `queries` queries near the points
// (jittered copies of hit points) and uniform in a box around them, with
// `best` 0 or random.
int compare_on_queries(const Cloud& c, Real r, Rng& rng, int queries) {
  const BothTiers grid(c.hps, c.m, r);
  int found = 0;
  for (int i = 0; i < queries; ++i) {
    Vec3 q;
    if (i % 2 == 0 && !c.hps.empty()) {
      const HitPoint& hp = c.hps[size_t(rng.uniform() * Real(c.hps.size())) % c.hps.size()];
      q = hp.p + random_unit(rng) * (r * 2 * rng.uniform());
    } else {
      q = Vec3(rng.uniform() * 5 - 2, rng.uniform() * 4 - 2, rng.uniform() * 8 - 6);
    }
    Vec3 w = random_unit(rng);
    double best = i % 3 == 0 ? double(rng.uniform()) : 0.0;
    double expected = brute_force(c.hps, c.m, r, q, w, best);
    double got = grid.ask(q, w, best);
    EXPECT_EQ(got, expected) << "query " << i << " r " << r;
    found += expected > best;
  }
  return found;
}

TEST(MaxImportanceGrid, EqualsBruteForceOnRandomCloudsAndSurfaces) {
  Rng rng(13);
  for (bool planes : {false, true}) {
    for (int levels : {2, 7, 1000}) {
      Cloud c = random_cloud(rng, 3000, levels, planes);
      for (Real r : {Real(0.01), Real(0.05), Real(0.2), Real(1.5)}) {
        int found = compare_on_queries(c, r, rng, 2000);
        // The queries must exercise the search: some raise best, some not.
        EXPECT_GT(found, 50) << "r " << r;
        EXPECT_LT(found, 2000) << "r " << r;
      }
    }
  }
}

TEST(MaxImportanceGrid, AllZeroMGivesBestAndEmptyGridGivesBest) {
  Rng rng(5);
  Cloud c = random_cloud(rng, 500, 1, false);  // one level: every m is 0
  compare_on_queries(c, Real(0.3), rng, 500);
  MaxImportanceGrid grid;
  grid.build(c.hps, c.m, Real(0.3));
  EXPECT_EQ(grid.max_facing_within(c.hps[0].p, c.hps[0].n, 0.0), 0.0);
  EXPECT_EQ(grid.max_facing_within(c.hps[0].p, c.hps[0].n, 0.25), 0.25);
  MaxImportanceGrid empty;
  EXPECT_EQ(empty.max_facing_within(Vec3(), Vec3(0, 1, 0), 0.0), 0.0);
  empty.build({}, {}, Real(1));
  EXPECT_EQ(empty.max_facing_within(Vec3(), Vec3(0, 1, 0), 0.5), 0.5);
  EXPECT_EQ(empty.size(), 0u);
}

// Points at distance exactly r (closed ball: counted) and one float beyond
// (not counted), on every axis and both sides, among larger m that face
// away or lie just outside.
TEST(MaxImportanceGrid, PointsExactlyAtTheRadiusCount) {
  const Real r = Real(0.25);  // q + r and q - r exact in float below
  const Vec3 q(Real(1.5), Real(-0.75), Real(2));
  const Vec3 w(0, 0, 1);
  for (int axis = 0; axis < 3; ++axis) {
    for (Real sign : {Real(1), Real(-1)}) {
      Vec3 at = q, beyond = q, behind = q;
      at[axis] += sign * r;
      beyond[axis] = std::nextafter(at[axis], at[axis] + sign);
      behind[axis] -= sign * r / 2;
      ASSERT_TRUE(in_ball(q, at, r));
      ASSERT_FALSE(in_ball(q, beyond, r));
      std::vector<HitPoint> hps = {HitPoint{at, w, Rgb(), 0, 0}, HitPoint{beyond, w, Rgb(), 0, 1},
                                   HitPoint{behind, -w, Rgb(), 0, 2}};
      std::vector<double> m = {0.5, 0.9, 0.8};
      const BothTiers grid(hps, m, r);
      EXPECT_EQ(grid.ask(q, w, 0.0), 0.5) << "axis " << axis << " sign " << sign;
      EXPECT_EQ(grid.ask(q, -w, 0.0), 0.8) << "axis " << axis << " sign " << sign;
      EXPECT_EQ(grid.ask(q, Vec3(0, 1, 0), 0.0), 0.0);  // dot = 0 does not face
    }
  }
}

// Points exactly r from queries at random places of the grid's cells (q on
// a 2^-12 grid in [0, 16)^3, so q +/- r is exact and the queries are far
// apart): some queries sit where their point at r is just under half a
// cell away, the case the 8-cell choice must cover.
TEST(MaxImportanceGrid, PointsAtTheRadiusAroundRandomQueries) {
  const Real r = Real(0.25);
  Rng rng(21);
  std::vector<Vec3> queries;
  Cloud c;
  for (int i = 0; i < 3000; ++i) {
    Vec3 q(Real(int(rng.uniform() * 65536)) * Real(0x1p-12), Real(int(rng.uniform() * 65536)) * Real(0x1p-12),
           Real(int(rng.uniform() * 65536)) * Real(0x1p-12));
    queries.push_back(q);
    int axis = i % 3;
    Vec3 p = q;
    p[axis] += (i / 3) % 2 ? r : -r;
    c.hps.push_back(HitPoint{p, Vec3(0, 1, 0), Rgb(), 0, i});
    c.m.push_back(1.0 + double(i % 7));
  }
  const BothTiers grid(c.hps, c.m, r);
  for (size_t i = 0; i < queries.size(); ++i) {
    double expected = brute_force(c.hps, c.m, r, queries[i], Vec3(0, 1, 0), 0.0);
    ASSERT_GE(expected, c.m[i]);  // its own point at exactly r counts
    ASSERT_EQ(grid.ask(queries[i], Vec3(0, 1, 0), 0.0), expected) << "query " << i;
  }
}

// A lattice of spacing r / 2 with queries on the lattice and between: many
// points at exactly r, on the boundaries of the grid's cells, and m ties.
TEST(MaxImportanceGrid, EqualsBruteForceOnLattices) {
  for (Real r : {Real(0.125), Real(0.5), Real(0.1)}) {
    Cloud c;
    int pixel = 0;
    for (int i = -6; i <= 6; ++i)
      for (int j = -6; j <= 6; ++j)
        for (int k = -2; k <= 2; ++k) {
          Vec3 n = (i + j + k) % 2 == 0 ? Vec3(0, 1, 0) : Vec3(0, 0, -1);
          c.hps.push_back(HitPoint{Vec3(Real(i) * r / 2, Real(j) * r / 2, Real(k) * r / 2), n, Rgb(), 0, pixel});
          c.m.push_back(double((i * 7 + j * 3 + k) & 3));
          ++pixel;
        }
    const BothTiers grid(c.hps, c.m, r);
    int raised = 0;
    for (int i = -14; i <= 14; ++i)
      for (int j = -14; j <= 14; ++j)
        for (int k = -5; k <= 5; ++k) {
          Vec3 q(Real(i) * r / 4, Real(j) * r / 4, Real(k) * r / 4);
          for (const Vec3& w : {Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(Real(0.6), 0, Real(-0.8))}) {
            double expected = brute_force(c.hps, c.m, r, q, w, 0.0);
            ASSERT_EQ(grid.ask(q, w, 0.0), expected) << "r " << r << " q " << i << " " << j << " " << k;
            raised += expected > 0;
          }
        }
    EXPECT_GT(raised, 1000);
  }
}

// r = 0 and tiny r (r * r underflows to 0 in float, where in_ball still
// holds for points a few 2^-75 apart), points near the origin where such
// differences are representable; and r far larger than the cloud.
TEST(MaxImportanceGrid, EqualsBruteForceForZeroTinyAndHugeRadii) {
  Cloud c;
  const Real tiny = Real(1e-30);
  for (int j = 0; j < 64; ++j) {
    Real x = Real(j % 8) * Real(1e-23), y = Real(j / 8) * Real(3e-24);
    c.hps.push_back(HitPoint{Vec3(x, y, 0), Vec3(0, 0, 1), Rgb(), 0, j});
    c.m.push_back(double(j % 5));
  }
  for (Real r : {Real(0), tiny, Real(1e-23), Real(1e3)}) {
    const BothTiers grid(c.hps, c.m, r);
    int raised = 0;
    for (const HitPoint& hp : c.hps)
      for (const Vec3& d : {Vec3(0, 0, 0), Vec3(Real(1e-24), 0, 0), Vec3(0, Real(-2e-23), 0), Vec3(Real(1e-40), 0, 0)}) {
        Vec3 q = hp.p + d;
        double expected = brute_force(c.hps, c.m, r, q, Vec3(0, 0, 1), 0.0);
        EXPECT_EQ(grid.ask(q, Vec3(0, 0, 1), 0.0), expected) << "r " << r;
        raised += expected > 0;
      }
    EXPECT_GT(raised, 0) << "r " << r;
  }
  // A query far away from every point, whatever r, finds nothing.
  MaxImportanceGrid grid;
  grid.build(c.hps, c.m, Real(1));
  EXPECT_EQ(grid.max_facing_within(Vec3(0, 0, Real(1e30)), Vec3(0, 0, 1), 0.0), 0.0);
  EXPECT_EQ(grid.max_facing_within(Vec3(Real(-1e30), 0, 0), Vec3(0, 0, 1), 0.0), 0.0);
}

// in_ball4 lane by lane against in_ball: random points around q, points at
// exactly r on each axis and one float beyond, and a NaN lane.
TEST(MaxImportanceGrid, InBall4EqualsInBall) {
  Rng rng(4);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 q(rng.uniform() * 8 - 4, rng.uniform() * 8 - 4, rng.uniform() * 8 - 4);
    const Real r = rng.uniform() * 2;
    float x[4], y[4], z[4];
    for (int lane = 0; lane < 4; ++lane) {
      Vec3 p = q + random_unit(rng) * (r * Real(0.8 + 0.4 * rng.uniform()));
      x[lane] = p.x, y[lane] = p.y, z[lane] = p.z;
    }
    const int bits = in_ball4(Ball4(q, r), x, y, z);
    for (int lane = 0; lane < 4; ++lane)
      ASSERT_EQ((bits >> lane) & 1, int(in_ball(q, Vec3(x[lane], y[lane], z[lane]), r))) << "query " << i;
  }
  const Vec3 q(Real(1.5), Real(-0.75), Real(2));
  const Real r = Real(0.25);
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 at = q, beyond = q;
    at[axis] += r;
    beyond[axis] = std::nextafter(at[axis], Real(10));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float x[4] = {at.x, beyond.x, nan, q.x}, y[4] = {at.y, beyond.y, q.y, q.y}, z[4] = {at.z, beyond.z, q.z, q.z};
    EXPECT_EQ(in_ball4(Ball4(q, r), x, y, z), 1 | 8) << "axis " << axis;
  }
}

// m values a float cannot tell apart (1 + k 2^-40) with best among them:
// the blocks' rounded-up copy of m must never prune a point whose m is
// above best.
TEST(MaxImportanceGrid, MBetweenTwoFloatsIsNotPruned) {
  Cloud c;
  for (int j = 0; j < 40; ++j) {
    c.hps.push_back(HitPoint{Vec3(Real(j % 5) * Real(0.01), Real(j / 5) * Real(0.01), 0), Vec3(0, 0, 1), Rgb(), 0, j});
    c.m.push_back(1.0 + double(j % 9) * 0x1p-40);
  }
  MaxImportanceGrid grid;
  grid.build(c.hps, c.m, Real(0.03));
  for (const HitPoint& hp : c.hps)
    for (int k = -1; k <= 9; ++k) {
      const double best = 1.0 + double(k) * 0x1p-40;
      EXPECT_EQ(grid.max_facing_within(hp.p, Vec3(0, 0, 1), best), brute_force(c.hps, c.m, Real(0.03), hp.p, Vec3(0, 0, 1), best))
          << "best 1 + " << k << " 2^-40";
    }
}

// Groups of 1 to 9 points (partial blocks) of one normal around the
// origin, every point just outside r of it, queried at the origin with a
// negative best: a padding lane that counted would answer m = 0. Then one
// point moved inside r at each position of the group in turn.
TEST(MaxImportanceGrid, PaddingLanesNeverCount) {
  const Real r = Real(0.1);
  for (int n = 1; n <= 9; ++n) {
    for (int inside = -1; inside < n; ++inside) {
      Cloud c;
      for (int j = 0; j < n; ++j) {
        const Real a = Real(6.2831853) * Real(j) / Real(n);
        const Real d = j == inside ? r / 2 : r * Real(1.5);
        c.hps.push_back(HitPoint{Vec3(d * std::cos(a), d * std::sin(a), 0), Vec3(0, 0, 1), Rgb(), 0, j});
        c.m.push_back(1.0 + double(n - j));  // distinct m
      }
      MaxImportanceGrid grid;
      grid.build(c.hps, c.m, r);
      const double expected = brute_force(c.hps, c.m, r, Vec3(), Vec3(0, 0, 1), -1.0);
      EXPECT_EQ(expected, inside < 0 ? -1.0 : c.m[size_t(inside)]);
      EXPECT_EQ(grid.max_facing_within(Vec3(), Vec3(0, 0, 1), -1.0), expected) << n << " points, inside " << inside;
    }
  }
}

// Points listed cell by cell, so the table is sized by the distinct cells
// (two buckets per cell): many buckets hold several cells, some several
// groups of one normal from different cells, and many corners of a query
// fall in empty buckets (or, through the hash, twice in one). 400 cells of
// 6 points with two normals, m from 50 levels, for r = 0.05.
Cloud cell_by_cell_cloud(Rng& rng) {
  Cloud c;
  for (int cell = 0; cell < 400; ++cell) {
    const Vec3 corner(Real(cell % 20) * Real(0.2), Real(cell / 20) * Real(0.2), 0);
    for (int j = 0; j < 6; ++j) {
      HitPoint hp;
      hp.pixel = int(c.hps.size());
      hp.p = corner + Vec3(rng.uniform() * Real(0.1), rng.uniform() * Real(0.1), rng.uniform() * Real(0.1));
      hp.n = j % 2 ? Vec3(0, 0, 1) : Vec3(0, 1, 0);
      c.hps.push_back(hp);
      c.m.push_back(double(int(rng.uniform() * 50)));
    }
  }
  return c;
}

// The cell-by-cell cloud against brute force.
TEST(MaxImportanceGrid, EqualsBruteForceWhenCellsShareBuckets) {
  Rng rng(8);
  const Real r = Real(0.05);
  const Cloud c = cell_by_cell_cloud(rng);
  EXPECT_GT(compare_on_queries(c, r, rng, 4000), 100);
  MaxImportanceGrid grid;
  grid.build(c.hps, c.m, r);
  int raised = 0;
  for (const HitPoint& hp : c.hps) {  // queries right at the points, facing both normals
    const Vec3 w = normalize(Vec3(0, 1, 1));
    const double expected = brute_force(c.hps, c.m, r, hp.p, w, 0.0);
    ASSERT_EQ(grid.max_facing_within(hp.p, w, 0.0), expected);
    raised += expected > 0;
  }
  EXPECT_GT(raised, 1000);
}

// A build that refuses its input leaves an empty grid, not the old one
// half overwritten: every query then returns its best, even a negative one.
TEST(MaxImportanceGrid, RefusedBuildLeavesTheGridEmpty) {
  Rng rng(3);
  Cloud c = random_cloud(rng, 200, 7, true);
  MaxImportanceGrid grid;
  grid.build(c.hps, c.m, Real(0.3));
  ASSERT_GT(grid.max_facing_within(c.hps[0].p, c.hps[0].n, -1.0), -1.0);
  std::vector<double> bad = c.m;
  bad[150] = -1;  // refused after the first 150 hit points were read
  EXPECT_THROW(grid.build(c.hps, bad, Real(0.3)), std::invalid_argument);
  EXPECT_EQ(grid.size(), 0u);
  for (const HitPoint& hp : c.hps) ASSERT_EQ(grid.max_facing_within(hp.p, hp.n, -1.0), -1.0);
}

TEST(MaxImportanceGrid, RefusesBadInput) {
  std::vector<HitPoint> hps = {HitPoint{Vec3(0, 0, 0), Vec3(0, 1, 0), Rgb(), 0, 0}};
  MaxImportanceGrid grid;
  EXPECT_THROW(grid.build(hps, {1.0}, Real(-1)), std::invalid_argument);
  EXPECT_THROW(grid.build(hps, {1.0}, std::numeric_limits<Real>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(grid.build(hps, {1.0}, std::numeric_limits<Real>::infinity()), std::invalid_argument);
  EXPECT_THROW(grid.build(hps, {}, Real(1)), std::invalid_argument);  // pixel outside the map
  EXPECT_THROW(grid.build(hps, {-0.5}, Real(1)), std::invalid_argument);
  EXPECT_THROW(grid.build(hps, {std::nan("")}, Real(1)), std::invalid_argument);
  hps[0].n.y = std::numeric_limits<Real>::quiet_NaN();
  EXPECT_THROW(grid.build(hps, {1.0}, Real(1)), std::invalid_argument);
  hps[0].n.y = 1;
  hps[0].p.x = std::numeric_limits<Real>::infinity();
  EXPECT_THROW(grid.build(hps, {1.0}, Real(1)), std::invalid_argument);
}

// How many times the gather visits each hit point, and the brute force's
// answer: 1 for j with in_ball(q, p_j, R_j) and dot(w, n_j) > 0, else 0.
std::vector<int> gather_visits(const MaxImportanceGrid& grid, size_t n, const Vec3& q, const Vec3& w) {
  std::vector<int> visits(n, 0);
  grid.for_each_containing_facing(q, w, [&](uint32_t j) { ++visits.at(j); });
  return visits;
}
std::vector<int> brute_force_gather(const std::vector<HitPoint>& hps, const std::vector<Real>& radii, const Vec3& q,
                                    const Vec3& w) {
  std::vector<int> visits(hps.size(), 0);
  for (size_t j = 0; j < hps.size(); ++j) visits[j] = in_ball(q, hps[j].p, radii[j]) && dot(w, hps[j].n) > 0;
  return visits;
}

// Gather radii in [0, r]: a quarter exactly r, some 0, the rest uniform.
std::vector<Real> random_gather_radii(Rng& rng, size_t n, Real r) {
  std::vector<Real> radii;
  for (size_t j = 0; j < n; ++j) {
    const int kind = int(rng.uniform() * 8);
    radii.push_back(kind < 2 ? r : kind == 2 ? Real(0) : std::min(r, r * rng.uniform()));
  }
  return radii;
}

// Queries as compare_on_queries': near hit points and uniform in a box.
// Returns how many points the queries found in all.
int compare_gather_on_queries(const Cloud& c, const std::vector<Real>& radii, Real r, Rng& rng, int queries) {
  MaxImportanceGrid grid;
  grid.build(c.hps, c.m, r, radii);
  int found = 0;
  for (int i = 0; i < queries; ++i) {
    Vec3 q;
    if (i % 2 == 0) {
      const HitPoint& hp = c.hps[size_t(rng.uniform() * Real(c.hps.size())) % c.hps.size()];
      q = hp.p + random_unit(rng) * (r * rng.uniform());
    } else {
      q = Vec3(rng.uniform() * 5 - 2, rng.uniform() * 4 - 2, rng.uniform() * 8 - 6);
    }
    const Vec3 w = random_unit(rng);
    const std::vector<int> expected = brute_force_gather(c.hps, radii, q, w);
    const std::vector<int> got = gather_visits(grid, c.hps.size(), q, w);
    for (size_t j = 0; j < c.hps.size(); ++j) {
      EXPECT_EQ(got[j], expected[j]) << "query " << i << " hit point " << j << " r " << r;
      found += expected[j];
    }
  }
  return found;
}

TEST(MaxImportanceGrid, GatherVisitsExactlyTheBruteForcePointsOnce) {
  Rng rng(17);
  for (bool planes : {false, true}) {
    Cloud c = random_cloud(rng, 2000, 7, planes);
    for (Real r : {Real(0.02), Real(0.1), Real(0.6)}) {
      const std::vector<Real> radii = random_gather_radii(rng, c.hps.size(), r);
      EXPECT_GT(compare_gather_on_queries(c, radii, r, rng, 1500), 200) << "r " << r;
    }
  }
}

// The cell-by-cell cloud: 800 buckets for 400 cells, so some queries' 8
// corners fall twice in one bucket, which the gather must scan once.
TEST(MaxImportanceGrid, GatherVisitsOnceWhenCornersShareABucket) {
  Rng rng(8);
  const Real r = Real(0.05);
  const Cloud c = cell_by_cell_cloud(rng);
  const std::vector<Real> radii = random_gather_radii(rng, c.hps.size(), r);
  MaxImportanceGrid grid;
  grid.build(c.hps, c.m, r, radii);
  int found = 0;
  for (const HitPoint& hp : c.hps) {
    for (const Vec3& d : {Vec3(0, 0, 0), Vec3(r / 2, 0, 0), Vec3(0, -r / 3, r / 2)}) {
      const Vec3 q = hp.p + d, w = normalize(Vec3(0, 1, 1));
      const std::vector<int> expected = brute_force_gather(c.hps, radii, q, w);
      const std::vector<int> got = gather_visits(grid, c.hps.size(), q, w);
      for (size_t j = 0; j < c.hps.size(); ++j) ASSERT_EQ(got[j], expected[j]) << "hit point " << j;
      for (int e : expected) found += e;
    }
  }
  EXPECT_GT(found, 3000);
}

// A point exactly at its own radius counts, one float beyond does not,
// also when its radius is the grid's r or 0 (a photon landing on it), and
// a point behind the deposit's direction never does.
TEST(MaxImportanceGrid, GatherCountsPointsExactlyAtTheirOwnRadius) {
  const Real r = Real(0.25);
  const Vec3 q(Real(1.5), Real(-0.75), Real(2));
  const Vec3 w(0, 0, 1);
  for (Real own : {r, Real(0.125), Real(0)}) {
    for (int axis = 0; axis < 3; ++axis) {
      for (Real sign : {Real(1), Real(-1)}) {
        Vec3 at = q, beyond = q;
        at[axis] += sign * own;
        beyond[axis] = std::nextafter(at[axis], at[axis] + sign);
        ASSERT_TRUE(in_ball(q, at, own));
        ASSERT_FALSE(in_ball(q, beyond, own));
        const std::vector<HitPoint> hps = {HitPoint{at, w, Rgb(), 0, 0}, HitPoint{beyond, w, Rgb(), 0, 1},
                                           HitPoint{at, -w, Rgb(), 0, 2}};
        MaxImportanceGrid grid;
        grid.build(hps, {1.0, 1.0, 1.0}, r, {own, own, own});
        EXPECT_EQ(gather_visits(grid, 3, q, w), (std::vector<int>{1, 0, 0})) << own << " " << axis << " " << sign;
        EXPECT_EQ(gather_visits(grid, 3, q, -w), (std::vector<int>{0, 0, 1})) << own << " " << axis << " " << sign;
      }
    }
  }
}

TEST(MaxImportanceGrid, InBall4OwnRadiiEqualsInBall) {
  Rng rng(6);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 20000; ++i) {
    const Vec3 q(rng.uniform(), rng.uniform(), rng.uniform());
    float x[4], y[4], z[4], r[4];
    for (int lane = 0; lane < 4; ++lane) {
      r[lane] = Real(0.3) * rng.uniform();
      const Vec3 p = i % 5 == 0 ? q + Vec3(lane == 0 ? r[lane] : 0, lane == 1 ? -r[lane] : 0, lane == 2 ? r[lane] : 0)
                                : q + random_unit(rng) * (Real(0.4) * rng.uniform());
      x[lane] = p.x, y[lane] = p.y, z[lane] = p.z;
    }
    if (i % 7 == 0) y[i % 4] = nan;
    const int got = in_ball4_own_radii(Ball4(q, Real(1)), x, y, z, r);
    for (int lane = 0; lane < 4; ++lane)
      ASSERT_EQ((got >> lane) & 1, int(in_ball(q, Vec3(x[lane], y[lane], z[lane]), r[lane]))) << i << " " << lane;
  }
}

TEST(MaxImportanceGrid, RefusesGatherRadiiOutsideZeroToR) {
  const std::vector<HitPoint> hps = {HitPoint{Vec3(0, 0, 0), Vec3(0, 1, 0), Rgb(), 0, 0},
                                     HitPoint{Vec3(Real(0.1), 0, 0), Vec3(0, 1, 0), Rgb(), 0, 1}};
  MaxImportanceGrid grid;
  grid.build(hps, {1.0, 2.0}, Real(0.5), {Real(0.5), Real(0.2)});
  ASSERT_EQ(gather_visits(grid, 2, Vec3(), Vec3(0, 1, 0)), (std::vector<int>{1, 1}));
  for (Real bad : {std::nextafter(Real(0.5), Real(1)), Real(-0.01), std::numeric_limits<Real>::quiet_NaN()}) {
    EXPECT_THROW(grid.build(hps, {1.0, 2.0}, Real(0.5), {Real(0.2), bad}), std::invalid_argument) << bad;
    EXPECT_EQ(gather_visits(grid, 2, Vec3(), Vec3(0, 1, 0)), (std::vector<int>{0, 0}));  // left empty
  }
  EXPECT_THROW(grid.build(hps, {1.0, 2.0}, Real(0.5), {Real(0.2)}), std::invalid_argument);
}

}  // namespace
}  // namespace ps
