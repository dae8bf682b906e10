// A chain state recorded again (sppm/metropolis_shooter.cpp) adds the pairs
// its first recording returned (sppm/photon_gather.h, add_contributions)
// instead of gathering anew: the sums must be the very same doubles as
// gathering again, interleaved with other paths as a chain interleaves
// them, and the pairs must be those record_photon_path counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "math/rng.h"
#include "scene_builders.h"
#include "sppm/photon_gather.h"

namespace ps {
namespace {

struct Floor {
  Scene scene;
  std::vector<HitPoint> hps;
  HitPointKdTree tree;
  Floor() {
    testing::add_material(scene, testing::diffuse(0.5));
    testing::add_material(scene, testing::diffuse(0.8));
    Rng rng(3);
    std::vector<Vec3> p;
    std::vector<Real> r;
    for (int j = 0; j < 400; ++j) {
      HitPoint hp{Vec3(rng.uniform() * 2, 0, rng.uniform() * 2), Vec3(0, 1, 0),
                  Rgb(rng.uniform(), rng.uniform(), rng.uniform()), uint32_t(j % 2), j};
      hps.push_back(hp);
      p.push_back(hp.p);
      r.push_back(Real(0.05) + Real(0.1) * rng.uniform());
    }
    tree.build(p, r);
  }
};

// A direction-free offset in the cube [-1, 1]^3.
Vec3 random_unit_offset(Rng& rng) { return Vec3(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1); }

PhotonPath random_path(Rng& rng) {
  PhotonPath path;
  for (int k = 0; k < 4; ++k)
    path.deposits.push_back(PhotonDeposit{Vec3(rng.uniform() * 2, 0, rng.uniform() * 2),
                                          Vec3(rng.uniform() - Real(0.5), 1, 0) / Real(1.2),
                                          Rgb(rng.uniform() * 3, rng.uniform(), 1), 0.5 + rng.uniform()});
  return path;
}

TEST(PhotonContributions, AddingThemAgainEqualsGatheringAgainBitForBit) {
  Floor f;
  Rng rng(11);
  PhotonPath state = random_path(rng), other = random_path(rng);
  PhotonSums gathered, replayed;
  gathered.reset(f.hps.size());
  replayed.reset(f.hps.size());
  const double inv_F = 1.0 / 0.37;
  std::vector<PhotonContribution> pairs;
  size_t counted = record_photon_path(state, inv_F, f.hps, f.tree, f.scene, &replayed, &pairs);
  ASSERT_GT(counted, 3u);  // the test needs several pairs, some on one hit point twice or more
  EXPECT_EQ(pairs.size(), counted);
  record_photon_path(state, inv_F, f.hps, f.tree, f.scene, &gathered);
  // The chain: the state, another path, the state twice more (refused proposals).
  for (PhotonSums* s : {&gathered, &replayed}) record_photon_path(other, 2.0, f.hps, f.tree, f.scene, s);
  for (int again = 0; again < 2; ++again) {
    record_photon_path(state, inv_F, f.hps, f.tree, f.scene, &gathered);
    add_contributions(pairs, &replayed);
  }
  for (size_t j = 0; j < f.hps.size(); ++j) {
    EXPECT_EQ(replayed.M[j], gathered.M[j]) << j;
    EXPECT_EQ(replayed.phi[j].r, gathered.phi[j].r) << j;
    EXPECT_EQ(replayed.phi[j].g, gathered.phi[j].g) << j;
    EXPECT_EQ(replayed.phi[j].b, gathered.phi[j].b) << j;
  }
  // The pairs are what one recording added: M by one per pair.
  PhotonSums once;
  once.reset(f.hps.size());
  record_photon_path(state, inv_F, f.hps, f.tree, f.scene, &once);
  std::vector<double> M(f.hps.size(), 0.0);
  for (const PhotonContribution& c : pairs) M[c.hit_point] += 1;
  for (size_t j = 0; j < f.hps.size(); ++j) EXPECT_EQ(M[j], once.M[j]) << j;
}

// The chain records ours' states through the grid (photon_gather.h): the
// pairs must be the tree's, as a multiset, and the sums the very doubles,
// on hit points of two walls facing each other (some deposits arrive from
// behind), radii up to r_vis, and paths interleaved as a chain's.
TEST(PhotonContributions, TheGridRecordsTheTreesPairsAndSumsBitForBit) {
  Scene scene;
  testing::add_material(scene, testing::diffuse(0.5));
  testing::add_material(scene, testing::diffuse(0.8));
  Rng rng(5);
  const Real r_vis = Real(0.15);
  std::vector<HitPoint> hps;
  std::vector<Vec3> p;
  std::vector<Real> radii;
  for (int j = 0; j < 600; ++j) {
    const bool floor = j % 3 != 0;  // a floor, and a wall above it facing -x
    HitPoint hp{floor ? Vec3(rng.uniform(), 0, rng.uniform()) : Vec3(Real(0.5), rng.uniform(), rng.uniform()),
                floor ? Vec3(0, 1, 0) : Vec3(-1, 0, 0), Rgb(rng.uniform(), rng.uniform(), rng.uniform()),
                uint32_t(j % 2), j};
    hps.push_back(hp);
    p.push_back(hp.p);
    radii.push_back(j % 10 == 0 ? r_vis : Real(0.02) + Real(0.12) * rng.uniform());
  }
  HitPointKdTree tree(p, radii);
  MaxImportanceGrid grid;
  grid.build(hps, std::vector<double>(hps.size(), 1.0), r_vis, radii);
  PhotonSums by_tree, by_grid;
  by_tree.reset(hps.size());
  by_grid.reset(hps.size());
  size_t pairs_in_all = 0;
  for (int k = 0; k < 300; ++k) {
    PhotonPath path;
    for (int d = 0; d < 5; ++d) {
      const Vec3 at = hps[size_t(rng.uniform() * 600) % 600].p + random_unit_offset(rng) * Real(0.1);
      path.deposits.push_back(PhotonDeposit{at, normalize(Vec3(rng.uniform() - Real(0.6), rng.uniform() - Real(0.3),
                                                               rng.uniform() - Real(0.5))),
                                            Rgb(rng.uniform() * 3, rng.uniform(), 1), 0.5 + rng.uniform()});
    }
    const double inv_F = 1.0 / (0.1 + rng.uniform());
    std::vector<PhotonContribution> from_tree, from_grid;
    const size_t counted = record_photon_path(path, inv_F, hps, tree, scene, &by_tree, &from_tree);
    ASSERT_EQ(record_photon_path(path, inv_F, hps, grid, scene, &by_grid, &from_grid), counted) << "path " << k;
    auto order = [](const PhotonContribution& a, const PhotonContribution& b) {
      return a.hit_point != b.hit_point ? a.hit_point < b.hit_point : a.phi.r < b.phi.r;
    };
    std::sort(from_tree.begin(), from_tree.end(), order);
    std::sort(from_grid.begin(), from_grid.end(), order);
    for (size_t i = 0; i < counted; ++i) {
      ASSERT_EQ(from_grid[i].hit_point, from_tree[i].hit_point) << "path " << k;
      ASSERT_EQ(from_grid[i].phi.r, from_tree[i].phi.r) << "path " << k;
      ASSERT_EQ(from_grid[i].phi.g, from_tree[i].phi.g) << "path " << k;
      ASSERT_EQ(from_grid[i].phi.b, from_tree[i].phi.b) << "path " << k;
    }
    pairs_in_all += counted;
  }
  EXPECT_GT(pairs_in_all, 2000u);
  for (size_t j = 0; j < hps.size(); ++j) {
    ASSERT_EQ(by_grid.M[j], by_tree.M[j]) << j;
    ASSERT_EQ(by_grid.phi[j].r, by_tree.phi[j].r) << j;
    ASSERT_EQ(by_grid.phi[j].g, by_tree.phi[j].g) << j;
    ASSERT_EQ(by_grid.phi[j].b, by_tree.phi[j].b) << j;
  }
}

}  // namespace
}  // namespace ps
