#include "image/noise_test.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "math/tail_probabilities.h"
#include "math/wild_bootstrap.h"
#include "util/error.h"

namespace ps {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The variance of rounding a double to a float, relative to its square:
// the error is uniform within half a float spacing, at most 2^-23 |x| wide.
constexpr double kFloatRoundingVariance = 0x1p-48 / 3;

void check_sigma(const NoiseInput& input) {
  const Image& image = *input.image;
  if (image.sigma.size() != image.rgb.size())
    throw InputError(input.name + ": carries no sigma for each of its " + std::to_string(image.rgb.size()) + " values");
  for (size_t i = 0; i < image.sigma.size(); ++i) {
    const float s = image.sigma[i];
    if (s >= 0 && std::isfinite(s)) continue;
    const size_t p = i / 3;
    char value[32];
    std::snprintf(value, sizeof value, "%g", double(s));
    throw InputError(input.name + ": sigma at pixel (" + std::to_string(p % size_t(image.width)) + ", " +
                     std::to_string(p / size_t(image.width)) + ") channel " + "RGB"[i % 3] + " is " + value +
                     "; a standard error must be finite and >= 0");
  }
}

// The Welch-Satterthwaite degrees of freedom of V = v_a + v_b + rounding,
// the rounding term being exact (infinite degrees of freedom).
double welch_dof(double V, double v_a, double nu_a, double v_b, double nu_b) {
  double denominator = 0;
  if (v_a > 0 && std::isfinite(nu_a)) denominator += v_a * v_a / nu_a;
  if (v_b > 0 && std::isfinite(nu_b)) denominator += v_b * v_b / nu_b;
  return denominator > 0 ? V * V / denominator : kInfinity;
}

// The normal score with the same two-sided tail as t under Student's t(nu).
double normal_score(double t, double nu) {
  if (!std::isfinite(nu)) return std::abs(t);
  return normal_score_of_log_tail(log_student_t_two_sided_tail(t, nu));
}

}  // namespace

double sigma_degrees_of_freedom(const Image& image, const std::string& name) {
  for (const auto& [key, value] : image.metadata) {
    if (key != "sigma_batches") continue;
    char* end = nullptr;
    errno = 0;
    const long long B = std::strtoll(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || errno == ERANGE || B < 2)
      throw InputError(name + ": sigma_batches is '" + value + "', not a whole number >= 2");
    return double(B - 1);
  }
  return kInfinity;
}

NoiseTest noise_test(const NoiseInput& reference, const NoiseInput& test) {
  if (reference.use_sigma) check_sigma(reference);
  if (test.use_sigma) check_sigma(test);
  const Image& a = *reference.image;
  const Image& b = *test.image;

  // The largest |z| means something only when every sigma that enters
  // comes from enough batches (kMaxTestMinimumDof).
  const bool max_test = (!reference.use_sigma || reference.dof >= kMaxTestMinimumDof) &&
                        (!test.use_sigma || test.dof >= kMaxTestMinimumDof);
  NoiseTest result;
  double sum_z2 = 0, z_max = 0, score_max = 0, sum_d2 = 0, sum_V = 0;
  SelfNormalizedSum excess{{}, false}, shift{{}, true};  // E_p and D_p, one per informative pixel
  uint64_t above_3 = 0;
  // The pixel is the unit of independence: its three channels share their
  // paths, so the excess and the shift are summed over them first.
  for (size_t p = 0; p < a.rgb.size(); p += 3) {
    double E = 0, D = 0;
    bool informative = false;
    for (size_t i = p; i < p + 3; ++i) {
      const double va = a.rgb[i], vb = b.rgb[i];
      const double sa = reference.use_sigma ? a.sigma[i] : 0.0, sb = test.use_sigma ? b.sigma[i] : 0.0;
      const double var_a = sa * sa, var_b = sb * sb;
      const double V = var_a + var_b + kFloatRoundingVariance * (va * va + vb * vb);
      if (!(V > 0)) {  // a = b = 0 and no noise: nothing to test
        ++result.zero_variance;
        continue;
      }
      const double d = vb - va;
      const double z = std::abs(d) / std::sqrt(V);
      sum_z2 += z * z;
      z_max = std::max(z_max, z);
      above_3 += z > 3;
      if (max_test) {
        score_max = std::max(score_max, normal_score(z, welch_dof(V, var_a, reference.dof, var_b, test.dof)));
        ++result.max_test_values;
      }
      sum_d2 += d * d;
      sum_V += V;
      E += d * d - V;  // mean 0 if the means agree: V is unbiased for Var(d)
      D += d;          // mean 0 if the means agree
      informative = true;
      ++result.values;
    }
    if (!informative) continue;
    excess.terms.push_back(E);
    shift.terms.push_back(D);
    ++result.pixels;
  }
  if (result.values == 0) return result;  // nothing but zeros on both sides: identical

  const double k = double(result.values);
  result.z_rms = std::sqrt(sum_z2 / k);
  result.z_max = z_max;
  result.frac_z_gt_3 = double(above_3) / k;
  result.variance_ratio = sum_d2 / sum_V;
  result.z_excess = self_normalized_sum(excess.terms);
  result.z_shift = self_normalized_sum(shift.terms);
  // E_p is skewed (Mammen's weights keep that); D_p of two runs of one
  // estimator is symmetric, for which sign flips are the exact test.
  result.p_value = wild_bootstrap_p_value(excess, kBootstrapDraws, BootstrapWeights::mammen);
  result.p_value_shift = wild_bootstrap_p_value(shift, kBootstrapDraws, BootstrapWeights::rademacher);
  result.score_max = score_max;
  // P(max of m |Z| > score_max) <= 1 - (1 - p1)^m (Sidak: exact for
  // independent values, conservative for the correlated channels of a
  // pixel); where p1 would underflow, m p1 in logs.
  const double m = double(result.max_test_values);
  const double log_p1 = log_normal_two_sided_tail(score_max);
  if (result.max_test_values > 0)
    result.p_value_max = log_p1 < -700 ? std::exp(std::log(m) + log_p1)
                                       : -std::expm1(m * std::log1p(-std::exp(log_p1)));
  result.consistent = result.p_value >= kExcessLevel && result.p_value_shift >= kShiftLevel &&
                      result.p_value_max >= kMaxLevel;
  return result;
}

}  // namespace ps
