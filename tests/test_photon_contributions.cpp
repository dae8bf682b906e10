// A chain state recorded again (sppm/metropolis_shooter.cpp) adds the pairs
// its first recording returned (sppm/photon_gather.h, add_contributions)
// instead of gathering anew: the sums must be the very same doubles as
// gathering again, interleaved with other paths as a chain interleaves
// them, and the pairs must be those record_photon_path counted.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ps
