// SPPM with uniform photon shooting against closed-form answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "scene_builders.h"
#include "view_factor.h"
#include "sppm/photon_gather.h"
#include "sppm/sppm_renderer.h"
#include "sppm/uniform_photon_pass.h"
#include "util/error.h"
#include "util/share.h"

namespace ps {
namespace {

using testing::add_quad;
using testing::diffuse;
using testing::look_at;
using testing::rectangle_view_factor;

// Photons count at a hit point only from its eye side, and then add
// beta * (rho / pi) * phi_p * (1/F): Eq. (5) by hand.
TEST(PhotonGather, CountsPhotonsFromTheFrontOnlyWithEq5Weight) {
  Scene scene;
  testing::add_material(scene, diffuse(0.5));
  std::vector<HitPoint> hps = {HitPoint{Vec3(0, 0, 0), Vec3(0, 1, 0), Rgb(2.0, 1.0, 0.5), 0, 0}};
  HitPointKdTree tree({hps[0].p}, {Real(0.1)});
  PhotonSums sums;
  sums.reset(1);
  PhotonPath path;
  path.deposits = {PhotonDeposit{Vec3(0.05f, 0, 0), Vec3(0, -1, 0), Rgb(10.0)},   // from behind
                   PhotonDeposit{Vec3(0.2f, 0, 0), Vec3(0, 1, 0), Rgb(10.0)},    // outside the radius
                   PhotonDeposit{Vec3(0, 0, 0.1f), Vec3(0.6f, 0.8f, 0), Rgb(10.0)}};  // on the radius, from the front
  size_t counted = record_photon_path(path, 0.25, hps, tree, scene, &sums);
  EXPECT_EQ(counted, 1u);
  EXPECT_DOUBLE_EQ(sums.M[0], 1.0);
  EXPECT_DOUBLE_EQ(sums.phi[0].r, 2.0 * 0.5 / kPiD * 10.0 * 0.25);
  EXPECT_DOUBLE_EQ(sums.phi[0].b, 0.5 * 0.5 / kPiD * 10.0 * 0.25);
}

struct LitPlane {
  static constexpr double rho = 0.5, Le = 3.0, h = 1.0, half = 1.0;
  Scene scene;
  Camera camera;
  LitPlane() {
    uint32_t floor = testing::add_material(scene, diffuse(rho));
    uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(Le)));
    add_quad(scene, Vec3(-20, 0, -20), Vec3(-20, 0, 20), Vec3(20, 0, 20), Vec3(20, 0, -20), floor);
    Real s = Real(half), y = Real(h);
    add_quad(scene, Vec3(-s, y, -s), Vec3(s, y, -s), Vec3(s, y, s), Vec3(-s, y, s), lamp);
    camera = look_at(Vec3(0, 0.5f, 0), Vec3(0, 0, 0), Vec3(0, 0, 1), 40);
  }
  // The floor's radiance seen through pixel (x, y): rho * L_e * F at the
  // point the pixel's centre ray meets the floor.
  double expected_mean(int size) const {
    double sum = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        Ray r = camera_ray(camera, size, size, Real(x) + Real(0.5), Real(y) + Real(0.5));
        double t = -double(r.o.y) / r.d.y;
        double px = r.o.x + t * r.d.x, pz = r.o.z + t * r.d.z;
        sum += rho * Le * rectangle_view_factor(px, pz, -half, half, -half, half, h);
      }
    return sum / (size * size);
  }
};

Rgb image_mean(const Image& im) {
  Rgb m;
  for (size_t i = 0; i < im.rgb.size(); i += 3) m += Rgb(im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]);
  return m / double(im.width * im.height);
}

