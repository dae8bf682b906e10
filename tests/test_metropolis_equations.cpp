// The Metropolis formulas of the seed paper (Eq. (11), Eq. (12), the
// mutation offset and the adaptation rule) against hand-computed values
// and their degenerate cases, and the Eq. (11) estimator's two modes.
#include "paper/metropolis_equations.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "math/real.h"
#include "math/rng.h"
#include "metropolis/normalization.h"

namespace ps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Eq. (12)

TEST(MetropolisEquations, Eq12HandValues) {
  EXPECT_DOUBLE_EQ(acceptance_probability(4, 1), 0.25);
  EXPECT_DOUBLE_EQ(acceptance_probability(0.8, 0.6), 0.75);
  EXPECT_EQ(acceptance_probability(1, 1), 1.0);
  EXPECT_EQ(acceptance_probability(1, 3), 1.0);  // uphill: always
  EXPECT_EQ(acceptance_probability(1e-300, 1e300), 1.0);
}

TEST(MetropolisEquations, Eq12InvisibleProposalIsRefused) {
  EXPECT_EQ(acceptance_probability(2.5, 0), 0.0);
  EXPECT_EQ(acceptance_probability(0, 0), 0.0);  // a re-evaluated invisible state stays put
}

TEST(MetropolisEquations, Eq12ReevaluatedInvisibleStateTakesAnyVisibleProposal) {
  EXPECT_EQ(acceptance_probability(0, 1e-12), 1.0);
  EXPECT_EQ(acceptance_probability(0, 7), 1.0);
}

TEST(MetropolisEquations, Eq12RejectsNegativeNaNAndInfinite) {
  for (double bad : {-1.0, -1e-300, kNaN, kInf}) {
    EXPECT_THROW(acceptance_probability(bad, 1), std::invalid_argument);
    EXPECT_THROW(acceptance_probability(1, bad), std::invalid_argument);
  }
}

// Eq. (11)

TEST(MetropolisEquations, Eq11IsTheMeanOverAllUniformPaths) {
  EXPECT_DOUBLE_EQ(normalization_factor(3.0, 4), 0.75);
  EXPECT_EQ(normalization_factor(0, 5), 0.0);
}

TEST(MetropolisEquations, Eq11NoSampleGivesZero) {
  EXPECT_EQ(normalization_factor(0, 0), 0.0);
}

TEST(MetropolisEquations, Eq11RejectsNegativeOrNonFiniteSum) {
  for (double bad : {-0.5, kNaN, kInf})
    EXPECT_THROW(normalization_factor(bad, 3), std::invalid_argument);
}

TEST(Normalization, HandMeanWithInvisiblePathsCountingZero) {
  NormalizationEstimate f = NormalizationEstimate::running();
  // M * U of six uniform paths, three of them invisible (U = 0).
  for (double mu : {0.5, 0.0, 0.9, 0.0, 0.0, 0.4}) f.add_uniform_path(mu);
  EXPECT_EQ(f.samples(), 6u);
  EXPECT_DOUBLE_EQ(f.sum(), 1.8);
  ASSERT_TRUE(f.available());
  EXPECT_DOUBLE_EQ(f.value(), 0.3);  // 1.8 / 6, not 1.8 / 3
}

TEST(Normalization, FrozenAtTheTenthIterationEndVersusRunning) {
  NormalizationEstimate frozen = NormalizationEstimate::frozen_after();
  NormalizationEstimate running = NormalizationEstimate::running();
  // Iteration k (1-based) adds two paths: M U = 1 (visible) and 0 (invisible).
  for (int k = 1; k <= 10; ++k) {
    for (NormalizationEstimate* f : {&frozen, &running}) {
      f->add_uniform_path(1.0);
      f->add_uniform_path(0.0);
    }
    EXPECT_FALSE(frozen.frozen()) << "frozen before the end of iteration " << k;
    frozen.end_iteration();
    running.end_iteration();
  }
  EXPECT_TRUE(frozen.frozen());
  EXPECT_EQ(frozen.iterations_ended(), 10);
  EXPECT_DOUBLE_EQ(frozen.value(), 0.5);
  EXPECT_DOUBLE_EQ(running.value(), 0.5);
  // Iterations 11 and 12 see only visible paths of M U = 2.
  for (int k = 11; k <= 12; ++k) {
    for (NormalizationEstimate* f : {&frozen, &running})
      for (int j = 0; j < 5; ++j) f->add_uniform_path(2.0);
    frozen.end_iteration();
    running.end_iteration();
  }
  EXPECT_DOUBLE_EQ(frozen.value(), 0.5);
  EXPECT_EQ(frozen.samples(), 20u);
  EXPECT_DOUBLE_EQ(running.value(), (10.0 + 20.0) / 30.0);
  EXPECT_FALSE(running.frozen());
  EXPECT_EQ(running.mode(), NormalizationMode::running);
  EXPECT_EQ(frozen.mode(), NormalizationMode::frozen);
}

