// The scalar importance map M of Section 3.3 (the paper's Fig. 2 (e)):
// Eq. (10) per pixel, the visual importance V raised towards its maximum
// where the scale map S is large (few photons).
#pragma once

#include <vector>

#include "maps/pixel_map.h"

namespace ps {

// m_i = scalar_importance(v_i, v_max, s_i, s_min, s_max) on every valid
// pixel, v_max the largest v and s_min, s_max the extremes of S over the
// valid pixels; m_i lies in [v_i, v_max], and s_max == s_min gives M = V.
// visual is the clamped, filtered V. The two maps must be of one size and
// valid at the same pixels (both come from one eye pass's hit points);
// otherwise std::invalid_argument.
PixelMap scalar_importance_map(const PixelMap& visual, const PixelMap& scale);

// The m per pixel that the paper's chain samples by (F = M U / f, Section
// 3.3), from the scalar importance map M: a pixel with no hit point when
// the maps were built (its eye ray escaped, or died in a specular chain)
// may hold one in a later iteration, and gets the map's smallest m there,
// never 0, so F > 0 wherever a photon can contribute (a photon landing only
// near such hit points would otherwise never be sampled: bias). Every
// pixel gets at least that floor. A map without a valid pixel, or whose
// smallest m is not > 0 (only a clamp bound of 0 can give one), has floor 1.
// The map's sizes must agree (check_pixel_map).
std::vector<double> floored_scalar_importance(const PixelMap& scalar);

}  // namespace ps
