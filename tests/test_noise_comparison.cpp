// The noise-aware comparison of path-traced images (image/noise_test.h):
// its parts by hand on tiny images; two renders of Cornell with other seeds
// are consistent; with the lamp 5 % brighter they are not; and over 100
// independent pairs the false alarms and the p-values are as often small as
// the binomial allows.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "binomial_bounds.h"
#include "cornell_fixture.h"
#include "image/noise_test.h"
#include "render/pt/path_tracer.h"
#include "scene_builders.h"
#include "util/error.h"

namespace ps {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Image with_values(int w, int h, float value, float sigma) {
  Image image(w, h);
  image.sigma.assign(image.rgb.size(), sigma);
  for (float& v : image.rgb) v = value;
  return image;
}

NoiseTest test_both(const Image& a, const Image& b, double dof = kInf) {
  return noise_test({&a, "a.exr", true, dof}, {&b, "b.exr", true, dof});
}

TEST(NoiseComparison, ZByHandAndTheZeroVarianceValuesLeftOut) {
  Image a = with_values(2, 1, 1.0f, 0.3f), b = with_values(2, 1, 1.0f, 0.4f);
  b.pixel(1, 0)[0] = 2.0f;                            // d = 1 over sqrt(0.09 + 0.16) = 0.5: z = 2
  a.pixel(0, 0)[2] = b.pixel(0, 0)[2] = 0.0f;         // a = b = 0 ...
  a.sigma[2] = b.sigma[2] = 0.0f;                     // ... with zero sigma: left out
  const NoiseTest t = test_both(a, b);
  EXPECT_EQ(t.values, 5u);
  EXPECT_EQ(t.zero_variance, 1u);
  EXPECT_EQ(t.pixels, 2u);
  EXPECT_NEAR(t.z_max, 2.0, 1e-6);  // the float rounding term moves z by ~1e-15
  EXPECT_NEAR(t.z_rms, std::sqrt(4.0 / 5.0), 1e-6);
  EXPECT_EQ(t.frac_z_gt_3, 0.0);
  EXPECT_NEAR(t.variance_ratio, 1.0 / (5 * 0.25), 1e-6);
  EXPECT_TRUE(t.consistent);
}

TEST(NoiseComparison, IdenticalImagesAndAllZeroImages) {
  const Image a = with_values(8, 8, 0.5f, 0.1f);
  const NoiseTest same = test_both(a, a);
  EXPECT_EQ(same.z_max, 0.0);
  EXPECT_TRUE(same.consistent);
  const Image black = with_values(8, 8, 0.0f, 0.0f);
  const NoiseTest none = test_both(black, black);
  EXPECT_EQ(none.values, 0u);
  EXPECT_EQ(none.zero_variance, 192u);
  EXPECT_TRUE(none.consistent);  // nothing but equal zeros
}

// Both sigma zero (every path gave the same value, as on a lamp seen
// directly) and the values differ: only float rounding is left to explain
// it, so the largest |z| is enormous and the verdict no.
TEST(NoiseComparison, ExactPixelsThatDifferAreInconsistent) {
  Image a = with_values(16, 16, 0.5f, 0.1f), b = a;
  a.pixel(3, 3)[1] = 17.0f;
  b.pixel(3, 3)[1] = 17.85f;
  a.sigma[size_t(3 * (3 * 16 + 3) + 1)] = b.sigma[size_t(3 * (3 * 16 + 3) + 1)] = 0.0f;
  const NoiseTest t = test_both(a, b);
  EXPECT_GT(t.z_max, 1e5);
  EXPECT_LT(t.p_value_max, 1e-6);
  EXPECT_FALSE(t.consistent);
}

TEST(NoiseComparison, OneSigmaOnlyUsesThatOne) {
  Image a = with_values(1, 1, 1.0f, 0.1f), b = with_values(1, 1, 1.3f, 7.0f);
  const NoiseTest t = noise_test({&a, "a.exr", true, kInf}, {&b, "b.exr", false, 0});
  EXPECT_NEAR(t.z_max, 3.0, 1e-5);  // 0.3 / 0.1: b's sigma does not enter
  b.sigma.clear();                 // and need not exist
  EXPECT_NO_THROW(noise_test({&a, "a.exr", true, kInf}, {&b, "b.exr", false, 0}));
}

TEST(NoiseComparison, FewBatchesLeaveTheMaxTestOut) {
  Image a = with_values(4, 4, 1.0f, 0.1f), b = a;
  b.pixel(0, 0)[0] = 3.0f;  // z = 14
  EXPECT_EQ(test_both(a, b, 15).max_test_values, 48u);
  EXPECT_FALSE(test_both(a, b, 15).consistent);
  const NoiseTest few = test_both(a, b, 3);
  EXPECT_EQ(few.max_test_values, 0u);
  EXPECT_EQ(few.p_value_max, 1.0);
}

TEST(NoiseComparison, BadSigmaIsAnInputErrorNamingTheFile) {
  Image a = with_values(3, 2, 1.0f, 0.1f), b = a;
  b.sigma[size_t(3 * (1 * 3 + 2) + 1)] = -0.5f;
  try {
    test_both(a, b);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("b.exr: sigma at pixel (2, 1) channel G is -0.5;", 0), 0u) << e.what();
  }
  b.sigma.resize(3);
  EXPECT_THROW(test_both(a, b), InputError);
  b.sigma.assign(b.rgb.size(), std::numeric_limits<float>::quiet_NaN());
  EXPECT_THROW(test_both(a, b), InputError);
}

