// The seed paper's SPPM equations against hand-computed values, their
// limits (alpha = 1) and degenerate cases, and Eq. (13) against its closed
// form over a million iterations (notes/equations.md lists which test
// covers which equation).
#include "paper/sppm_equations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "math/rng.h"
#include "util/error.h"

namespace ps {
namespace {

constexpr double kAlpha = 0.7;

void expect_rgb_near(const Rgb& got, const Rgb& want, double tol) {
  EXPECT_NEAR(got.r, want.r, tol);
  EXPECT_NEAR(got.g, want.g, tol);
  EXPECT_NEAR(got.b, want.b, tol);
}

// Eq. (1)

TEST(SppmEquations, Eq1AddsAlphaTimesNewPhotons) {
  EXPECT_DOUBLE_EQ(accumulated_photon_count(10, 4, 0.7), 12.8);
  EXPECT_EQ(accumulated_photon_count(3, 8, 0.25), 5.0);
  EXPECT_EQ(accumulated_photon_count(0, 6, 1.0), 6.0);
}

TEST(SppmEquations, Eq1NoPhotonLeavesCountUnchanged) {
  EXPECT_EQ(accumulated_photon_count(10, 0, kAlpha), 10.0);
  EXPECT_EQ(accumulated_photon_count(0, 0, kAlpha), 0.0);
}

TEST(SppmEquations, AlphaOutsideUnitIntervalThrows) {
  double nan = std::numeric_limits<double>::quiet_NaN();
  for (double alpha : {0.0, -0.5, 1.5, nan}) {
    EXPECT_THROW(accumulated_photon_count(1, 1, alpha), std::invalid_argument);
    EXPECT_THROW(ppm_radius_update(1, 1, 1, alpha), std::invalid_argument);
    EXPECT_THROW(kz_radius_update(1, 1, alpha), std::invalid_argument);
    EXPECT_THROW(kz_radius_closed_form(1, 1, alpha), std::invalid_argument);
  }
}

// Eq. (2)

TEST(SppmEquations, Eq2HandValues) {
  // N = 0, M = 4, alpha = 1/4: sqrt(1/4) halves the radius.
  EXPECT_EQ(ppm_radius_update(2, 0, 4, 0.25), 1.0);
  // N = 3, M = 2, alpha = 1/2: 5 * sqrt((3 + 1) / 5) = sqrt(20).
  EXPECT_NEAR(ppm_radius_update(5, 3, 2, 0.5), 4.47213595499958, 1e-14);
}

TEST(SppmEquations, Eq2AlphaOneKeepsRadius) {
  for (double N : {0.0, 1.0, 37.5})
    for (double M : {1.0, 12.0}) EXPECT_EQ(ppm_radius_update(0.3, N, M, 1.0), 0.3);
}

TEST(SppmEquations, Eq2NoNewPhotonKeepsRadius) {
  EXPECT_EQ(ppm_radius_update(0.3, 7, 0, kAlpha), 0.3);
}

TEST(SppmEquations, Eq2NoPhotonEverKeepsRadius) {
  // 0/0 guard: without it the radius would become NaN.
  EXPECT_EQ(ppm_radius_update(0.3, 0, 0, kAlpha), 0.3);
}

TEST(SppmEquations, Eq2NegativeCountThrows) {
  EXPECT_THROW(ppm_radius_update(1, -1, 2, kAlpha), std::invalid_argument);
  EXPECT_THROW(ppm_radius_update(1, 2, -1, kAlpha), std::invalid_argument);
}

// Eq. (13)

TEST(SppmEquations, Eq13FirstStepIsOneBased) {
  // R_2 = R_1 sqrt(1.7 / 2) = sqrt(0.85).
  EXPECT_NEAR(kz_radius_update(1, 1, kAlpha), 0.9219544457292887, 1e-15);
  EXPECT_NEAR(kz_area_ratio(1, kAlpha), 0.85, 1e-15);
  EXPECT_NEAR(kz_area_ratio(3, kAlpha), 0.925, 1e-15);
  EXPECT_NEAR(kz_radius_closed_form(1, 2, kAlpha), 0.9219544457292887, 1e-15);
  EXPECT_NEAR(kz_radius_closed_form(2.5, 1, kAlpha), 2.5, 1e-15);
}

TEST(SppmEquations, Eq13AlphaOneKeepsRadius) {
  double R = 0.3;
  for (int64_t i = 1; i <= 1000; ++i) R = kz_radius_update(R, i, 1.0);
  EXPECT_EQ(R, 0.3);
  EXPECT_NEAR(kz_radius_closed_form(0.3, 1000, 1.0), 0.3, 1e-15);
}

TEST(SppmEquations, Eq13IterationBelowOneThrows) {
  EXPECT_THROW(kz_radius_update(1, 0, kAlpha), std::invalid_argument);
  EXPECT_THROW(kz_radius_update(1, -3, kAlpha), std::invalid_argument);
  EXPECT_THROW(kz_area_ratio(0, kAlpha), std::invalid_argument);
  EXPECT_THROW(kz_radius_closed_form(1, 0, kAlpha), std::invalid_argument);
}

TEST(SppmEquations, Eq13MillionIterationsMatchClosedFormAndStayPositive) {
  const double R_1 = 0.02;
  double R = R_1;  // R_n, starting at n = 1
  double R_1e5 = 0;
  bool positive = true;
  for (int64_t n = 1; n < 1000000; ++n) {
    R = kz_radius_update(R, n, kAlpha);  // now R_{n+1}
    positive = positive && R > 0;
    int64_t next = n + 1;
    if (next == 2 || next == 10 || next == 1000 || next == 100000) {
      EXPECT_NEAR(R / kz_radius_closed_form(R_1, next, kAlpha), 1.0, 1e-9) << "n = " << next;
    }
    if (next == 100000) R_1e5 = R;
  }
  EXPECT_TRUE(positive);
  EXPECT_NEAR(R / kz_radius_closed_form(R_1, 1000000, kAlpha), 1.0, 1e-9);
  // R_n ~ n^{-(1 - alpha)/2}: the log-log slope from 10^5 to 10^6 is -0.15
  // (up to O(1/n) terms).
  double slope = std::log(R / R_1e5) / std::log(10.0);
  EXPECT_NEAR(slope, -(1 - kAlpha) / 2, 1e-5);
}

// Far beyond what can be iterated: Gamma(n + alpha) / Gamma(n + 1) =
// n^{alpha - 1} (1 + (alpha - 1) alpha / (2n) + O(n^-2)), so
// R_n / R_1 = sqrt(n^{alpha - 1} (1 - 0.105 / n) / Gamma(1.7)) to 1e-16.
// The closed form's lgamma in long double is good to ~1e-11 here (in
// double it would be off by 1e-7).
TEST(SppmEquations, Eq13ClosedFormMatchesAsymptoticAtHundredMillion) {
  const double n = 1e8;
  double want = std::sqrt(std::pow(n, kAlpha - 1) * (1 + (kAlpha - 1) * kAlpha / (2 * n)) /
                          std::tgamma(1 + kAlpha));
  EXPECT_NEAR(kz_radius_closed_form(1.0, int64_t(n), kAlpha) / want, 1.0, 1e-10);
}

// The radius floor

TEST(SppmEquations, RadiusFloorIsFractionOfInitialRadius) {
  EXPECT_NEAR(radius_floor(2.0), 2e-6, 1e-21);
  EXPECT_EQ(floor_radius(1e-9, 2e-6), 2e-6);
  EXPECT_EQ(floor_radius(0.5, 2e-6), 0.5);
  EXPECT_THROW(radius_floor(0), std::invalid_argument);
  EXPECT_THROW(radius_floor(-1), std::invalid_argument);
  EXPECT_THROW(radius_floor(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

// A million Eq. (13) updates of one pixel through update_pixel_statistics,
// floored at radius_floor(R_0) as the renderer floors them, land on
// R_n / R_1 = sqrt(Gamma(n + alpha) / (Gamma(1 + alpha) Gamma(n + 1))),
// here from its asymptotic form n^((alpha - 1) / 2) (1 + alpha (alpha - 1) /
// (2 n))^(1/2) / Gamma(1 + alpha)^(1/2) (relative error O(n^-2) = 1e-12):
// 0.132 at n = 10^6, so a floor that bound anywhere on the way would show.
TEST(SppmEquations, RadiusFloorNeverBindsInAMillionIterations) {
  const int64_t n = 1000000;
  const double R_0 = 1.0;
  SppmPixelStats s{R_0, 0.0, Rgb(0), Rgb(0)};
  for (int64_t i = 1; i < n; ++i)
    update_pixel_statistics(s, 0, Rgb(0), FluxSum::uniform, RadiusRule::kz, i, kAlpha, radius_floor(R_0));
  const double nd = double(n);
  const double want = std::sqrt(std::pow(nd, kAlpha - 1) * (1 + kAlpha * (kAlpha - 1) / (2 * nd)) / std::tgamma(1 + kAlpha));
  EXPECT_NEAR(s.R / R_0, want, 1e-9 * want);
  EXPECT_NEAR(kz_radius_closed_form(R_0, n, kAlpha), want, 1e-9 * want);
}

// Eq. (5) and (3)

TEST(SppmEquations, Eq3PhotonTermIsBrdfTimesFluxPerChannel) {
  expect_rgb_near(uniform_photon_flux_contribution({0.25, 0.5, 1}, {4, 2, 1}), {1, 1, 1}, 0);
  // A red surface reflects nothing of a green photon, a black one nothing at all.
  EXPECT_TRUE(uniform_photon_flux_contribution({0.5, 0, 0}, {0, 3, 0}).is_black());
  EXPECT_TRUE(uniform_photon_flux_contribution(Rgb(0), {1, 2, 3}).is_black());
  // f_r carries the Lambertian 1/pi (rho / pi); Eq. (3) adds no other factor.
  expect_rgb_near(uniform_photon_flux_contribution(Rgb(0.5 / kPiD), {kPiD, 2 * kPiD, 0}), {0.5, 1, 0}, 1e-15);
}

TEST(SppmEquations, Eq5PhotonTermIsBrdfTimesFluxTimesWeight) {
  expect_rgb_near(photon_flux_contribution({0.5, 0.25, 1}, {2, 4, 8}, 0.5), {0.5, 0.5, 4}, 0);
  // Eq. (3): uniform shooting, F = 1.
  expect_rgb_near(photon_flux_contribution({0.5, 0.25, 1}, {2, 4, 8}, 1.0), {1, 1, 8}, 0);
}

TEST(SppmEquations, Eq5ZeroOrNonFiniteDensityThrows) {
  double zero = 0.0;
  Rgb f(0.5), phi(1.0);
  EXPECT_THROW(photon_flux_contribution(f, phi, 1.0 / zero), std::logic_error);  // F = 0
  EXPECT_THROW(photon_flux_contribution(f, phi, 0.0), std::logic_error);         // F = inf
  EXPECT_THROW(photon_flux_contribution(f, phi, -2.0), std::logic_error);        // F < 0
  EXPECT_THROW(photon_flux_contribution(f, phi, std::nan("")), std::logic_error);
}

// Eq. (4)

TEST(SppmEquations, Eq4ScalesByRadiusRatioSquared) {
  expect_rgb_near(shared_flux_update({1, 2, 3}, {1, 0, 1}, 1, 2), {0.5, 0.5, 1}, 0);
  expect_rgb_near(shared_flux_update({1, 2, 3}, {0, 0, 0}, 3, 3), {1, 2, 3}, 0);
}

TEST(SppmEquations, Eq4WithEq13RadiusScalesByAreaRatio) {
  Rgb tau(1.5, 0.25, 4), phi(0.5, 0.75, 0);
  Rgb sum = tau + phi;
  for (int64_t i : {1, 2, 10, 1000, 123456}) {
    double R = 0.37;
    Rgb got = shared_flux_update(tau, phi, kz_radius_update(R, i, kAlpha), R);
    double want = (double(i) + kAlpha) / (double(i) + 1);
    EXPECT_NEAR(got.r / sum.r, want, 1e-15) << "i = " << i;
    EXPECT_NEAR(got.g / sum.g, want, 1e-15) << "i = " << i;
    EXPECT_NEAR(got.b / sum.b, want, 1e-15) << "i = " << i;
  }
  EXPECT_NEAR(shared_flux_update(Rgb(1), Rgb(0), kz_radius_update(1, 1, kAlpha), 1).r, 0.85,
              1e-15);
}

TEST(SppmEquations, Eq4ZeroOldRadiusThrows) {
  EXPECT_THROW(shared_flux_update(Rgb(1), Rgb(1), 1, 0), std::logic_error);
  EXPECT_THROW(shared_flux_update(Rgb(1), Rgb(1), 1, -1), std::logic_error);
}

// The radiance estimate

TEST(SppmEquations, RadianceOfKnownFlux) {
  // pi * 0.5^2 * 4 = pi.
  expect_rgb_near(sppm_radiance({kPiD, 2 * kPiD, 0}, 0.5, 4), {1, 2, 0}, 1e-15);
}

TEST(SppmEquations, RadianceGuardsGiveBlack) {
  EXPECT_TRUE(sppm_radiance(Rgb(1), 0, 10).is_black());
  EXPECT_TRUE(sppm_radiance(Rgb(1), 0.1, 0).is_black());
  EXPECT_THROW(sppm_radiance(Rgb(1), -0.1, 10), std::invalid_argument);
  EXPECT_THROW(sppm_radiance(Rgb(1), 0.1, -1), std::invalid_argument);
}

// The initial radius

TEST(SppmEquations, InitialRadiusIsFourPixelFootprints) {
  // Mean extent 2 over sqrt(64) = 8 pixels across: 4 * 2 / 8.
  EXPECT_EQ(initial_radius(Vec3(1, 2, 3), 64), 1.0);
  // A flat box: mean extent 1, 10 pixels across.
  EXPECT_NEAR(initial_radius(Vec3(3, 0, 0), 100), 0.4, 1e-16);
}

TEST(SppmEquations, InitialRadiusErrors) {
  EXPECT_THROW(initial_radius(Vec3(0, 0, 0), 64), InputError);
  EXPECT_THROW(initial_radius(Vec3(1, 1, 1), 0), std::invalid_argument);
  EXPECT_THROW(initial_radius(Vec3(-1, 1, 1), 64), std::invalid_argument);
  EXPECT_THROW(initial_radius(Vec3(kInfinity, 1, 1), 64), std::invalid_argument);
}

// The per-pixel update

TEST(SppmEquations, PixelUpdateKzWithPhotons) {
  SppmPixelStats s{1.0, 0.0, Rgb(0), Rgb(0)};
  update_pixel_statistics(s, 10, Rgb(1, 2, 0), FluxSum::uniform, RadiusRule::kz, 1, kAlpha, 1e-6);
  EXPECT_NEAR(s.N, 7.0, 1e-15);
  EXPECT_NEAR(s.R, 0.9219544457292887, 1e-15);
  expect_rgb_near(s.tau_uniform, {0.85, 1.7, 0}, 1e-15);
}

TEST(SppmEquations, PixelUpdateKzShrinksWithoutPhotons) {
  SppmPixelStats s{0.5, 4.0, Rgb(2), Rgb(0)};
  update_pixel_statistics(s, 0, Rgb(0), FluxSum::uniform, RadiusRule::kz, 3, kAlpha, 1e-6);
  EXPECT_EQ(s.N, 4.0);
  EXPECT_NEAR(s.R, 0.5 * std::sqrt(0.925), 1e-15);
  expect_rgb_near(s.tau_uniform, Rgb(2 * 0.925), 1e-15);
}

TEST(SppmEquations, PixelUpdatePpmWithPhotons) {
  SppmPixelStats s{2.0, 0.0, Rgb(0), Rgb(0)};
  update_pixel_statistics(s, 4, Rgb(4, 8, 0), FluxSum::uniform, RadiusRule::ppm, 1, 0.25, 1e-6);
  EXPECT_EQ(s.N, 1.0);
  EXPECT_EQ(s.R, 1.0);
  expect_rgb_near(s.tau_uniform, {1, 2, 0}, 0);
}

TEST(SppmEquations, PixelUpdatePpmWithoutPhotonsChangesNothing) {
  SppmPixelStats empty{0.3, 0.0, Rgb(0), Rgb(0)};
  update_pixel_statistics(empty, 0, Rgb(0), FluxSum::uniform, RadiusRule::ppm, 5, kAlpha, 1e-6);
  EXPECT_EQ(empty.R, 0.3);
  EXPECT_EQ(empty.N, 0.0);
  EXPECT_TRUE(empty.tau_uniform.is_black());

  SppmPixelStats seen{0.3, 5.0, Rgb(1, 2, 3), Rgb(0)};
  update_pixel_statistics(seen, 0, Rgb(0), FluxSum::uniform, RadiusRule::ppm, 5, kAlpha, 1e-6);
  EXPECT_EQ(seen.R, 0.3);
  EXPECT_EQ(seen.N, 5.0);
  expect_rgb_near(seen.tau_uniform, {1, 2, 3}, 0);
}

TEST(SppmEquations, PixelUpdateAlphaOneKeepsRadiusUnderBothRules) {
  for (RadiusRule rule : {RadiusRule::kz, RadiusRule::ppm}) {
    SppmPixelStats s{0.3, 0.0, Rgb(0), Rgb(0)};
    for (int64_t i = 1; i <= 1000; ++i) update_pixel_statistics(s, 3, Rgb(1), FluxSum::uniform, rule, i, 1.0, 1e-6);
    EXPECT_EQ(s.R, 0.3);
    EXPECT_EQ(s.N, 3000.0);
    EXPECT_NEAR(s.tau_uniform.r, 1000.0, 1e-9);
  }
}

TEST(SppmEquations, PixelUpdateClampsToFloor) {
  double R_floor = radius_floor(1.0);
  SppmPixelStats s{1.01 * R_floor, 0.0, Rgb(1), Rgb(0)};
  update_pixel_statistics(s, 0, Rgb(0), FluxSum::uniform, RadiusRule::kz, 1, kAlpha, R_floor);
  EXPECT_EQ(s.R, R_floor);  // sqrt(0.85) * 1.01 < 1
  // Eq. (4) sees the clamped radius: (1 / 1.01)^2.
  EXPECT_NEAR(s.tau_uniform.r, 1 / (1.01 * 1.01), 1e-12);
}

// Both flux sums shrink by Eq. (4) with the one radius; phi_i joins the
// sum of its kind of pass only. R and N as in PixelUpdateKzWithPhotons.
TEST(SppmEquations, PixelUpdateAddsFluxToItsPassKindAndShrinksBoth) {
  SppmPixelStats chain{1.0, 0.0, Rgb(2), Rgb(4)};
  update_pixel_statistics(chain, 10, Rgb(1, 2, 0), FluxSum::chain, RadiusRule::kz, 1, kAlpha, 1e-6);
  EXPECT_NEAR(chain.N, 7.0, 1e-15);
  EXPECT_NEAR(chain.R, 0.9219544457292887, 1e-15);
  expect_rgb_near(chain.tau_uniform, Rgb(1.7), 1e-15);         // 2 * 0.85
  expect_rgb_near(chain.tau_chain, {4.25, 5.1, 3.4}, 1e-15);   // (4 + phi) * 0.85

  SppmPixelStats uniform{1.0, 0.0, Rgb(2), Rgb(4)};
  update_pixel_statistics(uniform, 10, Rgb(1, 2, 0), FluxSum::uniform, RadiusRule::kz, 1, kAlpha, 1e-6);
  EXPECT_EQ(uniform.N, chain.N);
  EXPECT_EQ(uniform.R, chain.R);
  expect_rgb_near(uniform.tau_uniform, {2.55, 3.4, 1.7}, 1e-15);  // (2 + phi) * 0.85
  expect_rgb_near(uniform.tau_chain, Rgb(3.4), 1e-15);            // 4 * 0.85
}

TEST(SppmEquations, PooledFluxScalesOnlyTheChainSum) {
  const SppmPixelStats s{0.5, 3.0, Rgb(1, 2, 3), Rgb(4, 8, 12)};
  expect_rgb_near(pooled_flux(s, 0.25), {2, 4, 6}, 0);
  expect_rgb_near(pooled_flux(s, 0), {1, 2, 3}, 0);  // UPS alone, or f not yet known
}

TEST(SppmEquations, PixelUpdatePreconditions) {
  SppmPixelStats s{1.0, 0.0, Rgb(0), Rgb(0)};
  EXPECT_THROW(update_pixel_statistics(s, 1, Rgb(1), FluxSum::uniform, RadiusRule::kz, 0, kAlpha, 1e-6),
               std::invalid_argument);
  EXPECT_THROW(update_pixel_statistics(s, 1, Rgb(1), FluxSum::uniform, RadiusRule::kz, 1, kAlpha, 0),
               std::invalid_argument);
  SppmPixelStats zero{0.0, 0.0, Rgb(0), Rgb(0)};
  EXPECT_THROW(update_pixel_statistics(zero, 1, Rgb(1), FluxSum::uniform, RadiusRule::kz, 1, kAlpha, 1e-6),
               std::logic_error);
}

// Eqs. (4) and (13) together make tau_n / (pi R_n^2) the sum over
// iterations of each iteration's own density estimate phi_k / (pi R_k^2)
// (Knaus and Zwicker): checked against that sum with R_k from the closed
// form, so neither the update nor Eq. (4)'s ratio is taken on trust.
TEST(SppmEquations, KzRadianceIsSumOfPerIterationEstimates) {
  const double R_1 = 0.05;
  const int64_t iterations = 200;
  const double paths_per_iteration = 1000;
  Rng rng(7);
  SppmPixelStats s{R_1, 0.0, Rgb(0), Rgb(0)};
  Rgb independent(0);
  for (int64_t i = 1; i <= iterations; ++i) {
    Rgb phi(rng.uniform_double(), 2 * rng.uniform_double(), 0);
    double R_i = kz_radius_closed_form(R_1, i, kAlpha);
    independent += phi / (kPiD * R_i * R_i);
    update_pixel_statistics(s, 3, phi, FluxSum::uniform, RadiusRule::kz, i, kAlpha, radius_floor(R_1));
  }
  double N_paths = paths_per_iteration * double(iterations);
  Rgb got = sppm_radiance(s.tau_uniform, s.R, N_paths);
  Rgb want = independent / N_paths;
  EXPECT_NEAR(got.r / want.r, 1.0, 1e-12);
  EXPECT_NEAR(got.g / want.g, 1.0, 1e-12);
  EXPECT_TRUE(got.b == 0);
}

}  // namespace
}  // namespace ps
