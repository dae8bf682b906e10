// The chains' defaults converge where the published choices do not
// (issue 12; notes/metropolis.md): at equal iterations, on scenes chosen so
// that the bias of the published choice stands far outside the noise.
//  - RAPT's per-pass visible share against UPS while the radii shrink a
//    lot; the running share is too bright.
//  - The paper's method with the F-invariant exchange on a tiny Door (M
//    varies strongly, visible paths are rare) against UPS and the path
//    tracer; the published exchange is too dark.
// The tolerances come from the spread measured over seeds (the comments).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cli_runner.h"
#include "cornell_fixture.h"
#include "render/pt/path_tracer.h"
#include "scene/gltf_reader.h"
#include "sppm/sppm_renderer.h"

namespace ps {
namespace {

// The mean over every pixel and channel.
double image_mean(const Image& im) {
  double sum = 0;
  for (float v : im.rgb) sum += v;
  return im.rgb.empty() ? 0.0 : sum / double(im.rgb.size());
}

double sppm_mean(const RenderContext& ctx, const SppmSettings& s, int iterations) {
  SppmRenderer r(ctx, s);
  for (int i = 0; i < iterations; ++i) r.run_iteration();
  return image_mean(r.image());
}

// Cornell at 8x8 with alpha = 0.1: after 240 iterations R is 8 % of R_0,
// a third of a pixel's footprint, and the visible share of a uniform path
// has fallen with R^2. A running share averages the early passes' larger
// shares into every pass. UPS and RAPT of one seed trace the same eye
// passes, so their ratio is far less noisy than either mean. Measured over
// seeds 1-24 with the chain's numbers made when read (image mean over
// pixels and channels): per-pass RAPT / UPS 0.9802 0.9999 0.9975 1.0055
// 0.9950 0.9945 0.9959 0.9947 1.0013 1.0018 1.0041 0.9968 0.9906 0.9927
// 0.9980 0.9948 0.9933 0.9928 0.9922 0.9865 1.0020 0.9977 1.0061 1.0015
// (mean 0.9965, sd 0.0060; seeds 1-8 of the chain before, mean 0.9973, sd
// 0.0038); running / UPS, seeds 1-8, 1.1758 1.1822 1.1959 1.1925 1.1782
// 1.1776 1.1913 1.1802 (mean 1.184). Bounds: 1 +/- 0.022 (the mean's
// offset plus 3 sd) and above 1.10 (12 sd below the running share's mean).
TEST(ChainConsistency, RaptPerPassShareAgreesWithUpsWhileTheRadiiShrink) {
  RenderContext ctx = testing::cornell().ctx;
  ctx.width = ctx.height = 8;
  SppmSettings s;
  s.photons_per_pass = 500;
  s.alpha = 0.1;
  s.radius_rule = RadiusRule::kz;
  s.seed = 1;
  const int iterations = 240;
  s.shooting = PhotonShooting::ups;
  const double ups = sppm_mean(ctx, s, iterations);
  s.shooting = PhotonShooting::rapt;
  s.metropolis.rapt_share = RaptShare::pass;
  const double pass = sppm_mean(ctx, s, iterations) / ups;
  s.metropolis.rapt_share = RaptShare::running;
  const double running = sppm_mean(ctx, s, iterations) / ups;
  std::printf("[rapt share] per pass / ups %.4f, running / ups %.4f\n", pass, running);
  EXPECT_NEAR(pass, 1.0, 0.022);
  EXPECT_GT(running, 1.10);
}

struct Door {
  Scene scene = read_gltf(testing::source_path("scenes/door.gltf"));
  Bvh bvh{scene.triangles, scene.degenerate};
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, scene.cameras[0], 24, 18};
};

// The Door at 24x18 with R_0 = 0.2 m: 0.6 % of uniform paths visible, M
// spanning the scale map's range. 80 iterations of 4000 paths (10 UPS
// passes, then the chain), against UPS at the same iterations and a
// 1024-path path tracer. Measured over seeds 1-6 (image means, against a
// 512-path reference): UPS / PT 0.987 0.996 1.048 0.999 1.021 1.019; mh /
// PT 1.020 1.044 1.026 1.035 1.021 0.995 (mean 1.023, sd 0.017); mh / UPS
// 1.033 1.049 0.979 1.036 0.999 0.977 (mean 1.012, sd 0.030); published
// exchange / PT 1.124 1.211 1.198 1.256 1.144 1.082 (mean 1.169, sd 0.064;
// at 2000 paths per pass over seeds 1-8 mean 1.211, never below 1.11).
// The reference's own noise: two 1024-path images differ by 1.4 % in mean.
// Two seeds are averaged: mh / PT within 0.08 (its offset plus 3 sd of the
// two-seed mean and the reference, sqrt(0.012^2 + 0.014^2)), mh / UPS
// within 0.075 (offset plus 3 x 0.021); the published exchange must lie
// outside the band mh must lie in (above 1.08: 2 sd of its two-seed mean
// below its measured mean).
TEST(ChainConsistency, OursWithMhAgreesWithUpsAndThePathTracerOnATinyDoor) {
  const Door door;
  PathTracerSettings pt;
  pt.spp = 1024;
  pt.seed = 99;
  pt.quiet = true;
  PathTracerStats pt_stats;
  const double reference = image_mean(render_path_traced(door.ctx, pt, &pt_stats));
  SppmSettings s;
  s.photons_per_pass = 4000;
  s.initial_radius = 0.2;
  const int iterations = 80;
  const int seeds = 2;
  double ups = 0, mh = 0, paper = 0;
  for (uint64_t seed = 1; seed <= uint64_t(seeds); ++seed) {
    s.seed = seed;
    s.shooting = PhotonShooting::ups;
    ups += sppm_mean(door.ctx, s, iterations) / seeds;
    s.shooting = PhotonShooting::ours;
    s.metropolis.exchange = ExchangeRule::mh;
    mh += sppm_mean(door.ctx, s, iterations) / seeds;
    s.metropolis.exchange = ExchangeRule::paper;
    paper += sppm_mean(door.ctx, s, iterations) / seeds;
  }
  std::printf("[door] ups / pt %.4f, mh / pt %.4f, mh / ups %.4f, published / pt %.4f, published / ups %.4f\n",
              ups / reference, mh / reference, mh / ups, paper / reference, paper / ups);
  EXPECT_NEAR(mh / reference, 1.0, 0.08);
  EXPECT_NEAR(mh / ups, 1.0, 0.075);
  EXPECT_GT(paper / reference, 1.08);
}

}  // namespace
}  // namespace ps
