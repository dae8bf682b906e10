#include "scene/emitters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "geometry/triangle_intersect.h"
#include "geometry/triangle_sampling.h"
#include "math/sampling.h"
#include "util/error.h"

namespace ps {

size_t EmitterTable::pick(double u) const {
  // First entry whose cdf exceeds u; entries with zero pdf are never chosen.
  auto it = std::upper_bound(cdf.begin(), cdf.end(), u);
  size_t i = size_t(it - cdf.begin());
  return std::min(i, cdf.size() - 1);
}

bool has_float_area(const Triangle& t) {
  const Vec3 n = triangle_normal(t);
  const Real n2 = dot(n, n);  // as triangle_area computes it
  return n2 >= std::numeric_limits<Real>::min() && n2 <= std::numeric_limits<Real>::max();
}

namespace {

bool emits(const Scene& scene, size_t t) {
  return !scene.degenerate[t] && scene.materials[scene.material_of[t]].is_emitter();
}

// luminance(pi * A * L_e * sides), the table's selection weight.
double emitter_power(const Material& m, double area) {
  return (m.emission * (kPiD * area * emitting_sides(m))).luminance();
}

}  // namespace

EmitterTable build_emitter_table(const Scene& scene) {
  EmitterTable table;
  table.entry_of.assign(scene.triangles.size(), -1);
  std::vector<double> power;
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    if (!emits(scene, t) || !has_float_area(scene.triangles[t])) continue;
    const Material& m = scene.materials[scene.material_of[t]];
    double area = triangle_area(scene.triangles[t]);
    double p = emitter_power(m, area);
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

void check_emitters(const Scene& scene) {
  size_t emitting = 0;
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    if (!emits(scene, t)) continue;
    ++emitting;
    const Triangle& tri = scene.triangles[t];
    if (has_float_area(tri)) continue;
    const Vec3 n = triangle_normal(tri);
    const double area = 0.5 * std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z);
    char text[64];
    std::snprintf(text, sizeof text, "%.3g m^2", area);
    const bool small = area < 1;
    throw InputError(scene.path + ": triangle " + std::to_string(t) + " (material \"" +
                     scene.materials[scene.material_of[t]].name + "\") emits, but its area " + text + " is " +
                     (small ? "below 5.4e-20" : "above 9.2e18") +
                     " m^2, beyond what float computes (notes/formats.md, \"Scene scale\")");
  }
  if (emitting == 0)
    throw InputError(scene.path + ": no emitter: no material with a nonzero emissiveFactor is used by any triangle");
  if (build_emitter_table(scene).empty())
    throw InputError(scene.path + ": no emitter: the emitting triangles' power (emission x pi x area) is 0 in double: "
                                  "their emission is too faint to trace");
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
