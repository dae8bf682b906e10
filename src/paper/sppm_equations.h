// The seed paper's SPPM statistics (Section 3, Eqs. (1)-(5); Section 4.3,
// Eq. (13)) and the standard SPPM radiance estimate, one small function per
// equation. Readings and degenerate cases: notes/equations.md, which also
// maps every equation to its function and its tests.
//
// Convention: "Eq. (n)" is the seed paper's numbering. Iterations are
// 1-based (i = 1 is the first pass), as in Knaus and Zwicker, so that
// Eq. (13) gives R_2 = R_1 sqrt((1 + alpha) / 2). alpha must lie in (0, 1];
// the paper uses 0.7, and alpha = 1 is the limit in which no radius shrinks.
// Everything is double: these are accumulators (math/real.h).
//
// Preconditions that only a programming error can break are checked and
// throw std::invalid_argument (a bad argument) or std::logic_error (a broken
// invariant of the sampler), so the tests can see them; only
// initial_radius, which sees the user's scene, throws InputError.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "math/rgb.h"
#include "math/vec3.h"

namespace ps {

// The preconditions of the equations below. Inline, as the equations are:
// the statistics update runs them once per pixel every iteration. The
// messages are made (and thrown) in the .cpp.
namespace sppm_checks {
[[noreturn]] void throw_alpha_outside(double alpha, const char* equation);
[[noreturn]] void throw_iteration_below_one(int64_t i, const char* equation);
// alpha in (0, 1]: outside it Eq. (1) would lose photons or Eq. (2) and
// Eq. (13) would grow the radius.
inline void check_alpha(double alpha, const char* equation) {
  if (!(alpha > 0 && alpha <= 1)) throw_alpha_outside(alpha, equation);
}
inline void check_iteration(int64_t i, const char* equation) {
  if (i < 1) throw_iteration_below_one(i, equation);
}
}  // namespace sppm_checks

// Eq. (1): N_{i+1}(S) = N_i(S) + alpha * M_i(x_i).
// N_i: the shared region's accumulated photon count; M_i: photons that
// landed within R_i(S) of this iteration's hit point x_i. M_i = 0 leaves N.
inline double accumulated_photon_count(double N_i, double M_i, double alpha) {
  sppm_checks::check_alpha(alpha, "Eq. (1)");
  return N_i + alpha * M_i;  // Eq. (1)
}

// Eq. (2), the PPM rule (Hachisuka et al. 2008), read as in notes/equations.md:
//   R_{i+1}(S) = R_i(S) * sqrt( (N_i(S) + alpha M_i) / (N_i(S) + M_i) ).
// Degenerate: N_i = M_i = 0 is 0/0; no photon, no information: the radius
// stays unchanged, so R_i is returned. N_i, M_i must be >= 0.
inline double ppm_radius_update(double R_i, double N_i, double M_i, double alpha) {
  sppm_checks::check_alpha(alpha, "Eq. (2)");
  if (N_i < 0 || M_i < 0) throw std::invalid_argument("Eq. (2): photon counts must be >= 0");
  double all = N_i + M_i;
  if (all == 0) return R_i;  // 0/0: no photon ever, no information (notes/equations.md)
  return R_i * std::sqrt((N_i + alpha * M_i) / all);  // Eq. (2)
}

// The area ratio of Eq. (13): R_{i+1}^2 / R_i^2 = (i + alpha) / (i + 1),
// independent of the photons ("the simpler iterative way" of [11]); it is
// also the factor Eq. (4) applies to tau under this rule. i >= 1.
inline double kz_area_ratio(int64_t i, double alpha) {
  sppm_checks::check_alpha(alpha, "Eq. (13)");
  sppm_checks::check_iteration(i, "Eq. (13)");
  return (double(i) + alpha) / (double(i) + 1);  // Eq. (13), squared
}

// Eq. (13) (Section 4.3, Knaus and Zwicker 2011):
//   R_{i+1} = R_i * sqrt( (i + alpha) / (i + 1) ), i the 1-based iteration.
// i < 1 throws std::invalid_argument.
inline double kz_radius_update(double R_i, int64_t i, double alpha) {
  return R_i * std::sqrt(kz_area_ratio(i, alpha));  // Eq. (13)
}

// R_n after n - 1 updates by Eq. (13) from R_1, computed without iterating:
//   R_n = R_1 * prod_{j=1}^{n-1} sqrt((j + alpha) / (j + 1))
//       = R_1 * sqrt( Gamma(n + alpha) / (Gamma(1 + alpha) Gamma(n + 1)) ).
// It decays like n^{-(1 - alpha)/2} and never reaches 0. n >= 1.
double kz_radius_closed_form(double R_1, int64_t n, double alpha);

// Radius floor (notes/equations.md, "Radius floor"; it keeps Eq. (4)'s
// R_i > 0), as a fraction of the initial radius R_0.
// 1e-6 never binds in a real run: Eq. (13) reaches R_0 * 1e-6 only after
// about 10^40 iterations (R_n / R_1 ~ n^{-0.15}), and the PPM rule shrinks
// no faster. Yet it keeps R^2 (and pi R^2 in the radiance estimate) far
// above float and double underflow for any scene with R_0 > 1e-13, so
// Eq. (4)'s ratio and the hit-point tree's squared radii stay defined.
constexpr double kRadiusFloorFraction = 1e-6;

// The positive lower bound of every gather radius of a run started at R_0.
// R_0 must be > 0 and finite.
double radius_floor(double R_0);
// max(R, floor): the radius clamped to the floor.
inline double floor_radius(double R, double R_floor) { return std::max(R, R_floor); }

// Eq. (3), one photon's term of the iteration flux under uniform photon
// shooting (F(P) = 1, Section 3):
//   phi_i(x_i, w_i) = sum_{p=1}^{M_i(x_i)} f_r(x_i, w_i, w_p) phi_p(x_p, w_p),
// the product taken per channel (a red surface reflects nothing of a green
// photon). The photons of one iteration arrive path by path, so the sum is
// accumulated as they are found (sppm/photon_gather.cpp: one term per
// photon within R_i of the hit point), each term multiplied there by the
// eye path's throughput up to x_i (HitPoint::beta).
inline Rgb uniform_photon_flux_contribution(const Rgb& f_r, const Rgb& phi_p) { return f_r * phi_p; }

// Eq. (5), one photon's term of the iteration flux for any photon sampling
// density F(P): Eq. (3)'s term divided by F(P),
//   f_r(x_i, w_i, w_p) * phi_p(x_p, w_p) / F(P),
// with the path's weight inv_F = 1 / F(P) (UPS: 1, which multiplies Eq.
// (3)'s term exactly; RAPT: the pass's visible uniform paths / all its
// uniform paths, applied to the pass's flux once the pass is over; the
// paper: f / (M(P) U(P))). One gather routine serves every method: the
// paper itself derives (5) as (3) with the omitted 1/F(P) written out.
// A chain state always has F(P) > 0 (notes/equations.md, Eq. (5)),
// so inv_F must be finite and > 0; anything else throws std::logic_error.
inline Rgb photon_flux_contribution(const Rgb& f_r, const Rgb& phi_p, double inv_F) {
  if (!(inv_F > 0) || !std::isfinite(inv_F))
    throw std::logic_error("Eq. (5): photon path weight 1/F(P) must be finite and > 0");
  return uniform_photon_flux_contribution(f_r, phi_p) * inv_F;
}

// Eq. (4): tau_{i+1}(S) = (tau_i(S) + phi_i) * (R_{i+1}(S) / R_i(S))^2,
// the ratio taken before squaring (notes/equations.md). R_i > 0 is required (the
// radius floor guarantees it); R_i <= 0 throws std::logic_error.
inline Rgb shared_flux_update(const Rgb& tau_i, const Rgb& phi_i, double R_next, double R_i) {
  if (!(R_i > 0)) throw std::logic_error("Eq. (4): R_i must be > 0 (the radius floor keeps it)");
  double ratio = R_next / R_i;
  return (tau_i + phi_i) * (ratio * ratio);  // Eq. (4)
}

// Standard SPPM radiance estimate (not numbered in the paper):
//   L(S) = tau(S) / (pi R(S)^2 N_paths),
// N_paths counting every recorded photon path, including those that hit
// nothing. R = 0 or N_paths = 0 (nothing gathered yet) gives black;
// negative values throw std::invalid_argument.
Rgb sppm_radiance(const Rgb& tau, double R, double N_paths);

// Initial gather radius R_0 (notes/equations.md, "Initial radius"): four pixel
// footprints, R_0 = 4 * (mean extent of the hit points' bounding box) /
// sqrt(pixels), the default of LuxRender's SPPM. It is also the fixed
// visibility radius r_vis of Section 4.3 and the d of Eq. (8).
// pixels < 1, or a negative or non-finite extent, throws
// std::invalid_argument. A box of zero mean extent (no hit point, or all
// hit points at one place) gives no scale and R_0 = 0 would make every
// estimate 0/0: that is the scene's and camera's fault, so it throws
// InputError (the caller prefixes the scene's file name, or avoids it with
// an explicit radius).
double initial_radius(const Vec3& bbox_extent, int64_t pixels);

// How the shared radius shrinks each iteration.
enum class RadiusRule {
  kz,   // Eq. (13), the paper's rule for rendering (Section 4.3)
  ppm,  // Eq. (2), implemented for comparison
};

// Which flux sum of a pixel an iteration's photons join. The paper's method
// pools its UPS passes (weight 1/F = 1, Eq. (3)) with its chain passes
// (weight 1/F up to a factor known only at display time, Eq. (5), (11)), so
// each kind of pass keeps its own tau, both shrunk by Eq. (4) with the one
// shared radius (notes/equations.md).
enum class FluxSum {
  uniform,  // a UPS pass
  chain,    // a chain pass (RAPT or the paper's method)
};

// One pixel's shared statistics over all iterations (pbrt's SPPMPixel, in
// the paper's symbols).
struct SppmPixelStats {
  double R = 0;     // R_i(S), shared radius: Eq. (2) or Eq. (13)
  double N = 0;     // N_i(S), accumulated photon count: Eq. (1)
  Rgb tau_uniform;  // tau_i(S) of the UPS passes: Eq. (4)
  Rgb tau_chain;    // tau_i(S) of the chain passes: Eq. (4), the same radii
};

// Applies iteration i's update (i 1-based) to s, given M_i (photons within
// s.R of this iteration's hit point) and phi_i (their Eq. (3)/(5) sum times
// the eye path's throughput), gathered by a pass of kind `sum`:
//   N by Eq. (1); R by Eq. (13) (kz) or Eq. (2) (ppm), then clamped to
//   R_floor; both flux sums by Eq. (4) with the new radius, phi_i added to
//   the one of its kind of pass.
// Under kz the radius shrinks every iteration whether or not photons
// arrived (Knaus-Zwicker: the radius sequence is fixed in advance). Under
// ppm, M_i = 0 leaves R unchanged (ratio N/N, or the 0/0 guard); under
// both, M_i = 0 leaves N unchanged. Requires s.R > 0, R_floor > 0, i >= 1.
inline void update_pixel_statistics(SppmPixelStats& s, double M_i, const Rgb& phi_i, FluxSum sum, RadiusRule rule,
                                    int64_t i, double alpha, double R_floor) {
  sppm_checks::check_iteration(i, "pixel statistics");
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

// The flux the radiance estimate divides (sppm_radiance's tau): the UPS
// passes' sum as it is, the chain passes' times chain_image_scale (RAPT:
// 1, each pass's flux already scaled by its own visible share, or with
// --rapt-share running the running share; the paper's method: f, Eq.
// (11); 0 while unknown or without a chain).
inline Rgb pooled_flux(const SppmPixelStats& s, double chain_image_scale) {
  return s.tau_uniform + s.tau_chain * chain_image_scale;
}

}  // namespace ps
