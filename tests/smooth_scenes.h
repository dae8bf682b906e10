// Scenes with shading normals for tests/test_shading_normals.cpp: a coarse
// icosphere (80 triangles at level 1) whose vertex normals point away from
// its centre, and a panel lit only by it.
#pragma once

#include <algorithm>

#include "scene_builders.h"
#include "synthetic_scenes.h"

namespace ps::testing {

// Adds the unit icosphere of `level`, scaled by radius and moved to
// centre, with material `material`; smooth: each corner's normal is its
// direction from the centre (scene.vertex_normals filled for every triangle).
inline void add_sphere(Scene& s, int level, Real radius, const Vec3& centre, uint32_t material, bool smooth) {
  test::Mesh m = test::make_icosphere(level);
  s.vertex_normals.resize(s.triangles.size());
  for (const auto& f : m.faces) {
    add_triangle(s, m.vertices[f[0]] * radius + centre, m.vertices[f[1]] * radius + centre,
                 m.vertices[f[2]] * radius + centre, material);
    VertexNormals vn;
    if (smooth) vn.n = {m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]};
    s.vertex_normals.push_back(vn);
  }
}

// Flat triangles added after add_sphere keep vertex_normals the triangles' size.
inline void pad_normals(Scene& s) {
  if (!s.vertex_normals.empty()) s.vertex_normals.resize(s.triangles.size());
}

// Quad a b c d (in order round it) wound so that its front faces `front`.
inline void add_facing_quad(Scene& s, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& front,
                            uint32_t material) {
  if (dot(cross(b - a, c - a), front) > 0) {
    add_quad(s, a, b, c, d, material);
  } else {
    add_quad(s, a, d, c, b, material);
  }
}

// The terminator scene: the icosphere of level 1 (80 triangles, smooth,
// radius 0.5, albedo 0.9) at the origin; a square lamp (half side 0.07,
// L_e = 12) that lights facet `face` at grazing incidence (22 degrees above
// its plane at its centroid) from beyond its edge opposite corner `corner`; and a diffuse panel
// (albedo 0.5, 0.7 x 0.7) parallel to that facet, `gap` in front of it,
// facing it, its upper edge level with the facet's. The lamp lies behind the
// panel's plane, so the panel's lit side sees no lamp: all its light has
// scattered at the sphere, much of it at the facets the terminator crosses
// (lit by n_g, dark by n_s). The camera looks up the slot between the
// sphere and the panel from below.
// Frame: `centre`, `n` the facet's centroid and normal; `up` from the corner
// across the facet towards the lamp; `side` = n x up; the panel spans
// up in [top - 0.7, top], side in [-0.35, 0.35], at n = gap.
struct TerminatorScene {
  Scene scene;
  Camera camera;
  Vec3 centre, n, up, side;
  Real top = 0, gap = 0;
  static constexpr Real kPanelLength = Real(0.7), kPanelHalfWidth = Real(0.35);
  uint32_t panel = 0;
};

inline TerminatorScene terminator_scene(int face = 3, int corner = 0, Real gap = Real(0.1)) {
  TerminatorScene t;
  Scene& s = t.scene;
  t.gap = gap;
  t.panel = add_material(s, diffuse(0.5));
  uint32_t ball = add_material(s, diffuse(0.9));
  uint32_t lamp = add_material(s, diffuse(0.0, Rgb(12.0)));
  const Real r = Real(0.5);
  add_sphere(s, 1, r, Vec3(0, 0, 0), ball, true);
  const auto& f = s.triangles[size_t(face)].p;
  t.n = normalize(cross(f[1] - f[0], f[2] - f[0]));
  t.centre = (f[0] + f[1] + f[2]) / Real(3);
  Vec3 v = f[size_t(corner)] - t.centre;
  t.up = -normalize(v - t.n * dot(v, t.n));
  t.side = cross(t.n, t.up);
  t.top = std::max({dot(f[0] - t.centre, t.up), dot(f[1] - t.centre, t.up), dot(f[2] - t.centre, t.up)});
  const Vec3 o = t.centre + t.n * gap;
  const Real L = TerminatorScene::kPanelLength, W = TerminatorScene::kPanelHalfWidth;
  add_facing_quad(s, o + t.up * (t.top - L) - t.side * W, o + t.up * (t.top - L) + t.side * W,
                  o + t.up * t.top + t.side * W, o + t.up * t.top - t.side * W, -t.n, t.panel);
  const Vec3 lc = t.centre + t.up * Real(0.5) + t.n * (gap + Real(0.1));
  const Vec3 ln = normalize(t.centre - lc);
  const Vec3 t1 = normalize(cross(ln, t.side)), t2 = cross(t1, ln);
  const Real h = Real(0.07);
  add_facing_quad(s, lc - t1 * h - t2 * h, lc - t1 * h + t2 * h, lc + t1 * h + t2 * h, lc + t1 * h - t2 * h, ln, lamp);
  pad_normals(s);
  t.camera = look_at(t.centre - t.n * Real(0.7) - t.up * Real(1.3), o + t.up * (t.top - L / 2), t.up, 50);
  return t;
}

}  // namespace ps::testing