TEST(Normalization, ZeroIsNotYetAvailable) {
  NormalizationEstimate f = NormalizationEstimate::running();
  EXPECT_FALSE(f.available());
  EXPECT_THROW(f.value(), std::logic_error);  // no sample at all
  f.add_uniform_path(0);
  f.add_uniform_path(0);
  EXPECT_FALSE(f.available());
  EXPECT_THROW(f.value(), std::logic_error);  // samples, none visible
  f.add_uniform_path(0.3);
  EXPECT_TRUE(f.available());
  EXPECT_DOUBLE_EQ(f.value(), 0.1);
}

TEST(Normalization, FrozenWaitsForTheFirstVisiblePath) {
  NormalizationEstimate f = NormalizationEstimate::frozen_after(3);
  for (int k = 1; k <= 5; ++k) {
    f.add_uniform_path(0);
    f.end_iteration();
  }
  EXPECT_FALSE(f.frozen());  // f = 0 after 5 > 3 iterations: keep gathering
  EXPECT_FALSE(f.available());
  f.add_uniform_path(0.6);
  f.end_iteration();
  EXPECT_TRUE(f.frozen());
  EXPECT_DOUBLE_EQ(f.value(), 0.1);  // 0.6 over the 6 paths
  f.add_uniform_path(5);
  EXPECT_DOUBLE_EQ(f.value(), 0.1);
}

TEST(Normalization, ParameterErrors) {
  EXPECT_THROW(NormalizationEstimate::frozen_after(0), std::invalid_argument);
  EXPECT_THROW(NormalizationEstimate::frozen_after(-2), std::invalid_argument);
  NormalizationEstimate f = NormalizationEstimate::running();
  for (double bad : {-1.0, kNaN, kInf}) EXPECT_THROW(f.add_uniform_path(bad), std::invalid_argument);
  EXPECT_EQ(f.samples(), 0u);
}

// The mutation kernel's offset xi^(1/d + 1)

TEST(MetropolisEquations, MutationOffsetHandValues) {
  EXPECT_DOUBLE_EQ(mutation_offset(0.25, 1), 0.0625);     // xi^2
  EXPECT_DOUBLE_EQ(mutation_offset(0.5, 0.5), 0.125);     // xi^3
  EXPECT_DOUBLE_EQ(mutation_offset(0.5, 0.25), 0.03125);  // xi^5
  EXPECT_NEAR(mutation_offset(0.5, 1e3), std::pow(0.5, 1.001), 1e-15);
  EXPECT_EQ(mutation_offset(0, 1), 0.0);
}

TEST(MetropolisEquations, MutationOffsetStaysBelowOneAndFiniteAtTheClampEnds) {
  double below_one = std::nextafter(1.0, 0.0);
  for (double d : {kMinMutationSize, kMaxMutationSize}) {
    for (double xi : {0.0, 1e-300, 0.5, below_one}) {
      double s = mutation_offset(xi, d);
      EXPECT_TRUE(s >= 0 && s < 1) << "xi " << xi << " d " << d << " s " << s;
    }
  }
  EXPECT_EQ(mutation_offset(0.5, kMinMutationSize), 0.0);  // 0.5^10001 underflows to 0
}

TEST(MetropolisEquations, MutationOffsetRejectsBadArguments) {
  EXPECT_THROW(mutation_offset(1.0, 1), std::invalid_argument);
  EXPECT_THROW(mutation_offset(-0.1, 1), std::invalid_argument);
  EXPECT_THROW(mutation_offset(kNaN, 1), std::invalid_argument);
  for (double d : {0.0, -1.0, kNaN, kInf}) EXPECT_THROW(mutation_offset(0.5, d), std::invalid_argument);
}

