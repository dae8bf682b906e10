#include "scene/emitters.h"

#include <algorithm>

namespace ps {

size_t EmitterTable::pick(double u) const {
  // First entry whose cdf exceeds u; entries with zero pdf are never chosen.
  auto it = std::upper_bound(cdf.begin(), cdf.end(), u);
  size_t i = size_t(it - cdf.begin());
  return std::min(i, cdf.size() - 1);
}

EmitterTable build_emitter_table(const Scene& scene) {
  EmitterTable table;
  table.entry_of.assign(scene.triangles.size(), -1);
  std::vector<double> power;
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    const Material& m = scene.materials[scene.material_of[t]];
    if (!m.is_emitter() || scene.degenerate[t]) continue;
    double area = triangle_area(scene.triangles[t]);
    double p = (m.emission * (kPiD * area * emitting_sides(m))).luminance();
    if (!(p > 0)) continue;  // a black-luminance emitter would never be chosen
    table.entry_of[t] = int32_t(table.triangle.size());
    table.triangle.push_back(int32_t(t));
    table.area.push_back(area);
    power.push_back(p);
    table.total_power += p;
  }
  double running = 0;
  for (double p : power) {
    table.pdf.push_back(p / table.total_power);
    running += p / table.total_power;
    table.cdf.push_back(running);
  }
  if (!table.cdf.empty()) table.cdf.back() = 1.0;
  return table;
}

}  // namespace ps
