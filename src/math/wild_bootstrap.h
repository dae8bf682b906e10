// p-values of self-normalized sums T = sum_p x_p / sqrt(sum_p x_p^2) of
// independent terms that have mean 0 under the hypothesis tested, by the
// wild bootstrap (Wu 1986; Liu 1988; Mammen 1993): each draw multiplies every
// term by an independent weight w_p with E w = 0, E w^2 = 1, E w^3 = 1
// (Mammen's two points: -(sqrt 5 - 1)/2 with probability (sqrt 5 + 1)/(2 sqrt 5),
// else (sqrt 5 + 1)/2), which keeps the terms' spread and skewness but
// makes their mean 0, and recomputes T. The share of draws at least as
// extreme as the observed T, (hits + 1) / (draws + 1), is the p-value:
// right for skewed, non-identical terms where the normal approximation of
// T is not (a sum of squared differences is skewed, so its normal p-values
// come out too large). Draws come from a fixed generator: the same terms
// always get the same p-values.
#pragma once

#include <cstdint>
#include <vector>

namespace ps {

inline constexpr int kBootstrapDraws = 4000;

enum class BootstrapWeights {
  mammen,      // the two points above: keeps skewness
  rademacher,  // -1 or +1 with probability 1/2: for terms symmetric about 0
               // this is the exact sign-flip randomization test
};

struct SelfNormalizedSum {
  std::vector<double> terms;
  bool two_sided = false;  // extreme: |T*| >= |T|; else T* >= T
};

// T of the terms (0 when all are 0).
double self_normalized_sum(const std::vector<double>& terms);

// The p-value of `sum` over `draws` draws of `weights`.
double wild_bootstrap_p_value(const SelfNormalizedSum& sum, int draws = kBootstrapDraws,
                              BootstrapWeights weights = BootstrapWeights::mammen);

}  // namespace ps