TEST(NoiseComparison, DegreesOfFreedomFromTheBatchCount) {
  Image image;
  EXPECT_EQ(sigma_degrees_of_freedom(image, "x.exr"), kInf);
  image.metadata = {{"sigma_batches", "16"}};
  EXPECT_EQ(sigma_degrees_of_freedom(image, "x.exr"), 15.0);
  for (const char* bad : {"1", "", "16x", "-3"}) {
    image.metadata = {{"sigma_batches", bad}};
    EXPECT_THROW(sigma_degrees_of_freedom(image, "x.exr"), InputError) << bad;
  }
}

// Cornell with every emission scaled, rendered here.
struct ScaledCornell {
  Scene scene;
  Bvh bvh;
  EmitterTable emitters;
  RenderContext ctx;
  ScaledCornell(double scale, int size)
      : scene(scaled_scene(scale)), bvh(scene.triangles, scene.degenerate), emitters(build_emitter_table(scene)),
        ctx{scene, bvh, emitters, scene.cameras[0], size, size} {}
  static Scene scaled_scene(double scale) {
    Scene s = read_gltf(testing::source_path("scenes/cornell.gltf"));
    for (Material& m : s.materials) m.emission = m.emission * scale;
    return s;
  }
};

Image render(const RenderContext& ctx, int spp, uint64_t seed) {
  PathTracerSettings s;
  s.spp = spp;
  s.seed = seed;
  s.max_depth = 16;
  s.quiet = true;
  PathTracerStats stats;
  return render_path_traced(ctx, s, &stats);
}

NoiseTest compare_renders(const Image& a, const Image& b) {
  return noise_test({&a, "a", true, sigma_degrees_of_freedom(a, "a")}, {&b, "b", true, sigma_degrees_of_freedom(b, "b")});
}

TEST(NoiseComparison, TwoRendersWithOtherSeedsAreConsistent) {
  const ScaledCornell cornell(1.0, 32);
  const NoiseTest t = compare_renders(render(cornell.ctx, 256, 21), render(cornell.ctx, 256, 22));
  EXPECT_TRUE(t.consistent) << t.p_value << " " << t.p_value_shift << " " << t.p_value_max;
  EXPECT_NEAR(t.z_rms, 1.0, 0.1);
}

// Every value of the image is 5 % brighter (radiance is linear in the
// emission): the shift test sees it over the whole image, and the pixels
// that see only the lamp, whose every path returns L_e exactly, are
// exactly 5 % off.
TEST(NoiseComparison, TheLampFivePercentBrighterIsInconsistent) {
  const ScaledCornell cornell(1.0, 32), brighter(1.05, 32);
  const NoiseTest t = compare_renders(render(cornell.ctx, 256, 21), render(brighter.ctx, 256, 22));
  EXPECT_FALSE(t.consistent);
  EXPECT_LT(t.p_value_shift, kShiftLevel);
  EXPECT_LT(t.p_value, kExcessLevel);
  EXPECT_GT(t.z_shift, 0);  // b is the brighter one
}

// 100 independent pairs of 16x16 renders at 32 paths per pixel (200 renders,
// a few seconds): the verdict "no" comes as often as a false-alarm rate of
// kFalseAlarmRate allows, and each p-value falls below 0.1 and 0.5 as often
// as a uniform p-value does, all within the binomial's 1e-3 tails.
TEST(NoiseComparison, FalseAlarmRateOverManySeedsIsNearTheStatedOne) {
  const ScaledCornell cornell(1.0, 16);
  const int pairs = 100;
  int alarms = 0, excess_10 = 0, excess_50 = 0, shift_10 = 0, shift_50 = 0;
  for (int k = 0; k < pairs; ++k) {
    const NoiseTest t = compare_renders(render(cornell.ctx, 32, 3000 + 2 * k), render(cornell.ctx, 32, 3001 + 2 * k));
    alarms += !t.consistent;
    excess_10 += t.p_value < 0.1;
    excess_50 += t.p_value < 0.5;
    shift_10 += t.p_value_shift < 0.1;
    shift_50 += t.p_value_shift < 0.5;
  }
  const testing::BinomialBounds stated = testing::binomial_bounds(pairs, kFalseAlarmRate, 1e-3);
  const testing::BinomialBounds at_10 = testing::binomial_bounds(pairs, 0.1, 1e-3);
  const testing::BinomialBounds at_50 = testing::binomial_bounds(pairs, 0.5, 1e-3);
  std::printf("false alarms %d of %d pairs (stated rate %g, at most %d allowed); p < 0.1: excess %d, shift %d; "
              "p < 0.5: excess %d, shift %d\n",
              alarms, pairs, kFalseAlarmRate, stated.high, excess_10, shift_10, excess_50, shift_50);
  EXPECT_TRUE(testing::within(alarms, stated));
  for (int count : {excess_10, shift_10}) EXPECT_TRUE(testing::within(count, at_10));
  for (int count : {excess_50, shift_50}) EXPECT_TRUE(testing::within(count, at_50));
}

}  // namespace
}  // namespace ps
