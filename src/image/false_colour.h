// Scalar maps (per-pixel radius, photon count, error: the paper's Fig. 2
// dumps) shown as colour through a perceptual colormap.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace ps {

// The colormap at t in [0, 1] (clamped), as LINEAR RGB: the published
// viridis colours are sRGB-encoded, so they are decoded here, and
// write_png_preview at exposure 0 shows the published colours.
void viridis_linear(double t, float rgb[3]);

// values and valid are row-major from the top-left, width * height each.
// Valid finite values map linearly from [min, max] of the valid finite
// entries onto viridis; invalid or non-finite entries are black; a constant
// map (max == min) is the ramp's middle colour everywhere it is valid. No
// output is ever NaN. Throws RunError when the vector sizes do not match.
Image false_colour(const std::vector<double>& values, int width, int height,
                   const std::vector<uint8_t>& valid);

}  // namespace ps