// The density estimate of a diffuse plane under a known irradiance: catches
// a double cosine, a wrong pi and a wrong emitted flux.
TEST(Sppm, LitPlaneRadianceMatchesClosedFormUnderBothRadiusRules) {
  LitPlane lp;
  Bvh bvh(lp.scene.triangles, lp.scene.degenerate);
  EmitterTable emitters = build_emitter_table(lp.scene);
  const int size = 32;
  RenderContext ctx{lp.scene, bvh, emitters, lp.camera, size, size};
  double expected = lp.expected_mean(size);
  for (RadiusRule rule : {RadiusRule::kz, RadiusRule::ppm}) {
    SppmSettings s;
    s.photons_per_pass = 40000;
    s.radius_rule = rule;
    s.seed = 4;
    SppmRenderer r(ctx, s);
    for (int i = 0; i < 24; ++i) r.run_iteration();
    Rgb mean = image_mean(r.image());
    EXPECT_NEAR(mean.r, expected, 0.02 * expected) << (rule == RadiusRule::kz ? "kz" : "ppm");
    EXPECT_NEAR(mean.g, expected, 0.02 * expected);
    // Every photon lands on the floor, and the camera sees part of it.
    const UniformPassCounters& ups = r.stats().uniform;
    const double visible_share = share(ups.visible, ups.paths);
    EXPECT_GT(visible_share, 0.0);
    EXPECT_LT(visible_share, 0.2);
    EXPECT_EQ(r.photon_paths(), uint64_t(24 * 40000));
    EXPECT_EQ(ups.paths, uint64_t(24 * 40000));
    EXPECT_EQ(visible_paths(r.stats()), ups.visible);
    // Every 16th path is also judged under r_vis = R_0 >= the current radii.
    EXPECT_EQ(ups.sampled, uint64_t(24 * 40000 / 16));
    EXPECT_GT(share(ups.sampled_visible_rvis, ups.sampled), 0.9 * visible_share);
  }
}

TEST(Sppm, RadiusFollowsEq13ClosedFormAndStartsAtFourPixelFootprints) {
  LitPlane lp;
  Bvh bvh(lp.scene.triangles, lp.scene.degenerate);
  EmitterTable emitters = build_emitter_table(lp.scene);
  RenderContext ctx{lp.scene, bvh, emitters, lp.camera, 16, 16};
  SppmSettings s;
  s.photons_per_pass = 1000;
  SppmRenderer r(ctx, s);
  for (int i = 0; i < 10; ++i) r.run_iteration();
  // The hit points cover the floor seen by a 40 degree camera from 0.5 m:
  // a square of side 2 * 0.5 * tan(20 deg) in x and z, 0 in y.
  double side = 2 * 0.5 * std::tan(20 * kPiD / 180);
  double R0 = 4 * (2 * side / 3) / 16;
  EXPECT_NEAR(r.initial_radius(), R0, 0.05 * R0);
  for (const SppmPixelStats& p : r.pixel_stats())
    EXPECT_NEAR(p.R, kz_radius_closed_form(r.initial_radius(), 11, 0.7), 1e-12 * r.initial_radius());
}

// Eq. (2) end to end: with --radius-rule ppm every pixel's radius follows
// R_{i+1} = R_i sqrt((N_i + alpha M_i) / (N_i + M_i)) from the photons M_i
// it counted in iteration i (photons_per_pixel, recorded per iteration) and
// its N_i (Eq. (1), recomputed here), to rounding. Without Eq. (2)'s
// square root R would shrink by the ratio itself: by alpha = 0.7 instead of
// sqrt(0.7) = 0.84 at a pixel's first iteration with photons.
TEST(Sppm, PpmRadiusFollowsEq2FromTheRecordedCounts) {
  LitPlane lp;
  Bvh bvh(lp.scene.triangles, lp.scene.degenerate);
  EmitterTable emitters = build_emitter_table(lp.scene);
  RenderContext ctx{lp.scene, bvh, emitters, lp.camera, 12, 12};
  SppmSettings s;
  s.photons_per_pass = 4000;
  s.radius_rule = RadiusRule::ppm;
  s.seed = 9;
  SppmRenderer r(ctx, s);
  r.run_iteration();
  const size_t pixels = r.pixel_stats().size();
  std::vector<double> R(pixels, r.initial_radius()), N(pixels, 0.0), counted(pixels, 0.0);
  auto step = [&]() {
    for (size_t p = 0; p < pixels; ++p) {
      const double M = r.photons_per_pixel()[p] - counted[p];
      counted[p] = r.photons_per_pixel()[p];
      if (N[p] + M > 0) R[p] *= std::sqrt((N[p] + s.alpha * M) / (N[p] + M));
      N[p] += s.alpha * M;
    }
  };
  step();
  for (int i = 2; i <= 8; ++i) {
    r.run_iteration();
    step();
  }
  double smallest = 1;
  for (size_t p = 0; p < pixels; ++p) {
    SCOPED_TRACE(p);
    EXPECT_NEAR(r.pixel_stats()[p].N, N[p], 1e-9 * N[p]);
    EXPECT_NEAR(r.pixel_stats()[p].R, R[p], 1e-12 * r.initial_radius());
    smallest = std::min(smallest, R[p] / r.initial_radius());
  }
  // The radii did shrink: enough photons arrived for Eq. (2) to act.
  EXPECT_LT(smallest, 0.9);
}

