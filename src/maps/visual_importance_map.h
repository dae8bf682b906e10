// The visual importance map V of Section 3.1 (the paper's Fig. 2 (a), and
// after clamp and median filter Fig. 2 (b)): per pixel, the area density of
// visual importance, Eq. (8), around the pixel's hit point.
#pragma once

#include <cstdint>
#include <vector>

#include "hitpoints/hit_point.h"
#include "maps/pixel_map.h"

namespace ps {

// Eq. (8) per pixel, before any post-processing: pixel p's value is
//   I(x) = (1 / (pi d^2)) * sum of I_j over the hit points j within d of x,
// x the hit point of pixel p, I_j = hit_point_importance(beta_j) (Eqs. (6),
// (7)), d = R_0 (notes/equations.md). Neighbours are found in world space with
// HitPointKdTree::for_each_within (closed ball, distances in Real: d is
// rounded to Real for the search, the 1/(pi d^2) is in double); x counts
// itself. Pixels without a hit point are invalid.
// Throws std::invalid_argument when d is not finite and > 0 (Eq. (8)), a
// hit point's pixel lies outside width x height or two hit points claim one
// pixel (the eye pass leaves at most one per pixel), or a throughput is
// not finite and >= 0.
PixelMap visual_importance_map(const std::vector<HitPoint>& hit_points, int width, int height, double d);

// The clamp after Eq. (8) on every valid pixel (clamped_normalized_importance,
// v_min and v_max over the valid pixels; a constant map becomes hi). Invalid
// pixels stay invalid. Bounds as check_clamp_bounds.
PixelMap clamp_importance_map(const PixelMap& raw, double lo, double hi);

}  // namespace ps
