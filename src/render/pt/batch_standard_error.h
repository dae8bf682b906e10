// The standard error of a path-traced pixel's mean, from independent batches
// of its own paths (notes/formats.md, "Standard error of path-traced
// pixels"). The spp paths of a pixel, in the order they are traced, fall
// into B = min(spp, 16) contiguous batches: batch b holds paths
// floor(b spp / B) to floor((b + 1) spp / B) - 1 (0-based), n_b of them,
// floor or ceil of spp / B. With the batch means m_b
// and the pixel mean m = sum_b n_b m_b / spp,
//   sigma^2 = sum_b n_b (m_b - m)^2 / ((B - 1) spp),
// the between-batch mean square over spp: unbiased for Var(m) whatever the
// paths' distribution, and for normal batch means sigma^2 (B - 1) spp /
// Var(path) is chi-square with B - 1 degrees of freedom. The batching only
// adds sums beside the pixel's: the paths, and so R, G, B, are unchanged.
#pragma once

#include <vector>

#include "math/rgb.h"

namespace ps {

// B for spp paths per pixel (16 at most); below 2 there is no estimate.
inline constexpr int kStandardErrorBatches = 16;
int standard_error_batches(int spp);

// The batch sums of one pixel, filled path by path.
struct PixelBatches {
  int spp = 0;
  std::vector<Rgb> sum;  // B entries, the radiance summed over each batch
};

// Empties `batches` for a pixel of spp paths (B = standard_error_batches(spp) >= 2).
void reset_batches(PixelBatches& batches, int spp);
// Adds path s's radiance L to its batch.
void add_path(PixelBatches& batches, int s, const Rgb& L);
// sigma per channel for the pixel mean `mean` (the sum of all spp paths / spp).
Rgb batch_standard_error(const PixelBatches& batches, const Rgb& mean);

}  // namespace ps
