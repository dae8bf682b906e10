// RAPT and the paper's method in the renderer: unbiased where they must be
// (against UPS and the path tracer on Cornell), the published exchange's
// deviation measured, determinism, and the degenerate cases.
#include <gtest/gtest.h>

#include <cmath>

#include "cornell_fixture.h"
#include "image/metrics.h"
#include "scene_builders.h"
#include "sppm/sppm_renderer.h"
#include "util/error.h"

namespace ps {
namespace {

constexpr int kSize = testing::kCornellSize;
using testing::cornell;
const Image& reference() { return testing::cornell_reference(); }

SppmSettings settings_for(PhotonShooting method, ExchangeRule exchange, uint64_t seed) {
  SppmSettings s;
  s.photons_per_pass = 10000;
  s.max_depth = 16;
  s.seed = seed;
  s.shooting = method;
  s.metropolis.exchange = exchange;
  return s;
}

Image render(const RenderContext& ctx, const SppmSettings& s, int iterations) {
  SppmRenderer r(ctx, s);
  for (int i = 0; i < iterations; ++i) r.run_iteration();
  return r.image();
}

double worst_channel_deviation(const ImageMetrics& m) {
  return std::max({std::abs(m.mean_r / m.ref_mean_r - 1), std::abs(m.mean_g / m.ref_mean_g - 1),
                   std::abs(m.mean_b / m.ref_mean_b - 1)});
}

TEST(MetropolisMethods, RaptAndOursWithMhExchangeAgreeWithThePathTracer) {
  for (PhotonShooting method : {PhotonShooting::rapt, PhotonShooting::ours}) {
    ImageMetrics m = compare_images(reference(), render(cornell().ctx, settings_for(method, ExchangeRule::mh, 1), 32));
    EXPECT_LT(worst_channel_deviation(m), 0.02) << (method == PhotonShooting::rapt ? "rapt" : "ours");
  }
  ImageMetrics ups = compare_images(reference(), render(cornell().ctx, settings_for(PhotonShooting::ups, ExchangeRule::mh, 1), 32));
  EXPECT_LT(worst_channel_deviation(ups), 0.02) << "ups";
}

// RAPT's target is 0/1, for which the published unconditional swap is
// exact; for the paper's F = M U it is not (notes/equations.md). Measured, not
// hidden: notes/metropolis.md records the figures this prints.
TEST(MetropolisMethods, PublishedExchangeIsExactForRaptAndMeasuredForOurs) {
  ImageMetrics rapt = compare_images(reference(), render(cornell().ctx, settings_for(PhotonShooting::rapt, ExchangeRule::paper, 2), 32));
  EXPECT_LT(worst_channel_deviation(rapt), 0.02);
  ImageMetrics ours = compare_images(reference(), render(cornell().ctx, settings_for(PhotonShooting::ours, ExchangeRule::paper, 2), 32));
  double dev_r = ours.mean_r / ours.ref_mean_r - 1, dev_g = ours.mean_g / ours.ref_mean_g - 1,
         dev_b = ours.mean_b / ours.ref_mean_b - 1;
  std::printf("ours --exchange paper, mean against the path tracer: r %+.4f g %+.4f b %+.4f\n", dev_r, dev_g, dev_b);
  EXPECT_LT(worst_channel_deviation(ours), 0.10) << "the bias is small on Cornell, where most paths are visible";
}

TEST(MetropolisMethods, SameSeedGivesBitIdenticalImageForEveryMethod) {
  for (PhotonShooting method : {PhotonShooting::ups, PhotonShooting::rapt, PhotonShooting::ours}) {
    for (ExchangeRule rule : {ExchangeRule::paper, ExchangeRule::mh}) {
      SppmSettings s = settings_for(method, rule, 5);
      s.photons_per_pass = 1000;
      s.preprocess_passes = 2;
      RenderContext ctx = cornell().ctx;
      ctx.width = ctx.height = 12;
      std::vector<float> a = render(ctx, s, 4).rgb, b = render(ctx, s, 4).rgb;
      s.seed = 6;
      std::vector<float> c = render(ctx, s, 4).rgb;
      EXPECT_EQ(a, b);
      EXPECT_NE(a, c);
    }
  }
}

// Two closed rooms, the light in the second: the camera in the first never
// sees a photon path.
Scene two_rooms_scene() {
  Scene scene;
  scene.path = "two-rooms.gltf";
  uint32_t wall = testing::add_material(scene, testing::diffuse(0.5));
  uint32_t lamp = testing::add_material(scene, testing::diffuse(0.0, Rgb(5.0)));
  testing::add_room(scene, Vec3(0, 0, 0), Vec3(1, 1, 1), wall);
  testing::add_room(scene, Vec3(3, 0, 0), Vec3(4, 1, 1), wall);
  testing::add_quad(scene, Vec3(3.3f, 0.99f, 0.3f), Vec3(3.7f, 0.99f, 0.3f), Vec3(3.7f, 0.99f, 0.7f), Vec3(3.3f, 0.99f, 0.7f), lamp);
  return scene;
}

struct TwoRooms {
  Scene scene = two_rooms_scene();
  Camera cam = testing::look_at(Vec3(0.5f, 0.5f, 0.1f), Vec3(0.5f, 0.5f, 1), Vec3(0, 1, 0), 60);
  Bvh bvh{scene.triangles, scene.degenerate};
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, cam, 8, 8};
};

// A camera in one closed room and the light in another: no photon path is
// ever visible. Both chains give up with an error naming the scene.
TEST(MetropolisMethods, NoVisiblePathStopsWithAnErrorNamingTheScene) {
  const TwoRooms rooms;
  const RenderContext& ctx = rooms.ctx;
  for (PhotonShooting method : {PhotonShooting::rapt, PhotonShooting::ours}) {
    SppmSettings s = settings_for(method, ExchangeRule::paper, 1);
    s.photons_per_pass = 100;
    s.preprocess_passes = 1;
    s.metropolis.max_initial_tries = 5000;
    SppmRenderer r(ctx, s);
    try {
      for (int i = 0; i < 3; ++i) r.run_iteration();
      ADD_FAILURE() << "no error";
    } catch (const RunError& e) {
      EXPECT_NE(std::string(e.what()).find("two-rooms.gltf: no photon path reached a visible surface in 5000"), std::string::npos)
          << e.what();
    }
  }
}

// The search for the first state respects the time budget and interrupts
// (issue 26, defect 4): it traced up to 100 x --photons uniform paths and
// checked neither (`--seconds 1` ran 672 s and ignored SIGTERM). Now it
// checks the pass's deadline every Deadline::kPathsPerCheck paths, as the
// pass does: past it, the pass ends with no chain path, the chain still
// searching, and the renderer says so; in time, the search still runs its
// full course and gives up with the error above.
TEST(MetropolisMethods, TheFirstStateSearchEndsAtTheDeadline) {
  const TwoRooms rooms;
  const RenderContext& ctx = rooms.ctx;
  for (PhotonShooting method : {PhotonShooting::rapt, PhotonShooting::ours}) {
    SCOPED_TRACE(method == PhotonShooting::rapt ? "rapt" : "ours");
    SppmSettings s = settings_for(method, ExchangeRule::mh, 1);
    s.photons_per_pass = 100000;
    s.preprocess_passes = 1;
    s.metropolis.max_initial_tries = 100000000;  // hours of paths: only the deadline ends it
    SppmRenderer r(ctx, s);
    if (method == PhotonShooting::ours) r.run_iteration(Deadline(1e-9));  // the UPS pass before the maps
    ASSERT_NO_THROW(r.run_iteration(Deadline(1e-9)));
    ASSERT_EQ(r.stats().chain_passes.size(), 1u);
    EXPECT_EQ(r.stats().chain_passes.back().steps, 0u);
    EXPECT_EQ(r.stats().chain_passes.back().candidates, method == PhotonShooting::ours ? 256u : 16u);
    bool said = false;
    for (const std::string& w : r.warnings()) said = said || w.find("no first state of the chain in 256 uniform paths") != std::string::npos;
    EXPECT_TRUE(said) << (r.warnings().empty() ? "no warning" : r.warnings().back());
  }
}

TEST(MetropolisMethods, VisibilityRadiusBelowInitialRadiusIsRefused) {
  SppmSettings s = settings_for(PhotonShooting::ours, ExchangeRule::paper, 1);
  s.initial_radius = 0.02;
  s.visibility_radius = 0.01;
  SppmRenderer r(cornell().ctx, s);
  EXPECT_THROW(r.run_iteration(), InputError);
}

TEST(MetropolisMethods, ChainPassRefusesGatherRadiiBeyondTheVisibilityRadius) {
  MetropolisShooter shooter(cornell().ctx, PhotonShooting::rapt, MetropolisSettings{}, 8, 1);
  std::vector<HitPoint> hps = {HitPoint{Vec3(0.2f, 0, 0.2f), Vec3(0, 1, 0), Rgb(1.0), 0, 0}};
  std::vector<Real> radii = {Real(0.05)};
  HitPointKdTree tree({hps[0].p}, radii);
  PhotonSums sums;
  sums.reset(1);
  EXPECT_THROW(shooter.run_pass(1, 10, hps, radii, tree, Real(0.04), &sums), std::logic_error);
}

// Ours records through a grid built from the radii by hit point: radii or a
// tree of other hit points are refused (the radii by the grid's build, its
// std::invalid_argument a std::logic_error), not read past their end.
TEST(MetropolisMethods, ChainPassRefusesRadiiOrTreeOfOtherHitPoints) {
  const RenderContext& ctx = cornell().ctx;
  MetropolisShooter shooter(ctx, PhotonShooting::ours, MetropolisSettings{}, 8, 1);
  shooter.set_scalar_importance(std::vector<double>(size_t(ctx.width) * size_t(ctx.height), 1.0));
  std::vector<HitPoint> hps = {HitPoint{Vec3(0.2f, 0, 0.2f), Vec3(0, 1, 0), Rgb(1.0), 0, 0},
                               HitPoint{Vec3(0.3f, 0, 0.2f), Vec3(0, 1, 0), Rgb(1.0), 0, 1}};
  std::vector<Real> radii = {Real(0.01), Real(0.01)};
  HitPointKdTree tree({hps[0].p, hps[1].p}, radii), other({hps[0].p}, {radii[0]});
  PhotonSums sums;
  sums.reset(2);
  EXPECT_THROW(shooter.run_pass(1, 1, hps, {radii[0]}, tree, Real(0.04), &sums), std::logic_error);
  EXPECT_THROW(shooter.run_pass(1, 1, hps, radii, other, Real(0.04), &sums), std::logic_error);
  // The same pass with its own tree and radii runs (seed 1 finds a first
  // state on the two floor points).
  EXPECT_EQ(shooter.run_pass(1, 1, hps, radii, tree, Real(0.04), &sums).steps, 1u);
}

// No UPS pass before the maps: the density map is empty, rho_mid = 0, and
// the scale map is 1 everywhere (M = V), with a warning; the render goes on.
TEST(MetropolisMethods, ZeroMiddleDensityWarnsAndFallsBackToVisualImportance) {
  SppmSettings s = settings_for(PhotonShooting::ours, ExchangeRule::mh, 1);
  s.photons_per_pass = 2000;
  s.preprocess_passes = 0;
  SppmRenderer r(cornell().ctx, s);
  r.run_iteration();
  r.run_iteration();
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("rho_mid = 0"), std::string::npos);
  ASSERT_NE(r.maps(), nullptr);
  EXPECT_TRUE(r.maps()->scale_was_flat);
  EXPECT_GT(sum_of_chain_passes(r.stats().chain_passes).recorded_visible, 0u);
}

}  // namespace
}  // namespace ps
