// The map equations (6)-(10), the eye path throughput estimate of (7) and
// the steps between them against hand-computed values, their degenerate
// cases and their parameter errors.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "paper/importance_equations.h"

namespace ps {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- Eqs. (6), (7): hit point importance ----

TEST(ImportanceEquations, Eq6ImportanceIsRec709LuminanceOfThroughput) {
  EXPECT_DOUBLE_EQ(hit_point_importance(Rgb(1, 0, 0)), 0.2126);
  EXPECT_DOUBLE_EQ(hit_point_importance(Rgb(0, 1, 0)), 0.7152);
  EXPECT_DOUBLE_EQ(hit_point_importance(Rgb(0, 0, 1)), 0.0722);
  // 0.2126 * 0.5 + 0.7152 * 0.25 + 0.0722 * 2 = 0.1063 + 0.1788 + 0.1444
  EXPECT_DOUBLE_EQ(hit_point_importance(Rgb(0.5, 0.25, 2)), 0.4295);
  EXPECT_EQ(hit_point_importance(Rgb(0)), 0.0);
}

TEST(ImportanceEquations, Eq6ScalesWithEmittedImportance) {
  EXPECT_DOUBLE_EQ(hit_point_importance(Rgb(0, 1, 0), 2.0), 2 * 0.7152);
  EXPECT_EQ(hit_point_importance(Rgb(0.3, 0.6, 0.9), 0.0), 0.0);
}

TEST(ImportanceEquations, Eq6RejectsNegativeOrNonFiniteInputs) {
  EXPECT_THROW(hit_point_importance(Rgb(1), -1), std::invalid_argument);
  EXPECT_THROW(hit_point_importance(Rgb(1), kNan), std::invalid_argument);
  EXPECT_THROW(hit_point_importance(Rgb(1), kInf), std::invalid_argument);
  EXPECT_THROW(hit_point_importance(Rgb(-0.1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(hit_point_importance(Rgb(1, kNan, 1)), std::invalid_argument);
  EXPECT_THROW(hit_point_importance(Rgb(1, 1, kInf)), std::invalid_argument);
}

// ---- Eq. (7): the eye path's throughput T, as the eye pass estimates it ----

void expect_rgb_eq(const Rgb& got, const Rgb& want) {
  EXPECT_EQ(got.r, want.r);
  EXPECT_EQ(got.g, want.g);
  EXPECT_EQ(got.b, want.b);
}

// T = 1 times each bounce's f_r |cos| / pdf, per channel: a mirror of
// reflectance (0.5, 0.75, 1), then a glass transmission weight 0.25.
TEST(ImportanceEquations, Eq7ThroughputIsTheProductOfTheBounceWeights) {
  Rgb T = eye_path_throughput_scattered(Rgb(1), Rgb(0.5, 0.75, 1));
  expect_rgb_eq(T, Rgb(0.5, 0.75, 1));
  T = eye_path_throughput_scattered(T, Rgb(0.25));
  expect_rgb_eq(T, Rgb(0.125, 0.1875, 0.25));
  // A channel the surface absorbs stays 0 whatever follows.
  expect_rgb_eq(eye_path_throughput_scattered(Rgb(0, 1, 1), Rgb(8)), Rgb(0, 8, 8));
}

// Surviving a roulette of probability q divides T by q, so the expected
// throughput q * T / q + (1 - q) * 0 stays T; q = 1 leaves T as it is.
TEST(ImportanceEquations, Eq7RouletteSurvivorCarriesThroughputOverQ) {
  expect_rgb_eq(eye_path_throughput_survived(Rgb(0.125, 0.25, 0.5), 0.5), Rgb(0.25, 0.5, 1));
  expect_rgb_eq(eye_path_throughput_survived(Rgb(0.3, 0.6, 0.9), 1.0), Rgb(0.3, 0.6, 0.9));
  const double q = 0.25;
  const Rgb T(0.75, 1.5, 3);
  expect_rgb_eq(eye_path_throughput_survived(T, q) * q, T);
  // q just above 0: a path kept with a tiny probability carries a huge T.
  EXPECT_EQ(eye_path_throughput_survived(Rgb(1), 1.0 / 1024).r, 1024);
}

TEST(ImportanceEquations, Eq7RejectsBadProbabilitiesAndThroughputs) {
  for (double q : {0.0, -0.5, 1.5, kNan, kInf})
    EXPECT_THROW(eye_path_throughput_survived(Rgb(1), q), std::invalid_argument) << q;
  EXPECT_THROW(eye_path_throughput_survived(Rgb(-1, 1, 1), 0.5), std::invalid_argument);
  EXPECT_THROW(eye_path_throughput_scattered(Rgb(1), Rgb(1, -0.5, 1)), std::invalid_argument);
  EXPECT_THROW(eye_path_throughput_scattered(Rgb(1), Rgb(1, 1, kNan)), std::invalid_argument);
  EXPECT_THROW(eye_path_throughput_scattered(Rgb(kInf, 1, 1), Rgb(1)), std::invalid_argument);
}

// ---- Eq. (8): importance density ----

TEST(ImportanceEquations, Eq8DividesByDiscArea) {
  EXPECT_DOUBLE_EQ(importance_density(3.0, 1.0), 3.0 / kPi);
  EXPECT_DOUBLE_EQ(importance_density(2.0, 0.5), 8.0 / kPi);  // 2 / (pi / 4)
  EXPECT_DOUBLE_EQ(importance_density(1.0, 2.0), 0.25 / kPi);
  EXPECT_EQ(importance_density(0.0, 1.0), 0.0);
}

TEST(ImportanceEquations, Eq8ZeroOrNonFiniteRadiusIsAParameterError) {
  EXPECT_THROW(importance_density(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(importance_density(1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(importance_density(1.0, kNan), std::invalid_argument);
  EXPECT_THROW(importance_density(1.0, kInf), std::invalid_argument);
}

// ---- The clamp after Eq. (8) ----

TEST(ImportanceEquations, ClampNormalizesThenClampsToBounds) {
  // Range [2, 6]: v = 4 is halfway, 3 a quarter of the way.
  EXPECT_DOUBLE_EQ(clamped_normalized_importance(4, 2, 6, 0.10, 0.85), 0.5);
  EXPECT_DOUBLE_EQ(clamped_normalized_importance(3, 2, 6, 0.10, 0.85), 0.25);
  // The ends and values within 10 % / 15 % of them land on the bounds.
  EXPECT_EQ(clamped_normalized_importance(2, 2, 6, 0.10, 0.85), 0.10);
  EXPECT_EQ(clamped_normalized_importance(2.2, 2, 6, 0.10, 0.85), 0.10);  // 0.05
  EXPECT_EQ(clamped_normalized_importance(6, 2, 6, 0.10, 0.85), 0.85);
  EXPECT_EQ(clamped_normalized_importance(5.6, 2, 6, 0.10, 0.85), 0.85);  // 0.9
  EXPECT_DOUBLE_EQ(clamped_normalized_importance(2.6, 2, 6, 0.10, 0.85), 0.15);
  // Other bounds.
  EXPECT_DOUBLE_EQ(clamped_normalized_importance(3, 2, 6, 0.0, 1.0), 0.25);
  EXPECT_EQ(clamped_normalized_importance(3, 2, 6, 0.3, 1.0), 0.3);
}

TEST(ImportanceEquations, ClampOfConstantMapIsUpperBound) {
  EXPECT_EQ(clamped_normalized_importance(5, 5, 5, 0.10, 0.85), 0.85);
  EXPECT_EQ(clamped_normalized_importance(0, 0, 0, 0.2, 0.7), 0.7);
}

TEST(ImportanceEquations, ClampParameterErrors) {
  EXPECT_THROW(clamped_normalized_importance(3, 2, 6, 0.9, 0.8), std::invalid_argument);
  EXPECT_THROW(clamped_normalized_importance(3, 2, 6, -0.1, 0.8), std::invalid_argument);
  EXPECT_THROW(clamped_normalized_importance(3, 2, 6, 0.1, 1.1), std::invalid_argument);
  EXPECT_THROW(clamped_normalized_importance(3, 2, 6, kNan, 0.8), std::invalid_argument);
  EXPECT_THROW(clamped_normalized_importance(7, 2, 6, 0.1, 0.8), std::invalid_argument);
  EXPECT_THROW(clamped_normalized_importance(1, 2, 6, 0.1, 0.8), std::invalid_argument);
  EXPECT_THROW(clamped_normalized_importance(kNan, 2, 6, 0.1, 0.8), std::invalid_argument);
  EXPECT_NO_THROW(check_clamp_bounds(0.5, 0.5));
  EXPECT_THROW(check_clamp_bounds(0.6, 0.5), std::invalid_argument);
}

// ---- Photon density and its power law (Section 3.2) ----

TEST(ImportanceEquations, PhotonDensityIsCountOverDiscArea) {
  EXPECT_DOUBLE_EQ(photon_density(10, 2), 10 / (4 * kPi));
  EXPECT_DOUBLE_EQ(photon_density(7, 0.5), 28 / kPi);
  EXPECT_EQ(photon_density(0, 1), 0.0);
  EXPECT_THROW(photon_density(1, 0), std::invalid_argument);
  EXPECT_THROW(photon_density(1, -1), std::invalid_argument);
  EXPECT_THROW(photon_density(-1, 1), std::invalid_argument);
  EXPECT_THROW(photon_density(kNan, 1), std::invalid_argument);
  EXPECT_THROW(photon_density(1, kInf), std::invalid_argument);
}

TEST(ImportanceEquations, PowerLawOfNormalizedDensity) {
  // 0.5^0.7 = exp(0.7 ln 0.5) = 0.615572...
  EXPECT_NEAR(transformed_density(2, 4, 0.7), 0.6155722066724582, 1e-15);
  // 0.1^0.7 = 0.199526...
  EXPECT_NEAR(transformed_density(1, 10, 0.7), 0.19952623149688797, 1e-15);
  EXPECT_EQ(transformed_density(4, 4, 0.7), 1.0);
  EXPECT_EQ(transformed_density(0, 4, 0.7), 0.0);
  EXPECT_DOUBLE_EQ(transformed_density(1, 4, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(transformed_density(1, 4, 0.5), 0.5);
}

TEST(ImportanceEquations, PowerLawWithZeroMaximumGivesZero) {
  EXPECT_EQ(transformed_density(0, 0, 0.7), 0.0);
}

TEST(ImportanceEquations, PowerLawParameterErrors) {
  EXPECT_THROW(transformed_density(1, 4, 0), std::invalid_argument);
  EXPECT_THROW(transformed_density(1, 4, -0.7), std::invalid_argument);
  EXPECT_THROW(transformed_density(1, 4, kNan), std::invalid_argument);
  EXPECT_THROW(transformed_density(1, 4, kInf), std::invalid_argument);
  EXPECT_THROW(transformed_density(5, 4, 0.7), std::invalid_argument);
  EXPECT_THROW(transformed_density(-1, 4, 0.7), std::invalid_argument);
  EXPECT_THROW(transformed_density(kNan, 4, 0.7), std::invalid_argument);
  EXPECT_THROW(transformed_density(1, kInf, 0.7), std::invalid_argument);
}

// ---- Eq. (9): scale value ----

TEST(ImportanceEquations, Eq9DenseRegionsAreNotMagnified) {
  EXPECT_EQ(scale_value(1.5, 0.3, 4), 1.0);
  EXPECT_EQ(scale_value(1e9, 0.3, 4), 1.0);
  EXPECT_EQ(scale_value(std::nextafter(1.0, 2.0), 0.3, 4), 1.0);
  // r = 1 is in the middle branch, where exp(1 - 1) = 1: s is continuous at 1.
  EXPECT_EQ(scale_value(1.0, 0.3, 4), 1.0);
}

TEST(ImportanceEquations, Eq9MiddleBranch) {
  EXPECT_NEAR(scale_value(0.5, 0.3, 4), 1.6487212707001282, 1e-15);  // exp(0.5)
  EXPECT_NEAR(scale_value(0.9, 0.3, 4), 1.1051709180756477, 1e-15);  // exp(0.1)
}

TEST(ImportanceEquations, Eq9JumpsAtDelta) {
  // Just above delta: exp(0.7) = 2.0138; at delta: 1 + 4 exp(0.7) = 9.0550.
  EXPECT_NEAR(scale_value(std::nextafter(0.3, 1.0), 0.3, 4), 2.0137527074704766, 1e-14);
  EXPECT_NEAR(scale_value(0.3, 0.3, 4), 9.0550108298819063, 1e-14);
  EXPECT_NEAR(scale_value(std::nextafter(0.3, 0.0), 0.3, 4), 9.0550108298819063, 1e-14);
}

TEST(ImportanceEquations, Eq9SparseBranch) {
  EXPECT_NEAR(scale_value(0.0, 0.3, 4), 1 + 4 * std::exp(1.0), 1e-14);  // 11.873
  EXPECT_NEAR(scale_value(0.0, 0.3, 4), 11.873127313836182, 1e-13);
  EXPECT_NEAR(scale_value(0.1, 0.3, 2), 1 + 2 * 2.45960311115695, 1e-13);  // 1 + 2 exp(0.9)
  // k = 0 makes the sparse branch 1.
  EXPECT_EQ(scale_value(0.1, 0.3, 0), 1.0);
  // delta = 1: r = 1 is already sparse.
  EXPECT_DOUBLE_EQ(scale_value(1.0, 1.0, 4), 5.0);
}

TEST(ImportanceEquations, Eq9ParameterErrors) {
  EXPECT_THROW(scale_value(0.5, 0.0, 4), std::invalid_argument);
  EXPECT_THROW(scale_value(0.5, -0.3, 4), std::invalid_argument);
  EXPECT_THROW(scale_value(0.5, 1.0001, 4), std::invalid_argument);
  EXPECT_THROW(scale_value(0.5, kNan, 4), std::invalid_argument);
  EXPECT_THROW(scale_value(0.5, 0.3, -1), std::invalid_argument);
  EXPECT_THROW(scale_value(0.5, 0.3, kNan), std::invalid_argument);
  EXPECT_THROW(scale_value(0.5, 0.3, kInf), std::invalid_argument);
  EXPECT_THROW(scale_value(-0.1, 0.3, 4), std::invalid_argument);
  EXPECT_THROW(scale_value(kNan, 0.3, 4), std::invalid_argument);
  EXPECT_THROW(scale_value(kInf, 0.3, 4), std::invalid_argument);
}

TEST(ImportanceEquations, Eq9RatioOfDensities) {
  EXPECT_DOUBLE_EQ(density_ratio(0.3, 0.6), 0.5);
  EXPECT_EQ(density_ratio(0, 0.6), 0.0);
  EXPECT_THROW(density_ratio(0.3, 0.0), std::invalid_argument);
  EXPECT_THROW(density_ratio(0.3, -1.0), std::invalid_argument);
  EXPECT_THROW(density_ratio(-0.3, 1.0), std::invalid_argument);
  EXPECT_THROW(density_ratio(kNan, 1.0), std::invalid_argument);
}

// ---- Eq. (10): scalar importance ----

TEST(ImportanceEquations, Eq10HandValues) {
  // v = 0.2, v_max = 0.8, s halfway between s_min = 1 and s_max = 5.
  EXPECT_DOUBLE_EQ(scalar_importance(0.2, 0.8, 3, 1, 5), 0.5);
  // A quarter of the way: 0.2 + 0.6 * 0.25.
  EXPECT_DOUBLE_EQ(scalar_importance(0.2, 0.8, 2, 1, 5), 0.35);
  // The ends: s_min keeps v, s_max lifts it to v_max.
  EXPECT_EQ(scalar_importance(0.2, 0.8, 1, 1, 5), 0.2);
  EXPECT_DOUBLE_EQ(scalar_importance(0.2, 0.8, 5, 1, 5), 0.8);
  // The most important pixel stays there whatever s is.
  EXPECT_EQ(scalar_importance(0.8, 0.8, 3, 1, 5), 0.8);
}

TEST(ImportanceEquations, Eq10ReadsSMinNotOne) {
  // With s_min = 2 the printed (s_i - 1) would give 0.2 + 0.6 * 1 = 0.8
  // at s_i = 3; the s_min reading gives halfway, 0.5, and keeps m <= v_max
  // at s_i = s_max (the printed form would give 0.2 + 0.6 * 1.5 = 1.1).
  EXPECT_DOUBLE_EQ(scalar_importance(0.2, 0.8, 3, 2, 4), 0.5);
  EXPECT_DOUBLE_EQ(scalar_importance(0.2, 0.8, 4, 2, 4), 0.8);
}

TEST(ImportanceEquations, Eq10NeverRoundsAboveMaximum) {
  // 0.12126060739150474 + (0.85 - 0.12126060739150474) rounds to
  // 0.8500000000000001 in double.
  const double v = 0.12126060739150474;
  ASSERT_GT(v + (0.85 - v), 0.85);
  EXPECT_EQ(scalar_importance(v, 0.85, 5, 1, 5), 0.85);
}

TEST(ImportanceEquations, Eq10FlatScaleKeepsVisualImportance) {
  EXPECT_EQ(scalar_importance(0.3, 0.8, 1, 1, 1), 0.3);
  EXPECT_EQ(scalar_importance(0.3, 0.8, 7, 7, 7), 0.3);
}

TEST(ImportanceEquations, Eq10PreconditionErrors) {
  EXPECT_THROW(scalar_importance(0.9, 0.8, 3, 1, 5), std::invalid_argument);
  EXPECT_THROW(scalar_importance(0.2, 0.8, 0.5, 1, 5), std::invalid_argument);
  EXPECT_THROW(scalar_importance(0.2, 0.8, 6, 1, 5), std::invalid_argument);
  EXPECT_THROW(scalar_importance(kNan, 0.8, 3, 1, 5), std::invalid_argument);
  EXPECT_THROW(scalar_importance(-kInf, 0.8, 3, 1, 5), std::invalid_argument);
  EXPECT_THROW(scalar_importance(0.2, 0.8, kNan, 1, 5), std::invalid_argument);
  EXPECT_THROW(scalar_importance(0.2, 0.8, 3, 1, kInf), std::invalid_argument);
}

}  // namespace
}  // namespace ps
