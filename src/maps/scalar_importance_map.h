// The scalar importance map M of Section 3.3 (the paper's Fig. 2 (e)):
// Eq. (10) per pixel, the visual importance V raised towards its maximum
// where the scale map S is large (few photons).
#pragma once

#include "maps/pixel_map.h"

namespace ps {

// m_i = scalar_importance(v_i, v_max, s_i, s_min, s_max) on every valid
// pixel, v_max the largest v and s_min, s_max the extremes of S over the
// valid pixels; m_i lies in [v_i, v_max], and s_max == s_min gives M = V.
// visual is the clamped, filtered V. The two maps must be of one size and
// valid at the same pixels (both come from one eye pass's hit points);
// otherwise std::invalid_argument.
PixelMap scalar_importance_map(const PixelMap& visual, const PixelMap& scale);

}  // namespace ps
