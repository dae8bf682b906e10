// The tail probabilities against closed forms (Student's t with 1, 2 and 3
// degrees of freedom), table quantiles of the normal and Student's t, and
// erfc's continued fraction past its underflow: each computed here
// independently.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "math/tail_probabilities.h"

namespace ps {
namespace {

// Student's t(nu) two-sided tails from the closed forms of its CDF.
double t1_tail(double t) { return 1 - 2 / M_PI * std::atan(t); }
double t2_tail(double t) { return 1 - t / std::sqrt(2 + t * t); }
double t3_tail(double t) {
  const double u = t / std::sqrt(3.0);
  return 1 - 2 / M_PI * (u / (1 + u * u) + std::atan(u));
}

// log erfc(x) from Laplace's continued fraction
// erfc(x) = exp(-x^2)/sqrt(pi) * 1/(x + (1/2)/(x + 1/(x + (3/2)/(x + 2/(x + ...))))),
// evaluated from the tail, 200 levels (converged for x >= 5).
double log_erfc_continued_fraction(double x) {
  long double f = x;
  for (int n = 200; n >= 1; --n) f = x + (n / 2.0L) / f;
  return double(-(long double)x * x - 0.5L * std::log((long double)M_PI) - std::log(f));
}

TEST(TailProbabilities, NormalTailMatchesErfcAndItsContinuedFraction) {
  for (double z : {0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0})
    EXPECT_NEAR(log_normal_two_sided_tail(z), std::log(std::erfc(z / std::sqrt(2.0))), 1e-12) << z;
  EXPECT_EQ(log_normal_two_sided_tail(-2.0), log_normal_two_sided_tail(2.0));
  // Past erfc's underflow (z > 37.5) and on both sides of the switch at x = 26.
  for (double z : {20.0, 36.0, 36.7, 36.8, 40.0, 100.0, 1e4}) {
    const double want = log_erfc_continued_fraction(z / std::sqrt(2.0));
    EXPECT_NEAR(log_normal_two_sided_tail(z), want, 1e-10 * std::abs(want)) << z;
  }
}

TEST(TailProbabilities, NormalScoresOfTableQuantiles) {
  EXPECT_NEAR(normal_score_of_log_tail(std::log(0.05)), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_score_of_log_tail(std::log(0.01)), 2.5758293035489004, 1e-12);
  EXPECT_NEAR(normal_score_of_log_tail(std::log(0.001)), 3.2905267314919255, 1e-12);
  EXPECT_EQ(normal_score_of_log_tail(0.0), 0.0);
  EXPECT_EQ(normal_score_of_log_tail(0.5), 0.0);  // p > 1 clamps
  // The score inverts the tail, far out too.
  for (double log_p : {-1e-9, -0.3, -3.0, -40.0, -700.0, -800.0, -1e5}) {
    const double z = normal_score_of_log_tail(log_p);
    EXPECT_NEAR(log_normal_two_sided_tail(z), log_p, 1e-9 * std::abs(log_p) + 1e-15) << log_p;
  }
  EXPECT_THROW(normal_score_of_log_tail(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(TailProbabilities, StudentTMatchesClosedForms) {
  for (double t : {0.1, 0.5, 1.0, 2.0, 3.0, 10.0, 100.0}) {
    EXPECT_NEAR(log_student_t_two_sided_tail(t, 1), std::log(t1_tail(t)), 1e-9) << t;
    EXPECT_NEAR(log_student_t_two_sided_tail(-t, 2), std::log(t2_tail(t)), 1e-9) << t;
    EXPECT_NEAR(log_student_t_two_sided_tail(t, 3), std::log(t3_tail(t)), 1e-9) << t;
  }
  EXPECT_EQ(log_student_t_two_sided_tail(0, 5), 0.0);
  // Far tails, where 1 - F cancels: t(1) ~ 2 / (pi t), t(2) ~ 1 / t^2.
  EXPECT_NEAR(log_student_t_two_sided_tail(1e7, 1), std::log(2 / (M_PI * 1e7)), 1e-9);
  EXPECT_NEAR(log_student_t_two_sided_tail(1e7, 2), std::log(1 / 1e14), 1e-9);
  // Table: t(15) two-sided 5 % at 2.131449545559323.
  EXPECT_NEAR(std::exp(log_student_t_two_sided_tail(2.131449545559323, 15)), 0.05, 1e-12);
  // Large nu tends to the normal; real nu lies between its neighbours.
  EXPECT_NEAR(log_student_t_two_sided_tail(2.5, 1e6), log_normal_two_sided_tail(2.5), 1e-4);
  EXPECT_EQ(log_student_t_two_sided_tail(2.5, std::numeric_limits<double>::infinity()), log_normal_two_sided_tail(2.5));
  const double between = log_student_t_two_sided_tail(2.0, 2.5);
  EXPECT_LT(between, std::log(t2_tail(2.0)));
  EXPECT_GT(between, std::log(t3_tail(2.0)));
  EXPECT_THROW(log_student_t_two_sided_tail(1, 0), std::invalid_argument);
  EXPECT_THROW(log_student_t_two_sided_tail(1, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
}  // namespace ps
