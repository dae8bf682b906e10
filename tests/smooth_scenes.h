// Scenes with shading normals for tests/test_shading_normals.cpp: a coarse
// icosphere (80 triangles at level 1) whose vertex normals point away from
// its centre, on a floor under a square area light.
#pragma once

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

}  // namespace ps::testing
