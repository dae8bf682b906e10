// The Markov-chain targets by hand: RAPT's V under the current gather
// radii, the paper's U under r_vis and its M (the largest m of the hit
// points a path's photons land near), all with the front-side rule.
#include <gtest/gtest.h>

#include "sppm/path_targets.h"

namespace ps {
namespace {

struct TwoHitPoints {
  // Two hit points on the floor (normal +y) at x = 0 and x = 1, gather
  // radius 0.1, in pixels 0 and 3 with m = 0.2 and 0.7.
  std::vector<HitPoint> hps = {HitPoint{Vec3(0, 0, 0), Vec3(0, 1, 0), Rgb(1.0), 0, 0},
                               HitPoint{Vec3(1, 0, 0), Vec3(0, 1, 0), Rgb(1.0), 0, 3}};
  HitPointKdTree tree{{hps[0].p, hps[1].p}, {Real(0.1), Real(0.1)}};
  std::vector<double> m = {0.2, 0.0, 0.0, 0.7};
};

PhotonPath path_of(std::initializer_list<PhotonDeposit> d) {
  PhotonPath p;
  p.deposits = d;
  return p;
}

const Vec3 kDown(0, 1, 0);  // wi towards the light above: arriving from the front

TEST(PathTargets, RaptVisibilityUsesTheGatherRadiiAndTheFrontSide) {
  TwoHitPoints s;
  EXPECT_TRUE(visible_under_gather_radii(path_of({{Vec3(0.05f, 0, 0), kDown, Rgb(1.0)}}), s.hps, s.tree));
  EXPECT_FALSE(visible_under_gather_radii(path_of({{Vec3(0.15f, 0, 0), kDown, Rgb(1.0)}}), s.hps, s.tree));
  EXPECT_FALSE(visible_under_gather_radii(path_of({{Vec3(0.05f, 0, 0), -kDown, Rgb(1.0)}}), s.hps, s.tree));
  EXPECT_FALSE(visible_under_gather_radii(PhotonPath{}, s.hps, s.tree));  // a path that hit nothing
}

TEST(PathTargets, PaperVisibilityUsesTheFixedRadius) {
  TwoHitPoints s;
  PhotonPath near = path_of({{Vec3(0.15f, 0, 0), kDown, Rgb(1.0)}});
  EXPECT_FALSE(visible_under_radius(near, s.hps, s.tree, Real(0.1)));
  EXPECT_TRUE(visible_under_radius(near, s.hps, s.tree, Real(0.2)));
  EXPECT_FALSE(visible_under_radius(path_of({{Vec3(0.15f, 0, 0), -kDown, Rgb(1.0)}}), s.hps, s.tree, Real(0.2)));
}

TEST(PathTargets, ScalarImportanceIsTheLargestMOverAllBounces) {
  TwoHitPoints s;
  MaxImportanceGrid grid;
  grid.build(s.hps, s.m, Real(0.2));  // r_vis
  EXPECT_DOUBLE_EQ(scalar_importance_of_path(path_of({{Vec3(0.1f, 0, 0), kDown, Rgb(1.0)}}), grid), 0.2);
  // A second bounce near the other hit point raises M to its m.
  PhotonPath two = path_of({{Vec3(0.1f, 0, 0), kDown, Rgb(1.0)}, {Vec3(0.9f, 0, 0), kDown, Rgb(0.5)}});
  EXPECT_DOUBLE_EQ(scalar_importance_of_path(two, grid), 0.7);
  // From behind, or out of reach: U = 0, so M U = 0.
  PhotonPath behind = path_of({{Vec3(0.9f, 0, 0), -kDown, Rgb(1.0)}, {Vec3(0.5f, 0, 0), kDown, Rgb(1.0)}});
  EXPECT_DOUBLE_EQ(scalar_importance_of_path(behind, grid), 0.0);
  EXPECT_DOUBLE_EQ(scalar_importance_of_path(PhotonPath{}, grid), 0.0);
}

}  // namespace
}  // namespace ps