// The chain's float form of the offset: xi^(1/d + 1) with the exponent
// rounded to float and powf. The exponent's rounding (relative 2^-24) moves
// ln s by |ln s| 2^-24, powf adds about an ulp: within s (|ln s| 2^-23 +
// 2^-21) of the double formula wherever s is a normal float, and below
// 1e-30 where the formula is (so a float coordinate cannot tell).
TEST(MetropolisEquations, MutationOffsetInFloatFollowsTheFormula) {
  Rng rng(12);
  for (double d : {kMinMutationSize, 0.01, 0.118, 1.0, 10.0, kMaxMutationSize}) {
    const float exponent = mutation_exponent_in_float(d);
    EXPECT_EQ(exponent, float(1.0 / d + 1.0));
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
      const float xi = i < 2 ? float(i) * next_down(Real(1)) : rng.uniform();
      const double s = mutation_offset_in_float(xi, exponent), exact = mutation_offset(double(xi), d);
      ASSERT_TRUE(s >= 0 && s < 1) << "xi " << xi << " d " << d;
      if (exact < 1e-30) {
        ASSERT_LT(s, 1e-30) << "xi " << xi << " d " << d;
        continue;
      }
      const double bound = exact * (std::abs(std::log(exact)) * 0x1p-23 + 0x1p-21);
      worst = std::max(worst, std::abs(s - exact) / bound);
      ASSERT_LE(std::abs(s - exact), bound) << "xi " << xi << " d " << d << " s " << s << " exact " << exact;
    }
    std::printf("[mutation offset in float] d %g: largest error %.2f of the bound\n", d, worst);
  }
  EXPECT_EQ(mutation_offset_in_float(0.0f, mutation_exponent_in_float(1.0)), 0.0f);
  EXPECT_EQ(mutation_offset_in_float(0.5f, mutation_exponent_in_float(1.0)), 0.25f);
  for (double d : {0.0, -1.0, kNaN, kInf}) EXPECT_THROW(mutation_exponent_in_float(d), std::invalid_argument);
}

// The adaptation d <- d + (A - 0.234) / m

TEST(MetropolisEquations, AdaptationHandValues) {
  EXPECT_DOUBLE_EQ(adapted_mutation_size(1, 1, 1), 1.766);
  EXPECT_DOUBLE_EQ(adapted_mutation_size(1, 0, 1), 0.766);
  EXPECT_DOUBLE_EQ(adapted_mutation_size(2, 1, 4), 2.0 + (0.25 - 0.234) / 4);
  EXPECT_DOUBLE_EQ(adapted_mutation_size(0.5, 3, 10), 0.5 + (0.3 - 0.234) / 10);
}

TEST(MetropolisEquations, AdaptationClampsToItsRange) {
  EXPECT_EQ(adapted_mutation_size(kMinMutationSize, 0, 1), kMinMutationSize);
  EXPECT_EQ(adapted_mutation_size(0.2, 0, 1), kMinMutationSize);  // 0.2 - 0.234 < 0
  EXPECT_EQ(adapted_mutation_size(999.9, 1, 1), kMaxMutationSize);
  EXPECT_EQ(adapted_mutation_size(kMaxMutationSize, 7, 7), kMaxMutationSize);
}

TEST(MetropolisEquations, AdaptationRejectsBadCounts) {
  EXPECT_THROW(adapted_mutation_size(1, 0, 0), std::invalid_argument);
  EXPECT_THROW(adapted_mutation_size(1, 3, 2), std::invalid_argument);
  for (double d : {0.0, -1.0, kNaN, kInf})
    EXPECT_THROW(adapted_mutation_size(d, 1, 2), std::invalid_argument);
}

TEST(MetropolisEquations, Eq5ChainPathWeightIsOneOrOneOverM) {
  EXPECT_DOUBLE_EQ(chain_path_weight(1.0, true), 1.0);    // RAPT: V = 1
  EXPECT_DOUBLE_EQ(chain_path_weight(0.25, false), 4.0);  // ours: 1 / M
  EXPECT_THROW(chain_path_weight(0.0, false), std::invalid_argument);
  EXPECT_THROW(chain_path_weight(std::nan(""), true), std::invalid_argument);
}

}  // namespace
}  // namespace ps
