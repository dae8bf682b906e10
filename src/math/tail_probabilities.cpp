#include "math/tail_probabilities.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ps {

namespace {

constexpr double kEpsilon = 1e-16;
constexpr double kTiny = 1e-300;  // keeps Lentz's denominators away from 0
// The continued fraction takes O(sqrt(max(a, b))) steps; 10^5 covers the
// a = nu / 2 <= 5 * 10^6 it is used for.
constexpr int kMaxSteps = 100000;

// log erfc(x) for x >= 0. erfc(26) = 5.7e-296 is still a normal double; past
// it, erfc(x) = exp(-x^2) / (x sqrt(pi)) (1 - 1/(2x^2) + 3/(4x^4) - ...),
// whose first omitted term is below 2e-13 at x = 26.
double log_erfc(double x) {
  if (x < 26) return std::log(std::erfc(x));
  const double y = 1 / (2 * x * x);  // 1 / (2 x^2)
  const double series = 1 - y * (1 - 3 * y * (1 - 5 * y * (1 - 7 * y)));
  return -x * x - std::log(x * std::sqrt(M_PI)) + std::log(series);
}

// The continued fraction of the incomplete beta function I_x(a, b), to be
// multiplied by x^a (1 - x)^b / (a B(a, b)); converges fast for
// x < (a + 1) / (a + b + 2) (modified Lentz).
double beta_continued_fraction(double a, double b, double x) {
  const double qab = a + b, qap = a + 1, qam = a - 1;
  double c = 1, d = 1 - qab * x / qap;
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= kMaxSteps; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1) < kEpsilon) break;
  }
  return h;
}

}  // namespace

double log_normal_two_sided_tail(double z) { return log_erfc(std::abs(z) / std::sqrt(2.0)); }

double normal_score_of_log_tail(double log_p) {
  if (std::isnan(log_p)) throw std::invalid_argument("normal score: log p is NaN");
  if (log_p >= 0) return 0;
  // P(|Z| > z) <= exp(-z^2 / 2), so z0 = sqrt(-2 log p) lies right of the root.
  double z = std::sqrt(-2 * log_p);
  for (int step = 0; step < 200; ++step) {
    const double log_tail = log_normal_two_sided_tail(z);
    // d/dz log P(|Z| > z) = -sqrt(2 / pi) exp(-z^2 / 2) / P(|Z| > z)
    const double slope = -std::sqrt(2 / M_PI) * std::exp(-0.5 * z * z - log_tail);
    const double next = std::max(0.0, z - (log_tail - log_p) / slope);
    if (!(std::abs(next - z) > 1e-15 * z)) return next;
    z = next;
  }
  return z;
}

double log_student_t_two_sided_tail(double t, double nu) {
  if (!(nu > 0)) throw std::invalid_argument("Student t: degrees of freedom must be > 0");
  if (nu > 1e7) return log_normal_two_sided_tail(t);
  t = std::abs(t);
  if (t == 0) return 0;
  // P(|T| > t) = I_x(nu / 2, 1 / 2), x = nu / (nu + t^2); 1 - x = t^2 / (nu + t^2)
  // is formed directly so that it keeps its digits when t is small.
  const double a = nu / 2, b = 0.5, t2 = t * t;
  const double x = nu / (nu + t2), one_minus_x = t2 / (nu + t2);
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                           b * std::log(one_minus_x);
  if (x < (a + 1) / (a + b + 2)) return log_front + std::log(beta_continued_fraction(a, b, x) / a);
  return std::log1p(-std::exp(log_front) * beta_continued_fraction(b, a, one_minus_x) / b);
}

}  // namespace ps
