// The wild bootstrap of self-normalized sums (math/wild_bootstrap.h): a
// sign-flip p-value known exactly, calibration on skewed mean-zero terms
// (where the normal approximation is not), power on shifted ones.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "binomial_bounds.h"
#include "math/rng.h"
#include "math/wild_bootstrap.h"

namespace ps {
namespace {

TEST(WildBootstrap, SelfNormalizedSumByHand) {
  EXPECT_DOUBLE_EQ(self_normalized_sum({1, 2, -1}), 2 / std::sqrt(6.0));
  EXPECT_EQ(self_normalized_sum({0, 0}), 0.0);
  EXPECT_EQ(self_normalized_sum({}), 0.0);
}

// Terms 1, 2, 3: of the 8 sign patterns only +++ and --- reach |sum| = 6,
// so the exact sign-flip p-value is 2/8. 100000 draws estimate it with a
// standard error of sqrt(0.25 * 0.75 / 100000) = 0.0014; 0.006 is 4 of them.
TEST(WildBootstrap, RademacherWeightsGiveTheSignFlipPValue) {
  EXPECT_NEAR(wild_bootstrap_p_value({{1, 2, 3}, true}, 100000, BootstrapWeights::rademacher), 0.25, 0.006);
  // One-sided: only +++ reaches it, 1/8.
  EXPECT_NEAR(wild_bootstrap_p_value({{1, 2, 3}, false}, 100000, BootstrapWeights::rademacher), 0.125, 0.005);
}

// Skewed terms with mean 0 (exponential minus 1, like squared differences
// minus their expectation): over 2000 independent data sets of 20 terms the
// one-sided p-values fall below 0.1 and 0.5 as often as the binomial allows.
// Sign flips, blind to the skew, give p < 0.1 in about 7 % of the sets.
TEST(WildBootstrap, PValuesOfSkewedMeanZeroTermsAreUniform) {
  const int sets = 2000;
  int below_10 = 0, below_50 = 0;
  Rng rng(3, 0);
  for (int k = 0; k < sets; ++k) {
    std::vector<double> terms;
    for (int i = 0; i < 20; ++i) terms.push_back(-std::log(1 - rng.uniform_double()) - 1);
    const double p = wild_bootstrap_p_value({terms, false}, 1000);
    below_10 += p < 0.1;
    below_50 += p < 0.5;
  }
  std::printf("skewed terms: p < 0.1 in %d, p < 0.5 in %d of %d sets\n", below_10, below_50, sets);
  EXPECT_TRUE(testing::within(below_10, testing::binomial_bounds(sets, 0.1, 1e-3)));
  EXPECT_TRUE(testing::within(below_50, testing::binomial_bounds(sets, 0.5, 1e-3)));
}

TEST(WildBootstrap, ShiftedTermsGetSmallPValues) {
  std::vector<double> shifted, centred;
  Rng rng(4, 0);
  for (int i = 0; i < 400; ++i) {
    const double x = -std::log(1 - rng.uniform_double());
    shifted.push_back(x - 0.7);  // mean 0.3
    centred.push_back(x - 1);
  }
  const double p = wild_bootstrap_p_value({shifted, false});
  EXPECT_LT(p, 1e-3);
  EXPECT_GT(wild_bootstrap_p_value({centred, true}), 1e-3);
  // The same input gives the same p-value (a fixed generator).
  EXPECT_EQ(wild_bootstrap_p_value({shifted, false}), p);
}

TEST(WildBootstrap, NoDrawIsAnError) {
  EXPECT_THROW(wild_bootstrap_p_value({{1, 2}, false}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace ps
