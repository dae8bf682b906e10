#include "scene/emitters.h"

#include <algorithm>

#include "geometry/triangle_intersect.h"
#include "geometry/triangle_sampling.h"
#include "math/sampling.h"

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
    table.normal.push_back(unit_normal(scene.triangles[t]));
    power.push_back(p);
    table.total_power += p;
  }
  double running = 0;
  for (double p : power) {
    table.pdf.push_back(p / table.total_power);
    table.pdf_area.push_back(table.pdf.back() / table.area[table.pdf.size() - 1]);
    running += p / table.total_power;
    table.cdf.push_back(running);
  }
  if (!table.cdf.empty()) table.cdf.back() = 1.0;
  return table;
}

}  // namespace ps

namespace ps {

EmitterPoint sample_emitter_point(const Scene& scene, const EmitterTable& table, double u_pick, Real u1, Real u2) {
  EmitterPoint e;
  e.entry = table.pick(u_pick);
  int32_t t = table.triangle[e.entry];
  const Triangle& tri = scene.triangles[size_t(t)];
  e.hit = sample_point_on_triangle(tri, table.normal[e.entry], t, u1, u2);
  e.pdf_area = table.pdf_area[e.entry];
  return e;
}

double emitter_pdf_area(const EmitterTable& table, int32_t triangle) {
  int32_t entry = table.entry_of[size_t(triangle)];
  return entry < 0 ? 0.0 : table.pdf_area[size_t(entry)];
}

}  // namespace ps
