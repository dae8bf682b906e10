// The low-pass median filter of Sections 3.1 and 3.2 ("we further smooth the
// map with a low-pass median filter"), over image-space maps with holes.
// The paper gives no window; notes/equations.md: 3x3 by default, configurable.
#pragma once

#include "maps/pixel_map.h"

namespace ps {

// The median of values [first, last), reordering them (std::nth_element,
// linear time). An even count n has two middle values; the median is their
// mean, the statistical definition: it is symmetric (the median of -x is
// minus the median of x) and lies between them. Computed as a/2 + b/2, which
// cannot overflow and, halving being exact (barring subnormals), equals
// (a + b)/2 rounded once.
// An empty range throws std::invalid_argument.
double median_in_place(double* first, double* last);

// Each valid pixel becomes the median of the valid pixels in the
// window x window square centred on it, the square truncated at the image
// borders (no padding: a corner pixel of a 3x3 filter sees 4 pixels).
// Invalid pixels are not inputs to any median and stay invalid (value 0):
// a pixel without a hit point has no importance to smooth.
// window must be odd and >= 1 (1 copies the map); otherwise, or when a
// valid pixel holds NaN or an infinity, std::invalid_argument: no map of
// Sections 3.1-3.3 can hold one except by a bug upstream, and a median
// with NaN has no order to take it from. So no output is ever NaN.
// One buffer of window^2 values is reused for every pixel.
PixelMap median_filter(const PixelMap& in, int window);

}  // namespace ps
