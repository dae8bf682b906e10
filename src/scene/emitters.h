// The scene's emitters as a table of emitting triangles, chosen in
// proportion to their power (the photon pass's u0, notes/equations.md
// "Primary sample space"; the path tracer's light choice).
//
// A diffuse emitter of radiance L_e and area A emits power pi * A * L_e per
// emitting side; luminance of that power is the selection weight.
#pragma once

#include <cstdint>
#include <vector>

#include "math/rgb.h"
#include "scene/scene.h"

namespace ps {

struct EmitterTable {
  std::vector<int32_t> triangle;   // scene triangle number of each emitter entry
  std::vector<double> area;        // its area A
  std::vector<double> pdf;         // probability p_l of choosing it
  std::vector<double> cdf;         // running sum of pdf, cdf.back() == 1
  std::vector<double> pdf_area;    // pdf / area: the density per unit area, divided once
  std::vector<Vec3> normal;        // its unit_normal, computed once (the same bits as per sample)
  std::vector<int32_t> entry_of;   // per scene triangle: its entry, or -1
  double total_power = 0;          // sum of luminance(pi * A * L_e * sides)

  bool empty() const { return triangle.empty(); }
  // Entry whose cdf interval holds u in [0,1).
  size_t pick(double u) const;
};

// Every non-degenerate triangle whose material emits a nonzero power and
// whose area float computes (has_float_area). Empty when none does.
EmitterTable build_emitter_table(const Scene& scene);

// Whether triangle_area's float arithmetic holds for t: |n|^2 (n =
// triangle_normal) is a normal float, so area >= 5.4e-20 m^2 (below, the
// area loses its bits, then is 0) and <= 9.2e18 m^2 (above, inf).
bool has_float_area(const Triangle& t);

// The one check of a scene's emitters, before any work (render,
// trace-photons): throws InputError("<path>: ...") naming the first
// emitting triangle without has_float_area, or, when the table would be
// empty, "no emitter: ..." (no material emits, or every emitting
// triangle's power underflows to 0).
void check_emitters(const Scene& scene);

// Sides an emitter radiates from: 1 (front only) or 2 (double-sided).
inline int emitting_sides(const Material& m) { return m.double_sided ? 2 : 1; }

}  // namespace ps

#include "geometry/hit.h"

namespace ps {

// Radiance leaving an emitter towards unit direction w (front side only,
// both sides when double-sided); black for non-emitters.
inline Rgb emitted_radiance(const Material& m, const Vec3& ng, const Vec3& w) {
  if (!m.is_emitter()) return Rgb();
  return (dot(ng, w) > 0 || m.double_sided) ? m.emission : Rgb();
}

// A point chosen on the emitters: entry by power with u_pick, position
// uniform on the triangle by area with u1 u2. Filled as a Hit (position,
// error bound, front normal) so rays can be spawned from it.
struct EmitterPoint {
  Hit hit;
  size_t entry = 0;
  double pdf_area = 0;  // p_l / A: density per unit area over all emitters
};
EmitterPoint sample_emitter_point(const Scene& scene, const EmitterTable& table, double u_pick, Real u1, Real u2);

// Density per unit area of choosing the point on emitter triangle t by
// sample_emitter_point; 0 when t does not emit.
double emitter_pdf_area(const EmitterTable& table, int32_t triangle);

}  // namespace ps
