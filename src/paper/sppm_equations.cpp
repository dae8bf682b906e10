#include "paper/sppm_equations.h"

#include <algorithm>
#include <string>

#include "util/error.h"

namespace ps {

namespace {

// alpha in (0, 1]: outside it Eq. (1) would lose photons or Eq. (2) and
// Eq. (13) would grow the radius.
void check_alpha(double alpha, const char* equation) {
  if (!(alpha > 0 && alpha <= 1))
    throw std::invalid_argument(std::string(equation) + ": alpha must lie in (0, 1], got " +
                                std::to_string(alpha));
}

void check_iteration(int64_t i, const char* equation) {
  if (i < 1)
    throw std::invalid_argument(std::string(equation) +
                                ": iterations are 1-based, got i = " + std::to_string(i));
}

}  // namespace

double accumulated_photon_count(double N_i, double M_i, double alpha) {
  check_alpha(alpha, "Eq. (1)");
  return N_i + alpha * M_i;  // Eq. (1)
}

double ppm_radius_update(double R_i, double N_i, double M_i, double alpha) {
  check_alpha(alpha, "Eq. (2)");
  if (N_i < 0 || M_i < 0) throw std::invalid_argument("Eq. (2): photon counts must be >= 0");
  double all = N_i + M_i;
  if (all == 0) return R_i;  // 0/0: no photon ever, no information (notes/equations.md)
  return R_i * std::sqrt((N_i + alpha * M_i) / all);  // Eq. (2)
}

double kz_area_ratio(int64_t i, double alpha) {
  check_alpha(alpha, "Eq. (13)");
  check_iteration(i, "Eq. (13)");
  return (double(i) + alpha) / (double(i) + 1);  // Eq. (13), squared
}

double kz_radius_update(double R_i, int64_t i, double alpha) {
  return R_i * std::sqrt(kz_area_ratio(i, alpha));  // Eq. (13)
}

double kz_radius_closed_form(double R_1, int64_t n, double alpha) {
  check_alpha(alpha, "Eq. (13)");
  check_iteration(n, "Eq. (13)");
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

double floor_radius(double R, double R_floor) { return std::max(R, R_floor); }

Rgb shared_flux_update(const Rgb& tau_i, const Rgb& phi_i, double R_next, double R_i) {
  if (!(R_i > 0)) throw std::logic_error("Eq. (4): R_i must be > 0 (the radius floor keeps it)");
  double ratio = R_next / R_i;
  return (tau_i + phi_i) * (ratio * ratio);  // Eq. (4)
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

void update_pixel_statistics(SppmPixelStats& s, double M_i, const Rgb& phi_i, FluxSum sum, RadiusRule rule,
                             int64_t i, double alpha, double R_floor) {
  check_iteration(i, "pixel statistics");
  if (!(R_floor > 0)) throw std::invalid_argument("pixel statistics: R_floor must be > 0");
  double N_next = accumulated_photon_count(s.N, M_i, alpha);  // Eq. (1)
  double R_next = rule == RadiusRule::kz ? kz_radius_update(s.R, i, alpha)           // Eq. (13)
                                         : ppm_radius_update(s.R, s.N, M_i, alpha);  // Eq. (2)
  R_next = floor_radius(R_next, R_floor);
  const bool chain = sum == FluxSum::chain;
  s.tau_uniform = shared_flux_update(s.tau_uniform, chain ? Rgb() : phi_i, R_next, s.R);  // Eq. (4)
  s.tau_chain = shared_flux_update(s.tau_chain, chain ? phi_i : Rgb(), R_next, s.R);      // Eq. (4)
  s.N = N_next;
  s.R = R_next;
}

}  // namespace ps
