#include "paper/importance_equations.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ps {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool finite_non_negative(double x) { return x >= 0 && std::isfinite(x); }
bool finite_non_negative(const Rgb& c) {
  return finite_non_negative(c.r) && finite_non_negative(c.g) && finite_non_negative(c.b);
}

[[noreturn]] void fail(const char* equation, const std::string& what) {
  throw std::invalid_argument(std::string(equation) + ": " + what);
}

}  // namespace

Rgb eye_path_throughput_scattered(const Rgb& T, const Rgb& scattering_weight) {
  if (!finite_non_negative(T) || !finite_non_negative(scattering_weight))
    fail("Eq. (7)", "the eye path throughput and the scattering weight must be finite and >= 0");
  return T * scattering_weight;  // Eq. (7): one f_r G factor
}

Rgb eye_path_throughput_survived(const Rgb& T, double q) {
  if (!(q > 0 && q <= 1)) fail("Eq. (7)", "a Russian roulette survival probability must lie in (0, 1]");
  if (!finite_non_negative(T)) fail("Eq. (7)", "the eye path throughput must be finite and >= 0");
  return T * (1.0 / q);
}

double hit_point_importance(const Rgb& throughput, double W_e) {
  if (!finite_non_negative(W_e)) fail("Eq. (6)", "W_e must be finite and >= 0");
  if (!finite_non_negative(throughput))
    fail("Eq. (7)", "the eye path throughput must be finite and >= 0");
  return W_e * throughput.luminance();  // Eqs. (6), (7)
}

double importance_density(double importance_sum, double d) {
  if (!(d > 0) || !std::isfinite(d)) fail("Eq. (8)", "the neighbour radius d must be finite and > 0");
  return importance_sum / (kPi * d * d);  // Eq. (8)
}

void check_clamp_bounds(double lo, double hi) {
  if (!(lo >= 0 && lo <= hi && hi <= 1))
    fail("importance clamp", "bounds must satisfy 0 <= lo <= hi <= 1, got [" + std::to_string(lo) + ", " +
                                 std::to_string(hi) + "]");
}

double clamped_normalized_importance(double v, double v_min, double v_max, double lo, double hi) {
  check_clamp_bounds(lo, hi);
  if (!(v_min <= v && v <= v_max)) fail("importance clamp", "v must lie in [v_min, v_max]");
  if (v_max == v_min) return hi;  // constant map: no range to normalize by
  return std::clamp((v - v_min) / (v_max - v_min), lo, hi);
}

double photon_density(double N, double R) {
  if (!finite_non_negative(N)) fail("photon density", "N must be finite and >= 0");
  if (!(R > 0) || !std::isfinite(R)) fail("photon density", "R must be finite and > 0");
  return N / (kPi * R * R);
}

void check_density_exponent(double exponent) {
  if (!(exponent > 0) || !std::isfinite(exponent))
    fail("density power law", "the exponent must be finite and > 0");
}

double transformed_density(double D, double D_max, double exponent) {
  check_density_exponent(exponent);
  if (!(D >= 0 && D <= D_max) || !std::isfinite(D_max)) fail("density power law", "D must lie in [0, D_max]");
  if (D_max == 0) return 0;  // no photon at any visible point: no information
  return std::pow(D / D_max, exponent);
}

double density_ratio(double rho, double rho_mid) {
  if (!finite_non_negative(rho)) fail("Eq. (9)", "the density rho must be finite and >= 0");
  if (!(rho_mid > 0) || !std::isfinite(rho_mid)) fail("Eq. (9)", "rho_mid must be finite and > 0");
  return rho / rho_mid;
}

void check_scale_parameters(double delta, double k) {
  if (!(delta > 0 && delta <= 1)) fail("Eq. (9)", "delta must lie in (0, 1], got " + std::to_string(delta));
  if (!finite_non_negative(k)) fail("Eq. (9)", "k must be finite and >= 0, got " + std::to_string(k));
}

double scale_value(double r, double delta, double k) {
  check_scale_parameters(delta, k);
  if (!finite_non_negative(r)) fail("Eq. (9)", "the ratio r must be finite and >= 0");
  if (r > 1) return 1.0;                  // Eq. (9), denser than the middle
  if (r > delta) return std::exp(1 - r);  // Eq. (9), delta < r <= 1
  return 1 + k * std::exp(1 - r);         // Eq. (9), r <= delta
}

double scalar_importance(double v_i, double v_max, double s_i, double s_min, double s_max) {
  if (!(v_i <= v_max) || !std::isfinite(v_i) || !std::isfinite(v_max)) fail("Eq. (10)", "v_i must be <= v_max, both finite");
  if (!(s_min <= s_i && s_i <= s_max) || !std::isfinite(s_min) || !std::isfinite(s_max))
    fail("Eq. (10)", "s_i must lie in [s_min, s_max], all finite");
  if (s_max == s_min) return v_i;  // all pixels alike: 0/0, M = V
  const double m = v_i + (v_max - v_i) * (s_i - s_min) / (s_max - s_min);  // Eq. (10), s_min reading
  // v_i + (v_max - v_i) can round an ulp above v_max (the tests saw it at
  // s_i = s_max); adding a non-negative term never rounds below v_i.
  return std::min(m, v_max);
}

}  // namespace ps
