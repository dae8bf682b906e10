// Is image B the same as image A up to noise? The test for images whose
// pixels carry the standard error of their mean (Image::sigma; the path
// tracer's; notes/formats.md, "Noise-aware comparison"). Pixels must be
// independent of each other (the path tracer's are: one random stream per
// pixel) and the images of each other; a pixel's three channels share their
// paths, so they are not independent, and the pixel is the unit.
//
// Per pixel p and channel c, with d = b - a and each image's sigma (0 for an
// image whose sigma does not enter):
//   V = sigma_a^2 + sigma_b^2 + 2^-48 (a^2 + b^2) / 3,
// the last term the variance of rounding each double mean to a float; a
// value with V = 0 (a = b = 0, both sigma 0) carries no information and is
// left out. z = |d| / sqrt(V) gives z_rms, z_max, frac_z_gt_3. Three tests:
// - excess (the chi-square over the pixels, pooled): E_p = sum_c (d^2 - V)
//   has mean 0 when the means agree, because V is unbiased for Var(d)
//   whatever the paths' distribution; z_excess = sum E_p / sqrt(sum E_p^2),
//   one-sided. sum z^2 against a chi-square with one degree of freedom per
//   value would need normal z with exact sigma: from 16 batches of a few
//   paths it rejected 16-24 % of independent pairs at 1 % (notes/formats.md).
// - shift: D_p = sum_c d, z_shift = sum D_p / sqrt(sum D_p^2), two-sided:
//   a brightness change shared by many pixels, which the excess sees late.
// - largest |z|: each |z| as a normal score through Student's t with the
//   Welch-Satterthwaite degrees of freedom
//     nu = V^2 / (sigma_a^4 / nu_a + sigma_b^4 / nu_b)   (infinite if 0),
//   nu_a = B_a - 1 (infinite when unknown), and the largest of the m
//   scores against m independent normals (Sidak): a local difference.
// The p-values of the first two come from the wild bootstrap over pixels
// (math/wild_bootstrap.h): Mammen's weights for the skewed E_p (the normal
// approximation put 4 % of independent pairs below 0.1, not 10 %), sign
// flips for D_p, which is symmetric for two runs of one estimator.
// Consistent unless a p-value is below its level (kExcessLevel, kShiftLevel,
// kMaxLevel; Bonferroni: the false-alarm rate is at most kFalseAlarmRate).
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"

namespace ps {

inline constexpr double kFalseAlarmRate = 0.01;
// Its shares (Bonferroni): the largest-|z| test, conservative in practice,
// gets a tenth; the excess and the shift share the rest.
inline constexpr double kMaxLevel = kFalseAlarmRate / 10;
inline constexpr double kExcessLevel = (kFalseAlarmRate - kMaxLevel) / 2;
inline constexpr double kShiftLevel = (kFalseAlarmRate - kMaxLevel) / 2;
// The largest |z| is tested only when every sigma that enters has at least
// 15 degrees of freedom (16 batches, the path tracer's with 16 paths per
// pixel or more): with fewer, a pixel whose paths take a few discrete values
// (a lamp's edge) shows no spread in one image often enough to make a
// 5-sigma outlier of nothing (measured: z = 4842 between two 4-path renders).
inline constexpr double kMaxTestMinimumDof = 15;

// Which image's sigma enters, its degrees of freedom and its file name
// (for messages).
struct NoiseInput {
  const Image* image = nullptr;
  std::string name;
  bool use_sigma = false;
  double dof = 0;  // B - 1, or +inf
};

// The degrees of freedom of an image's sigma: its "sigma_batches" B minus
// one, +inf when the header does not say (a sigma from elsewhere, taken as
// exact). A B that is not a whole number >= 2 is an InputError naming `name`.
double sigma_degrees_of_freedom(const Image& image, const std::string& name);

struct NoiseTest {
  uint64_t values = 0;         // k: pixel-channels in the test
  uint64_t pixels = 0;         // pixels with at least one of them
  uint64_t max_test_values = 0;  // values in the max test: all, or none (kMaxTestMinimumDof)
  uint64_t zero_variance = 0;  // left out: a = b = 0 with zero sigma
  double z_rms = 0, z_max = 0, frac_z_gt_3 = 0;  // of z = |d| / sqrt(V)
  double variance_ratio = 0;  // sum d^2 / sum V
  double z_excess = 0;        // sum_p E_p / sqrt(sum_p E_p^2), E_p = sum_c (d^2 - V)
  double p_value = 1;         // P(N(0, 1) > z_excess)
  double z_shift = 0;         // sum_p D_p / sqrt(sum_p D_p^2), D_p = sum_c d
  double p_value_shift = 1;   // P(|N(0, 1)| > |z_shift|)
  double score_max = 0;       // the largest normal score of |t| under Student's t
  double p_value_max = 1;     // P(the largest of k normal scores > score_max)
  bool consistent = true;
};

// The images must have equal sizes and finite values (compare_images checks
// both); a used sigma must be present, finite and >= 0 (InputError naming
// the file and the first bad value otherwise).
NoiseTest noise_test(const NoiseInput& reference, const NoiseInput& test);

}  // namespace ps
