#include "maps/photon_density_map.h"

#include <stdexcept>
#include <string>

#include "paper/importance_equations.h"

namespace ps {

PixelMap photon_density_map(const std::vector<SppmPixelStats>& stats, const std::vector<uint8_t>& has_hit_point,
                            int width, int height) {
  PixelMap map(width, height);
  if (stats.size() != map.size() || has_hit_point.size() != map.size())
    throw std::invalid_argument("photon density map: " + std::to_string(stats.size()) + " pixel statistics and " +
                                std::to_string(has_hit_point.size()) + " hit point flags for a " +
                                std::to_string(width) + " x " + std::to_string(height) + " image");
  for (size_t i = 0; i < map.size(); ++i) {
    if (!has_hit_point[i]) continue;
    map.value[i] = photon_density(stats[i].N, stats[i].R);
    map.valid[i] = 1;
  }
  return map;
}

TransformedDensity transform_density_map(const PixelMap& density, double exponent) {
  check_pixel_map(density, "density power law");
  check_density_exponent(exponent);
  const ValidRange range = valid_range(density);
  TransformedDensity out{PixelMap(density.width, density.height), range.count == 0 || range.max == 0};
  for (size_t i = 0; i < density.size(); ++i) {
    if (!density.valid[i]) continue;
    out.map.value[i] = transformed_density(density.value[i], range.max, exponent);
    out.map.valid[i] = 1;
  }
  return out;
}

}  // namespace ps
