// Acceptance bounds for a count of rare events: how many of n independent
// trials, each a success with probability p, may succeed before a test
// calls the rate wrong. Computed from the binomial distribution itself.
#pragma once

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace ps::testing {

struct BinomialBounds {
  int low = 0, high = 0;  // accept low <= count <= high
};

// P(X = k) for X ~ Binomial(n, p), through lgamma.
inline double binomial_pmf(int n, double p, int k) {
  const double log_choose = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
  return std::exp(log_choose + k * std::log(p) + (n - k) * std::log1p(-p));
}

// The widest counts with P(X < low) <= tail and P(X > high) <= tail: a
// correct rate fails the test with probability at most 2 tail.
inline BinomialBounds binomial_bounds(int n, double p, double tail) {
  BinomialBounds b{0, n};
  double below = 0;
  for (int k = 0; k <= n; ++k) {
    below += binomial_pmf(n, p, k);  // P(X <= k)
    if (below > tail) break;
    b.low = k + 1;
  }
  double above = 0;
  for (int k = n; k >= 0; --k) {
    above += binomial_pmf(n, p, k);  // P(X >= k)
    if (above > tail) break;
    b.high = k - 1;
  }
  return b;
}

// EXPECT_TRUE(within(count, bounds)) says which bound a failing count crossed.
inline ::testing::AssertionResult within(int count, const BinomialBounds& b) {
  if (count >= b.low && count <= b.high) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << count << " lies outside [" << b.low << ", " << b.high << "]";
}

}  // namespace ps::testing
