// Are two independent runs of one biased estimator (two SPPM runs with the
// same settings and other seeds) the same up to noise? Neither image carries
// a usable per-pixel standard error: an SPPM photon lands in every gather
// disc that holds it, so neighbouring pixels share their noise, and no test
// that treats pixels as independent is backed (notes/formats.md,
// "Noise-aware comparison"). What two independent runs of the same random
// procedure do give: A and B are exchangeable, so any statistic that changes
// sign when A and B are swapped is symmetric about 0.
//
// The image is cut into cells of kTileCell x kTileCell pixels (whole cells
// only, from the top-left); the kTileSize x kTileSize centre of each is a
// tile, so tiles are kTileGap pixels apart, twice the default gather radius
// of four pixel footprints: no photon reaches two tiles through one disc,
// and the tiles are independent up to the photon count of a pass being
// fixed (a weak negative correlation). Per tile, over its pixels and
// channels,
//   r_t = (sum b - sum a) / (sum |a| + sum |b|)  (tiles with both sums 0 left out),
// symmetric about 0 and independent across tiles, so with S = sum_t r_t the
// signs of the r_t are fair coins given their sizes: p_value is the share of
// kSignFlipDraws random sign vectors s with |sum s_t |r_t|| >= |S| (the
// observed one counted), an exact randomization test; z_shift =
// S / sqrt(sum r_t^2) is S in units of its standard deviation under the
// flips. The test sees a shift of many tiles the same way (a lamp 5 %
// brighter, a missing bounce), not a change confined to one tile.
#pragma once

#include <cstdint>

#include "image/image.h"

namespace ps {

inline constexpr int kTileSize = 16;
inline constexpr int kTileGap = 8;
inline constexpr int kTileCell = kTileSize + kTileGap;
inline constexpr int kSignFlipDraws = 100000;
// Below this many tiles no sign pattern reaches kFalseAlarmRate / 5.
inline constexpr int kMinimumTiles = 10;

struct TileSignTest {
  int tiles = 0;  // tiles in the test
  double z_shift = 0;
  double p_value = 1;
};

// Equal sizes and finite values are the caller's to check (compare_images).
TileSignTest tile_sign_test(const Image& a, const Image& b);

}  // namespace ps
