// The photon density map D of Section 3.2 (the paper's Fig. 2 (c)): the
// density of photons gathered at each pixel's hit point over the first
// uniform (UPS) passes, then compressed by a power law.
#pragma once

#include <cstdint>
#include <vector>

#include "maps/pixel_map.h"
#include "paper/sppm_equations.h"

namespace ps {

// D per pixel: photon_density(N, R) = N / (pi R^2) from the pixel's SPPM
// statistics (after the UPS passes), on the pixels flagged in
// has_hit_point (the visual importance map's validity: the same eye pass).
// stats and has_hit_point hold width * height entries; a flagged pixel
// needs N >= 0 and R > 0. Otherwise std::invalid_argument.
PixelMap photon_density_map(const std::vector<SppmPixelStats>& stats, const std::vector<uint8_t>& has_hit_point,
                            int width, int height);

struct TransformedDensity {
  PixelMap map;
  // D_max = 0 (or no valid pixel): no photon reached any visible point in
  // the UPS passes, the map is all 0 and carries no information.
  bool density_was_zero = false;
};

// D' = (D / D_max)^exponent on every valid pixel (transformed_density),
// D_max the largest D over the valid pixels. Exponent as
// check_density_exponent (0.7 in the paper).
TransformedDensity transform_density_map(const PixelMap& density, double exponent);

}  // namespace ps
