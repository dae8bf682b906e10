#include "image/tile_sign_test.h"

#include <cmath>
#include <vector>

#include "math/wild_bootstrap.h"

namespace ps {

namespace {

std::vector<double> tile_differences(const Image& a, const Image& b) {
  std::vector<double> r;
  const int margin = kTileGap / 2;
  for (int cy = 0; cy + kTileCell <= a.height; cy += kTileCell) {
    for (int cx = 0; cx + kTileCell <= a.width; cx += kTileCell) {
      double sum_a = 0, sum_b = 0, size = 0;
      for (int y = cy + margin; y < cy + margin + kTileSize; ++y) {
        for (int x = cx + margin; x < cx + margin + kTileSize; ++x) {
          const float* pa = a.pixel(x, y);
          const float* pb = b.pixel(x, y);
          for (int c = 0; c < 3; ++c) {
            sum_a += pa[c];
            sum_b += pb[c];
            size += std::abs(double(pa[c])) + std::abs(double(pb[c]));
          }
        }
      }
      if (size > 0) r.push_back((sum_b - sum_a) / size);
    }
  }
  return r;
}

}  // namespace

TileSignTest tile_sign_test(const Image& a, const Image& b) {
  TileSignTest result;
  SelfNormalizedSum differences{tile_differences(a, b), true};
  result.tiles = int(differences.terms.size());
  result.z_shift = self_normalized_sum(differences.terms);
  if (result.z_shift == 0) return result;  // every tile equal, or no difference in sum
  result.p_value = wild_bootstrap_p_value(differences, kSignFlipDraws, BootstrapWeights::rademacher);
  return result;
}

}  // namespace ps
