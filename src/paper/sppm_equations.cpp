#include "paper/sppm_equations.h"

#include <string>

#include "util/error.h"

namespace ps {

void sppm_checks::throw_alpha_outside(double alpha, const char* equation) {
  throw std::invalid_argument(std::string(equation) + ": alpha must lie in (0, 1], got " + std::to_string(alpha));
}

void sppm_checks::throw_iteration_below_one(int64_t i, const char* equation) {
  throw std::invalid_argument(std::string(equation) + ": iterations are 1-based, got i = " + std::to_string(i));
}

double kz_radius_closed_form(double R_1, int64_t n, double alpha) {
  sppm_checks::check_alpha(alpha, "Eq. (13)");
  sppm_checks::check_iteration(n, "Eq. (13)");
  // prod_{j=1}^{n-1} (j + alpha) = Gamma(n + alpha) / Gamma(1 + alpha) and
  // prod_{j=1}^{n-1} (j + 1) = Gamma(n + 1). In long double because
  // lgamma(n) ~ n ln n cancels: in double the result is off by 4e-10 at
  // n = 10^6, 3e-9 at 3 * 10^6 and 1e-7 at 10^8; in long double 5e-12 at 10^8.
  long double a = alpha, m = static_cast<long double>(n);
  long double log_ratio = std::lgamma(m + a) - std::lgamma(1 + a) - std::lgamma(m + 1);
  return R_1 * double(std::exp(0.5L * log_ratio));
}

double radius_floor(double R_0) {
  if (!(R_0 > 0) || !std::isfinite(R_0))
    throw std::invalid_argument("radius floor: R_0 must be finite and > 0");
  return R_0 * kRadiusFloorFraction;
}

Rgb sppm_radiance(const Rgb& tau, double R, double N_paths) {
  if (R < 0 || N_paths < 0)
    throw std::invalid_argument("radiance estimate: R and N_paths must be >= 0");
  if (R == 0 || N_paths == 0) return Rgb();  // nothing gathered yet
  return tau / (kPiD * R * R * N_paths);
}

double initial_radius(const Vec3& bbox_extent, int64_t pixels) {
  if (pixels < 1) throw std::invalid_argument("initial radius: the image has no pixel");
  if (!is_finite(bbox_extent) || bbox_extent.x < 0 || bbox_extent.y < 0 || bbox_extent.z < 0)
    throw std::invalid_argument("initial radius: bounding box extent must be finite and >= 0");
  double mean_extent = (double(bbox_extent.x) + double(bbox_extent.y) + double(bbox_extent.z)) / 3;
  if (mean_extent == 0)
    throw InputError(
        "the hit points' bounding box has zero extent (the camera sees no surface, or only one "
        "point), so the initial radius 4 x extent / sqrt(pixels) would be 0; give the radius "
        "explicitly");
  // Four pixel footprints: the box's mean extent spread over sqrt(pixels).
  return 4 * mean_extent / std::sqrt(double(pixels));
}

}  // namespace ps
