// The comparison of two sets of independent runs (image/run_set_test.h):
// its regions, splits and statistic by hand, and on made-up runs whose
// distribution is known: sets of one distribution reject at the rate the
// permutation allows; sets of two spreads with one mean, more often.
// The renders' rates are in tests/experiments/compare_sets.sh.
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "binomial_bounds.h"
#include "constant_image.h"
#include "image/noise_test.h"
#include "image/run_set_test.h"
#include "math/rng.h"

namespace ps {
namespace {

std::vector<const Image*> pointers(const std::vector<Image>& images) {
  std::vector<const Image*> p;
  for (const Image& im : images) p.push_back(&im);
  return p;
}

// One constant image per value.
std::vector<Image> constants(const std::vector<float>& values, int w = 8, int h = 8) {
  std::vector<Image> images;
  for (float v : values) images.push_back(testing::constant_image(w, h, v));
  return images;
}

TEST(RunSetTest, RegionsAreTheWholeImageAndTheCellsOfAFourByFourGrid) {
  std::vector<ImageRegion> r = test_regions(32, 32);
  ASSERT_EQ(r.size(), 17u);
  EXPECT_TRUE(r[0].x0 == 0 && r[0].x1 == 32 && r[0].y0 == 0 && r[0].y1 == 32);
  EXPECT_TRUE(r[1].x0 == 0 && r[1].x1 == 8 && r[1].y0 == 0 && r[1].y1 == 8);
  EXPECT_TRUE(r[2].x0 == 8 && r[2].x1 == 16 && r[2].y0 == 0 && r[2].y1 == 8);  // row by row
  EXPECT_TRUE(r[16].x0 == 24 && r[16].x1 == 32 && r[16].y0 == 24 && r[16].y1 == 32);
  // floor(i W / 4): 6 wide gives columns 0, 1, 3, 4, 6; 5 high rows 0, 1, 2, 3, 5.
  r = test_regions(6, 5);
  ASSERT_EQ(r.size(), 17u);
  EXPECT_TRUE(r[2].x0 == 1 && r[2].x1 == 3 && r[2].y0 == 0 && r[2].y1 == 1);
  EXPECT_TRUE(r[16].x0 == 4 && r[16].x1 == 6 && r[16].y0 == 3 && r[16].y1 == 5);
  // 2x3: columns 0, 0, 1, 1, 2 and rows 0, 0, 1, 2, 3: the empty cells are left out.
  r = test_regions(2, 3);
  ASSERT_EQ(r.size(), 1u + 2 * 3);
  EXPECT_TRUE(r[1].x0 == 0 && r[1].x1 == 1 && r[1].y0 == 0 && r[1].y1 == 1);
}

TEST(RunSetTest, SplitsAndTheSmallestPValue) {
  EXPECT_EQ(label_splits(1), 2);
  EXPECT_EQ(label_splits(4), 70);
  EXPECT_EQ(label_splits(5), 252);
  EXPECT_EQ(label_splits(8), 12870);
  EXPECT_EQ(label_splits(10), 184756);
  EXPECT_EQ(label_splits(33), 7219428434016265740);  // C(66, 33), the largest below 2^63
  EXPECT_EQ(label_splits(34), std::numeric_limits<int64_t>::max());
  EXPECT_DOUBLE_EQ(smallest_p_value(5), 2.0 / 252);
  // The least K whose smallest p-value reaches the rate.
  EXPECT_LT(smallest_p_value(kMinimumRunsPerSide), kFalseAlarmRate);
  EXPECT_GT(smallest_p_value(kMinimumRunsPerSide - 1), kFalseAlarmRate);
}

TEST(RunSetTest, MeanOfRunsPixelByPixel) {
  std::vector<Image> runs = constants({1, 2, 6});
  runs[2].pixel(3, 4)[1] = 12;
  const Image mean = mean_of_runs(pointers(runs));
  EXPECT_EQ(mean.pixel(0, 0)[0], 3.0f);
  EXPECT_EQ(mean.pixel(3, 4)[1], 5.0f);
  EXPECT_THROW(mean_of_runs({}), std::invalid_argument);
}

// A = 1..5, B = 6..10 in every entry: means 3 and 8, the variance of 1..10
// is 55 / 6, so z = 5 / sqrt(55 / 6 * 2 / 5) = 5 sqrt(3 / 11); no other
// split is as far apart, so only it and its mirror reach it.
TEST(RunSetTest, SeparatedSetsByHand) {
  const std::vector<Image> a = constants({1, 2, 3, 4, 5}), b = constants({6, 7, 8, 9, 10});
  const RunSetTest t = run_set_test(pointers(a), pointers(b));
  EXPECT_EQ(t.runs_per_side, 5);
  EXPECT_EQ(t.entries, 17 * 3);
  EXPECT_EQ(t.constant_entries, 0);
  EXPECT_NEAR(t.z_max, 5 * std::sqrt(3.0 / 11), 1e-12);
  EXPECT_EQ(t.splits, 252);
  EXPECT_TRUE(t.enumerated);
  EXPECT_DOUBLE_EQ(t.p_value, 2.0 / 252);
  EXPECT_DOUBLE_EQ(t.mean_a, 3.0);
  EXPECT_DOUBLE_EQ(t.mean_b, 8.0);
  EXPECT_NEAR(t.mean_a_se, std::sqrt(0.5), 1e-15);
  // Swapping the sides changes nothing but the sign of B - A.
  const RunSetTest swapped = run_set_test(pointers(b), pointers(a));
  EXPECT_EQ(swapped.z_max, t.z_max);
  EXPECT_EQ(swapped.p_value, t.p_value);
}

// A = 1, 3, 5, 7, 9 and B = 2, 4, ..., 10: z = 1 / sqrt(55 / 6 * 2 / 5) =
// sqrt(3 / 11), a fifth of the extreme split's. Whichever side has the odd
// values, the same p.
TEST(RunSetTest, InterleavedSetsAreConsistent) {
  const std::vector<Image> a = constants({1, 3, 5, 7, 9}), b = constants({2, 4, 6, 8, 10});
  const RunSetTest t = run_set_test(pointers(a), pointers(b));
  EXPECT_NEAR(t.z_max, std::sqrt(3.0 / 11), 1e-12);
  EXPECT_GT(t.p_value, 0.5);
  EXPECT_EQ(run_set_test(pointers(b), pointers(a)).p_value, t.p_value);
}

// A shift confined to channel g of the grid cell x 8-15, y 0-7 is found
// there: the cell's g holds 1.00..1.04 and 2.00..2.04 (z = 1 / (s sqrt(2 /
// 5)) with s^2 the variance of those ten values), the whole image's g a
// sixteenth of the shift with the same spread within a side.
TEST(RunSetTest, TheLargestZIsNamedByItsRegionAndChannel) {
  std::vector<Image> a = constants({1.00f, 1.01f, 1.02f, 1.03f, 1.04f}, 32, 32), b = a;
  for (Image& im : b)
    for (int y = 0; y < 8; ++y)
      for (int x = 8; x < 16; ++x) im.pixel(x, y)[1] += 1;
  const RunSetTest t = run_set_test(pointers(a), pointers(b));
  std::vector<double> cell;
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < 5; ++i) cell.push_back(double(float(1 + 0.01 * i)) + side);
  double mean = 0, s2 = 0;
  for (double v : cell) mean += v / 10;
  for (double v : cell) s2 += (v - mean) * (v - mean) / 9;
  EXPECT_NEAR(t.z_max, 1 / std::sqrt(s2 * 2 / 5), 1e-6);
  EXPECT_TRUE(t.z_max_region.x0 == 8 && t.z_max_region.x1 == 16 && t.z_max_region.y0 == 0 && t.z_max_region.y1 == 8);
  EXPECT_EQ(t.z_max_channel, 1);
}

// An entry equal in all runs (black in b) is left out; runs all equal give
// no entry, t 0 and p 1.
TEST(RunSetTest, EntriesEqualInEveryRunAreLeftOut) {
  std::vector<Image> a = constants({1, 2, 3, 4, 5}), b = constants({6, 7, 8, 9, 10});
  for (auto* side : {&a, &b})
    for (Image& im : *side)
      for (size_t i = 2; i < im.rgb.size(); i += 3) im.rgb[i] = 0;
  const RunSetTest t = run_set_test(pointers(a), pointers(b));
  EXPECT_EQ(t.entries, 17 * 2);
  EXPECT_EQ(t.constant_entries, 17);
  const std::vector<Image> same = constants({2, 2, 2, 2, 2});
  const RunSetTest none = run_set_test(pointers(same), pointers(same));
  EXPECT_EQ(none.entries, 0);
  EXPECT_EQ(none.z_max, 0);
  EXPECT_EQ(none.p_value, 1);
}

// Both sides' runs equal within the side (no spread): the scale over all
// runs still has the difference between the sides, s^2 = 10 / 36 for
// 1 1 1 1 1 2 2 2 2 2, so z = 1 / sqrt(5 / 18 * 2 / 5) = 3.
TEST(RunSetTest, SidesWithoutSpreadKeepAFiniteZ) {
  const std::vector<Image> a = constants({1, 1, 1, 1, 1}), b = constants({2, 2, 2, 2, 2});
  const RunSetTest t = run_set_test(pointers(a), pointers(b));
  EXPECT_NEAR(t.z_max, 3, 1e-12);
  EXPECT_DOUBLE_EQ(t.p_value, 2.0 / 252);
}

// K = 11: C(22, 11) = 705432 splits, more than are enumerated, so
// kSplitDraws are drawn: the separated sets' p is (hits + 1) / (draws + 1)
// with hits the few draws of the two extreme splits, the same every time.
TEST(RunSetTest, ManyRunsDrawTheirSplitsFromAFixedGenerator) {
  std::vector<float> low, high;
  for (int i = 0; i < 11; ++i) {
    low.push_back(float(1 + i));
    high.push_back(float(100 + i));
  }
  const std::vector<Image> a = constants(low, 4, 4), b = constants(high, 4, 4);
  const RunSetTest t = run_set_test(pointers(a), pointers(b));
  EXPECT_FALSE(t.enumerated);
  EXPECT_EQ(t.splits, kSplitDraws);
  EXPECT_GE(t.p_value, 1.0 / (kSplitDraws + 1));
  EXPECT_LT(t.p_value, 6.0 / (kSplitDraws + 1));  // 2 / 705432 per draw: 0.28 hits expected
  EXPECT_EQ(run_set_test(pointers(a), pointers(b)).p_value, t.p_value);
}

TEST(RunSetTest, RefusesTooFewOrUnequalSides) {
  const std::vector<Image> four = constants({1, 2, 3, 4}), five = constants({1, 2, 3, 4, 5}),
                           six = constants({1, 2, 3, 4, 5, 6});
  EXPECT_THROW(run_set_test(pointers(four), pointers(four)), std::invalid_argument);
  EXPECT_THROW(run_set_test(pointers(five), pointers(six)), std::invalid_argument);
  std::vector<Image> wide = constants({1, 2, 3, 4, 5});
  wide[3] = testing::constant_image(9, 8, 4);
  EXPECT_THROW(run_set_test(pointers(five), pointers(wide)), std::invalid_argument);
}

// Made-up runs like a chain's: 4x4 pixels, each value its own noise times
// one random scale per run (the image scale every pixel shares).
Image chain_like_run(Rng& rng, double spread, double scale_spread) {
  Image im(4, 4);
  const double scale = 1 + scale_spread * (2 * rng.uniform_double() - 1);
  // Exponential noise of mean 0 (skewed), so every spread has mean 1.
  for (float& v : im.rgb) v = float(scale * (1 + spread * (-std::log(1 - rng.uniform_double()) - 1)));
  return im;
}

struct Rates {
  int alarms = 0, below_10 = 0, below_50 = 0;
};

Rates rates_over(int pairs, uint64_t seed, double spread_a, double spread_b) {
  Rng rng(seed, 0);
  Rates r;
  for (int k = 0; k < pairs; ++k) {
    std::vector<Image> a, b;
    for (int i = 0; i < kMinimumRunsPerSide; ++i) a.push_back(chain_like_run(rng, spread_a, 0.05));
    for (int i = 0; i < kMinimumRunsPerSide; ++i) b.push_back(chain_like_run(rng, spread_b, 0.05));
    const double p = run_set_test(pointers(a), pointers(b)).p_value;
    r.alarms += p < kFalseAlarmRate;
    r.below_10 += p < 0.1;
    r.below_50 += p < 0.5;
  }
  return r;
}

// K = 5: p takes the values 2j / 252, so P(p < 0.01) = 2/252,
// P(p < 0.1) = 24/252 and P(p < 0.5) = 124/252 exactly for runs of one
// distribution.
TEST(RunSetTest, ExchangeableSetsRejectAtThePermutationsRate) {
  const int pairs = 600;
  const Rates r = rates_over(pairs, 1, 0.3, 0.3);
  std::printf("one distribution, %d pairs of 5 + 5: p < 0.01 in %d, p < 0.1 in %d, p < 0.5 in %d\n", pairs, r.alarms,
              r.below_10, r.below_50);
  EXPECT_TRUE(testing::within(r.alarms, testing::binomial_bounds(pairs, 2.0 / 252, 1e-3)));
  EXPECT_TRUE(testing::within(r.below_10, testing::binomial_bounds(pairs, 24.0 / 252, 1e-3)));
  EXPECT_TRUE(testing::within(r.below_50, testing::binomial_bounds(pairs, 124.0 / 252, 1e-3)));
}

// Two procedures with one mean but other spreads are not one
// distribution, and the test sees the difference (notes/formats.md): a
// spread twice the other's raises the rate several times, six times
// (variance ratio 36) calls most pairs inconsistent.
TEST(RunSetTest, SetsOfTwoSpreadsWithOneMeanAreOftenCalledInconsistent) {
  const int pairs = 600;
  const Rates twice = rates_over(pairs, 2, 0.1, 0.2), six = rates_over(pairs, 3, 0.1, 0.6);
  std::printf("spreads 0.1 and 0.2, %d pairs of 5 + 5: p < 0.01 in %d, p < 0.1 in %d, p < 0.5 in %d\n", pairs,
              twice.alarms, twice.below_10, twice.below_50);
  std::printf("spreads 0.1 and 0.6: p < 0.01 in %d, p < 0.1 in %d, p < 0.5 in %d\n", six.alarms, six.below_10,
              six.below_50);
  EXPECT_GT(twice.alarms, testing::binomial_bounds(pairs, 2.0 / 252, 1e-3).high);
  EXPECT_GT(six.alarms, pairs / 2);
}

}  // namespace
}  // namespace ps
