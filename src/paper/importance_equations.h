// The seed paper's map equations (Sections 3.1-3.3, Eqs. (6)-(10)) and the
// unnumbered steps between them (the clamp of the importance map, the photon
// density and its power law), one small function per formula. The maps in
// src/maps/ apply them pixel by pixel. Readings and degenerate cases:
// notes/equations.md, which also maps every equation to its function and
// its tests.
//
// Convention: "Eq. (n)" is the seed paper's numbering; everything is double.
// A bad parameter or an argument outside an equation's domain (only a
// programming error or a bad setting can produce one) throws
// std::invalid_argument naming the equation, so tests can see it.
#pragma once

#include "math/rgb.h"

namespace ps {

// Eq. (7), Section 3.1: the throughput of the eye path x = x_0 ... x_t,
//   T(x') = [ prod_{i=1}^{t-1} f_r(x_{i-1} -> x_i -> x_{i+1}) G(x_{i-1} <-> x_i) ] G(x_{t-1} <-> x_t),
// estimated as the eye ray is traced (sppm/eye_pass.cpp), one vertex at a
// time. T starts at 1, the empty product (W_e multiplies it in Eq. (6)).
// Where the ray scatters at x_i into a sampled direction w_i, T is
// multiplied by the sample's weight
//   f_r(x_{i-1} -> x_i -> x_{i+1}) |cos theta_i| / pdf(w_i)
// (render/bsdf.h's BsdfSample::weight; for mirror and glass the delta in
// f_r and pdf cancels): the solid-angle form of f_r G, in which the second
// cosine of each G and its 1 / |x_i - x_{i+1}|^2 cancel against the density
// of the next vertex; the last G(x_{t-1} <-> x_t) enters the same way.
// Every channel of T and of the weight must be finite and >= 0.
Rgb eye_path_throughput_scattered(const Rgb& T, const Rgb& scattering_weight);

// Eq. (7)'s estimate, continued: the Russian roulette of Section 3.1
// ("Russian Roulette is also applied to terminate eye rays with suitable
// probability") on the estimate of T: a path that survives with
// probability q carries T / q, so the expected
// throughput stays T (q * T / q + (1 - q) * 0). q must lie in (0, 1] (the
// division is guarded: q = 0 would kill every path, so none survives to
// be divided) and T be finite and >= 0; else std::invalid_argument.
Rgb eye_path_throughput_survived(const Rgb& T, double q);

// Eqs. (6)/(7), Section 3.1: the visual importance
//   I = integral over Omega of W_e(x_0 -> x_1) T(x') dmu(x),
// estimated with the one eye path of each hit point:
//   I_j = W_e(x_0 -> x_1) * T(x'),
// W_e the importance emitted along the eye ray (1 per ray in the paper),
// T(x') the eye path's throughput up to the hit point (Eq. (7): the product
// of f_r G along the path; its Monte Carlo estimate multiplies f_r |cos| / pdf
// per bounce and divides by each Russian roulette survival probability).
// The eye pass's HitPoint::beta is exactly that estimate of T (started at
// W_e = 1, specular bounces and roulette included), so the pass passes beta
// here with the default W_e = 1.
// The paper's importance is a scalar but the throughput is RGB: it is reduced
// by Rec. 709 luminance, the brightness an observer sees, so a hit point
// behind a red glass counts by how visible its light is, not by its
// brightest channel; it is also the scalar by which emitters are chosen
// (math/rgb.h), so importance and emitted power are weighed alike.
// W_e and every channel of the throughput must be finite and >= 0.
double hit_point_importance(const Rgb& throughput, double W_e = 1);

// Eq. (8), Section 3.1: the importance as an area density at hit point x,
//   I(x) = (1 / (pi d^2)) * sum_{j=1}^{K} I_j,
// importance_sum the sum of I_j over the K hit points within distance d of x
// (x itself included), d = R_0, the initial photon radius (notes/equations.md).
// d <= 0 or non-finite is a parameter error, reported as such, not an empty
// map (notes/equations.md, Eq. (8)): std::invalid_argument.
double importance_density(double importance_sum, double d);

// The clamp after Eq. (8) (Section 3.1, "clamped between a new bound (we use
// 10-85 % of the original range)"), read as in notes/equations.md:
//   v_n = (v - v_min) / (v_max - v_min), then clamped to [lo, hi],
// v_min, v_max the extremes of the map over its pixels with a hit point.
// Degenerate: v_max == v_min, a constant map: there is no range to normalize
// by, and every pixel is as important as the most important one, so it
// gets hi (what the pixel holding v_max gets in any other map). Under
// Eq. (10) a constant V makes M = V whatever S is, so this choice only
// fixes M's overall scale, which f (Eq. (11)) divides out.
// Requires v_min <= v <= v_max and valid bounds (check_clamp_bounds).
double clamped_normalized_importance(double v, double v_min, double v_max, double lo, double hi);
// The clamp's bounds, fractions of the range: 0 <= lo <= hi <= 1.
void check_clamp_bounds(double lo, double hi);

// The photon density map D (Section 3.2, notes/equations.md): per pixel, the
// photons accumulated at its hit point over the gather disc's area,
//   D = N / (pi R^2),
// N and R the pixel's SPPM statistics (Eqs. (1), (13)) after the UPS passes.
// N >= 0 and R > 0 (the radius floor keeps every R positive) are required.
double photon_density(double N, double R);

// The power law of Section 3.2 ("the exponent is 0.7"), on the density
// normalized by the map's largest value D_max:
//   D' = (D / D_max)^exponent, in [0, 1].
// Degenerate: D_max = 0 (no photon reached any visible point) gives 0: no
// photon, no information; the map reports it (photon_density_map.h).
// Requires 0 <= D <= D_max and a valid exponent (check_density_exponent).
double transformed_density(double D, double D_max, double exponent);
// The exponent must be finite and > 0 (0 would make every density 1).
void check_density_exponent(double exponent);

// Eq. (9)'s argument: r = rho / rho_mid, rho the pixel's (transformed,
// filtered) density, rho_mid the map's middle density (scale_map.h). The map
// handles rho_mid = 0 itself (S = 1 everywhere, notes/equations.md), so here
// rho >= 0 and rho_mid > 0, both finite, are required.
double density_ratio(double rho, double rho_mid);

// Eq. (9), Section 3.2: the scale value
//   s = 1                  if r > 1
//   s = exp(1 - r)         if delta < r <= 1
//   s = 1 + k exp(1 - r)   if r <= delta,
// delta and k user parameters (0.3 and 4 in the paper). s >= 1 everywhere
// and s = 1 exactly for r >= 1. Note the jump at r = delta (notes/equations.md):
// exp(0.7) = 2.0138 just above, 1 + 4 exp(0.7) = 9.0550 at delta.
// Requires r >= 0 finite and valid parameters (check_scale_parameters).
double scale_value(double r, double delta, double k);
// delta in (0, 1] (the middle branch needs delta < r <= 1) and k >= 0, finite.
void check_scale_parameters(double delta, double k);

// Eq. (10), Section 3.3: the scalar importance
//   m_i = v_i + (v_max - v_i) * (s_i - s_min) / (s_max - s_min),
// v the clamped, filtered visual importance map V, s the scale map S, v_max
// the largest v, s_min and s_max the extremes of S. The paper prints
// (s_i - 1); notes/equations.md reads it as (s_i - s_min): only then does m stay in
// [v_i, v_max] as the text claims, and both agree whenever s_min = 1, which
// every rho_mid reading of the scale map guarantees (scale_map.h).
// Degenerate: s_max == s_min (all pixels alike) is 0/0; m_i = v_i.
// The result is held to v_max against rounding, so m_i in [v_i, v_max] holds
// in floating point too.
// Requires v_i <= v_max and s_min <= s_i <= s_max.
double scalar_importance(double v_i, double v_max, double s_i, double s_min, double s_max);

}  // namespace ps