// UPS draws fresh photons in every pass (Section 3): the photons counted at
// one hit point over independent passes scatter like a binomial count, the
// variance of M about its mean, and no two passes give the same sums. A
// pass that reused its predecessor's photons would give variance 0.
TEST(UniformPhotonPass, EveryPassShootsFreshPhotons) {
  LitPlane lp;
  Bvh bvh(lp.scene.triangles, lp.scene.degenerate);
  EmitterTable emitters = build_emitter_table(lp.scene);
  RenderContext ctx{lp.scene, bvh, emitters, lp.camera, 1, 1};
  // Four hit points on the lit floor, each gathering within 0.2 m.
  std::vector<HitPoint> hps;
  std::vector<Vec3> positions;
  for (int j = 0; j < 4; ++j) {
    hps.push_back(HitPoint{Vec3(Real(0.5 * j - 0.75), 0, 0), Vec3(0, 1, 0), Rgb(1.0), 0, j});
    positions.push_back(hps.back().p);
  }
  HitPointKdTree tree(positions, std::vector<Real>(4, Real(0.2)));
  const int passes = 40;
  std::vector<std::vector<double>> M(4);
  std::vector<double> previous;
  for (int i = 1; i <= passes; ++i) {
    PhotonSums sums;
    sums.reset(hps.size());
    UniformPassCounters counters;
    uniform_photon_pass(ctx, 5, i, 3000, 16, hps, tree, Real(0.2), &sums, &counters);
    for (size_t j = 0; j < 4; ++j) M[j].push_back(sums.M[j]);
    EXPECT_NE(sums.M, previous) << "pass " << i;
    previous = sums.M;
  }
  for (size_t j = 0; j < 4; ++j) {
    SCOPED_TRACE(j);
    double mean = 0, var = 0;
    for (double m : M[j]) mean += m;
    mean /= passes;
    for (double m : M[j]) var += (m - mean) * (m - mean);
    var /= passes - 1;
    // 35-55 photons per pass, a binomial count (variance ~ its mean): the
    // sample variance of 40 passes over the mean follows chi^2_39 / 39,
    // below 0.4 or above 2.2 with probability < 1e-4.
    EXPECT_GT(mean, 20.0);
    EXPECT_GT(var, 0.4 * mean);
    EXPECT_LT(var, 2.2 * mean);
  }
}

TEST(Sppm, SameSeedGivesBitIdenticalImage) {
  LitPlane lp;
  Bvh bvh(lp.scene.triangles, lp.scene.degenerate);
  EmitterTable emitters = build_emitter_table(lp.scene);
  RenderContext ctx{lp.scene, bvh, emitters, lp.camera, 12, 12};
  auto render = [&](uint64_t seed) {
    SppmSettings s;
    s.photons_per_pass = 2000;
    s.seed = seed;
    SppmRenderer r(ctx, s);
    for (int i = 0; i < 3; ++i) r.run_iteration();
    return r.image().rgb;
  };
  EXPECT_EQ(render(5), render(5));
  EXPECT_NE(render(5), render(6));
}

}  // namespace
}  // namespace ps

