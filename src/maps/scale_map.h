// The scale map S of Section 3.2 (the paper's Fig. 2 (d)): Eq. (9) per
// pixel, larger where the photon density is low, so that Eq. (10) raises
// the importance of visible regions the photons hardly reach.
#pragma once

#include "maps/pixel_map.h"

namespace ps {

// Which "average density" rho_mid Eq. (9) divides by, over the valid pixels
// of the (transformed, filtered) density map. The paper says "the average
// density"; notes/equations.md reads it as the mean and offers the others.
enum class RhoMid {
  mean,       // sum / count (default)
  median,     // median_in_place: mean of the two middles for an even count
  mid_range,  // (min + max) / 2
};

// rho_mid of the valid pixels; 0 when none is valid. Every reading lies in
// [min, max] of the valid values (the mean is clamped there against
// rounding), so the densest pixel has r >= 1 and s = 1: S's minimum is
// exactly 1 whenever rho_mid > 0, and Eq. (10)'s printed (s_i - 1) and the
// s_min reading agree.
double middle_density(const PixelMap& density, RhoMid reading);

struct ScaleMap {
  PixelMap map;
  double rho_mid = 0;
  // rho_mid = 0 (no photon reached a visible point, or, under the median
  // reading, none reached most of them): r is undefined and S = 1 on every
  // valid pixel, so M = V (notes/equations.md, Eq. (9)). The caller warns.
  bool flat = false;
};

// s = scale_value(density / rho_mid, delta, k) (Eq. (9)) on every valid
// pixel; invalid pixels stay invalid. delta and k as check_scale_parameters
// (0.3 and 4 in the paper); valid densities must be finite and >= 0.
ScaleMap scale_map(const PixelMap& density, double delta, double k, RhoMid reading);

}  // namespace ps
