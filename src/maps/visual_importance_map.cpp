#include "maps/visual_importance_map.h"

#include <stdexcept>
#include <string>

#include "hitpoints/hit_point_kdtree.h"
#include "paper/importance_equations.h"

namespace ps {

PixelMap visual_importance_map(const std::vector<HitPoint>& hit_points, int width, int height, double d) {
  // Eq. (8)'s parameter check first, so a bad d is reported for any input.
  importance_density(0, d);
  PixelMap map(width, height);

  std::vector<Vec3> positions;
  std::vector<double> importance;  // I_j, Eqs. (6), (7)
  positions.reserve(hit_points.size());
  importance.reserve(hit_points.size());
  for (const HitPoint& hp : hit_points) {
    if (hp.pixel < 0 || size_t(hp.pixel) >= map.size())
      throw std::invalid_argument("visual importance map: hit point in pixel " + std::to_string(hp.pixel) +
                                  " outside the " + std::to_string(width) + " x " + std::to_string(height) +
                                  " image");
    if (map.valid[size_t(hp.pixel)])
      throw std::invalid_argument("visual importance map: two hit points in pixel " + std::to_string(hp.pixel));
    map.valid[size_t(hp.pixel)] = 1;
    positions.push_back(hp.p);
    importance.push_back(hit_point_importance(hp.beta));
  }

  // The tree's own radii play no part in a fixed-distance query.
  const HitPointKdTree tree(positions, std::vector<Real>(positions.size(), Real(0)));
  const Real search_radius = Real(d);
  for (size_t j = 0; j < hit_points.size(); ++j) {
    double sum = 0;
    tree.for_each_within(positions[j], search_radius, [&](uint32_t k) { sum += importance[k]; });
    map.value[size_t(hit_points[j].pixel)] = importance_density(sum, d);  // Eq. (8)
  }
  return map;
}

PixelMap clamp_importance_map(const PixelMap& raw, double lo, double hi) {
  check_pixel_map(raw, "importance clamp");
  check_clamp_bounds(lo, hi);
  const ValidRange range = valid_range(raw);
  PixelMap out(raw.width, raw.height);
  for (size_t i = 0; i < raw.size(); ++i) {
    if (!raw.valid[i]) continue;
    out.value[i] = clamped_normalized_importance(raw.value[i], range.min, range.max, lo, hi);
    out.valid[i] = 1;
  }
  return out;
}

}  // namespace ps
