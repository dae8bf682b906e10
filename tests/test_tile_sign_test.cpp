// The comparison of two SPPM runs of the same settings
// (image/tile_sign_test.h): its tiles and statistic by hand, and on UPS
// renders of Cornell: 40 independent pairs give small p-values as often as
// the binomial allows, and the lamp 5 % brighter is seen.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "binomial_bounds.h"
#include "cli_runner.h"
#include "constant_image.h"
#include "image/noise_test.h"
#include "image/tile_sign_test.h"
#include "scene/emitters.h"
#include "scene/gltf_reader.h"
#include "sppm/sppm_renderer.h"

namespace ps {
namespace {

// 48x24 holds two cells; each tile is the 16x16 centre of its 24x24 cell.
TEST(TileSignTest, TilesAreTheCellCentresAndTheStatisticByHand) {
  Image a = testing::constant_image(48 + 5, 24 + 7, 1.0f), b = a;  // partial cells at the right and bottom are left out
  for (int y = 4; y < 20; ++y) {
    for (int x = 4; x < 20; ++x) b.pixel(x, y)[0] = 4.0f;       // tile 0: sum b - sum a = 256 * 3
    for (int x = 28; x < 44; ++x) b.pixel(x, y)[0] = 2.5f;      // tile 1: 256 * 1.5
  }
  // tile 0: r = 768 / (768 + 1536) = 1/3; tile 1: r = 384 / (768 + 1152) = 1/5;
  // z = (1/3 + 1/5) / sqrt(1/9 + 1/25) = 8 / sqrt(34).
  const double z = 8 / std::sqrt(34.0);
  TileSignTest t = tile_sign_test(a, b);
  EXPECT_EQ(t.tiles, 2);
  EXPECT_NEAR(t.z_shift, z, 1e-12);
  // Gutters, and what lies beyond the last whole cell, are not looked at.
  b.pixel(2, 2)[1] = 100.0f;
  b.pixel(30, 21)[2] = 100.0f;
  b.pixel(50, 28)[0] = 100.0f;
  t = tile_sign_test(a, b);
  EXPECT_NEAR(t.z_shift, z, 1e-12);
  // A black tile in both images is left out.
  Image dark = testing::constant_image(48, 24, 0.0f);
  for (int y = 0; y < 24; ++y)
    for (int x = 24; x < 48; ++x) dark.pixel(x, y)[0] = 1.0f;
  EXPECT_EQ(tile_sign_test(dark, dark).tiles, 1);
}

// Twelve tiles all brighter in b: of the 2^12 sign patterns only two reach
// |sum|, so p = 2 / 4096 up to the draws' error.
TEST(TileSignTest, EveryTileBrighterGivesTheSmallestPValue) {
  const Image a = testing::constant_image(24 * 4, 24 * 3, 1.0f), b = testing::constant_image(24 * 4, 24 * 3, 1.1f);
  const TileSignTest t = tile_sign_test(a, b);
  EXPECT_EQ(t.tiles, 12);
  EXPECT_NEAR(t.z_shift, std::sqrt(12.0), 1e-9);
  EXPECT_NEAR(t.p_value, 2.0 / 4096, 0.0003);
  EXPECT_EQ(tile_sign_test(a, a).p_value, 1.0);
}

struct UpsCornell {
  Scene scene;
  Bvh bvh;
  EmitterTable emitters;
  RenderContext ctx;
  UpsCornell(double emission_scale, int w, int h)
      : scene(read_gltf(testing::source_path("scenes/cornell.gltf"))), bvh(scale(scene, emission_scale).triangles, scene.degenerate),
        emitters(build_emitter_table(scene)), ctx{scene, bvh, emitters, scene.cameras[0], w, h} {}
  static const Scene& scale(Scene& s, double k) {
    for (Material& m : s.materials) m.emission = m.emission * k;
    return s;
  }
  Image render(uint64_t seed, int iterations, int64_t photons) const {
    SppmSettings s;
    s.seed = seed;
    s.photons_per_pass = photons;
    SppmRenderer r(ctx, s);
    for (int i = 0; i < iterations; ++i) r.run_iteration();
    return r.image();
  }
};

// 40 pairs of 120x96 UPS renders (20 tiles each), 4 iterations of 2000
// photons: a few seconds.
TEST(TileSignTest, FalseAlarmRateOverIndependentUpsPairs) {
  const UpsCornell cornell(1.0, 120, 96);
  const int pairs = 40;
  int alarms = 0, below_10 = 0, below_50 = 0;
  for (int k = 0; k < pairs; ++k) {
    const TileSignTest t = tile_sign_test(cornell.render(700 + 2 * k, 4, 2000), cornell.render(701 + 2 * k, 4, 2000));
    ASSERT_EQ(t.tiles, 20);
    alarms += t.p_value < kFalseAlarmRate;
    below_10 += t.p_value < 0.1;
    below_50 += t.p_value < 0.5;
  }
  std::printf("UPS pairs: %d false alarms of %d at %g; p < 0.1: %d, p < 0.5: %d\n", alarms, pairs, kFalseAlarmRate,
              below_10, below_50);
  EXPECT_TRUE(testing::within(alarms, testing::binomial_bounds(pairs, kFalseAlarmRate, 1e-3)));
  EXPECT_TRUE(testing::within(below_10, testing::binomial_bounds(pairs, 0.1, 1e-3)));
  EXPECT_TRUE(testing::within(below_50, testing::binomial_bounds(pairs, 0.5, 1e-3)));
}

TEST(TileSignTest, UpsWithTheLampFivePercentBrighterIsSeen) {
  const UpsCornell cornell(1.0, 120, 96), brighter(1.05, 120, 96);
  const TileSignTest t = tile_sign_test(cornell.render(41, 16, 20000), brighter.render(42, 16, 20000));
  EXPECT_LT(t.p_value, kFalseAlarmRate);
  EXPECT_GT(t.z_shift, 0);
}

}  // namespace
}  // namespace ps