namespace ps {
namespace {

// The guard end to end: a camera close under a tiny lamp of L_e = 1e308
// sees it in every pixel. Iteration 1's pixels are finite, but their
// numbers sum to inf (the guard must not take that for a bad pixel);
// iteration 2's emission sums overflow, and the run ends naming the first
// pixel and the eye pass. The photons (power 1e308 * 4e-6 * pi) stay finite.
TEST(Sppm, ANonFinitePixelEndsTheRunNamingTheFirstPixelAndItsStage) {
  Scene scene;
  scene.path = "lamp.gltf";
  uint32_t floor = testing::add_material(scene, diffuse(0.5));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(1e308)));
  add_quad(scene, Vec3(-20, 0, -20), Vec3(-20, 0, 20), Vec3(20, 0, 20), Vec3(20, 0, -20), floor);
  const Real s = Real(1e-3);
  add_quad(scene, Vec3(-s, 1, -s), Vec3(s, 1, -s), Vec3(s, 1, s), Vec3(-s, 1, s), lamp);
  Camera camera = look_at(Vec3(0, 1 - s, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), 40);
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, camera, 8, 8};
  SppmSettings settings;
  settings.photons_per_pass = 1000;
  SppmRenderer r(ctx, settings);
  r.run_iteration();
  try {
    r.run_iteration();
    ADD_FAILURE() << "iteration 2 should have ended the run";
  } catch (const RunError& e) {
    EXPECT_STREQ(e.what(),
                 "lamp.gltf: pixel (0, 0) became non-finite in the eye pass (emission seen directly) of iteration 2; "
                 "nothing written");
  }
}

// The guard of every SPPM iteration: one sum clears the finite case, and a
// sum that overflows from finite terms must not be taken for a bad pixel.
TEST(NonFiniteStage, NamesTheFirstStageAndIgnoresASumThatOnlyOverflows) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SppmPixelStats s;
  s.R = 0.25;
  s.N = 12;
  s.tau_uniform = Rgb(1, 2, 3);
  s.tau_chain = Rgb(4, 5, 6);
  const Rgb e(0.5, 0.5, 0.5), phi(7, 8, 9);
  EXPECT_EQ(non_finite_stage(e, phi, s), nullptr);

  // Finite terms whose sum is inf: still all finite.
  const double big = std::numeric_limits<double>::max();
  SppmPixelStats huge = s;
  huge.tau_uniform = Rgb(big, big, big);
  EXPECT_EQ(non_finite_stage(Rgb(big, big, big), phi, huge), nullptr);
  // inf and -inf among the terms sum to NaN: caught.
  EXPECT_STREQ(non_finite_stage(Rgb(inf, -inf, 0), phi, s), "the eye pass (emission seen directly)");

  EXPECT_STREQ(non_finite_stage(e, Rgb(0, nan, 0), s), "the photon pass (phi, Eq. (3)/(5))");
  SppmPixelStats bad_r = s;
  bad_r.R = inf;
  EXPECT_STREQ(non_finite_stage(e, phi, bad_r), "the statistics update (N, R: Eq. (1), (2)/(13))");
  SppmPixelStats bad_n = s;
  bad_n.N = nan;
  EXPECT_STREQ(non_finite_stage(e, phi, bad_n), "the statistics update (N, R: Eq. (1), (2)/(13))");
  SppmPixelStats bad_tau = s;
  bad_tau.tau_chain = Rgb(0, 0, -inf);
  EXPECT_STREQ(non_finite_stage(e, phi, bad_tau), "the statistics update (tau, Eq. (4))");
  // The earliest stage wins when several are bad.
  EXPECT_STREQ(non_finite_stage(Rgb(nan, 0, 0), Rgb(inf, 0, 0), bad_tau), "the eye pass (emission seen directly)");
}

}  // namespace
}  // namespace ps
