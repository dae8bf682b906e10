// Scenes built in code for the geometry tests: closed meshes whose shared
// edges use the very same vertex floats (as an indexed glTF mesh does), a
// triangle soup, coincident copies and degenerate triangles.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "math/rng.h"
#include "scene/scene.h"

namespace ps {
namespace test {

// An indexed mesh: shared vertices are shared floats.
struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<uint32_t, 3>> faces;  // counter-clockwise seen from outside
};

inline Mesh make_box_mesh(const Vec3& lo, const Vec3& hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  }
  // Two triangles per face, wound so that the normal points out.
  const uint32_t quads[6][4] = {
      {0, 2, 3, 1},  // z = lo
      {4, 5, 7, 6},  // z = hi
      {0, 1, 5, 4},  // y = lo
      {2, 6, 7, 3},  // y = hi
      {0, 4, 6, 2},  // x = lo
      {1, 3, 7, 5},  // x = hi
  };
  for (const auto& q : quads) {
    m.faces.push_back({q[0], q[1], q[2]});
    m.faces.push_back({q[0], q[2], q[3]});
  }
  return m;
}

// Icosahedron subdivided `level` times, vertices pushed onto the unit sphere.
inline Mesh make_icosphere(int level) {
  Mesh m;
  const Real g = Real((1 + std::sqrt(5.0)) / 2);
  const Vec3 base[12] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                         {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (const Vec3& v : base) m.vertices.push_back(normalize(v));
  m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
    auto mid = [&](uint32_t a, uint32_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      m.vertices.push_back(normalize((m.vertices[a] + m.vertices[b]) * Real(0.5)));
      uint32_t index = uint32_t(m.vertices.size() - 1);
      midpoint[key] = index;
      return index;
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& f : m.faces) {
      uint32_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.faces = std::move(next);
  }
  return m;
}

// The mesh scaled by `scale`, then moved by `offset`.
inline Mesh transformed(Mesh m, Real scale, const Vec3& offset) {
  for (Vec3& v : m.vertices) v = v * scale + offset;
  return m;
}

inline void add_triangle(Scene* scene, const Vec3& a, const Vec3& b, const Vec3& c) {
  if (scene->materials.empty()) scene->materials.push_back(Material());
  Triangle t{{a, b, c}};
  scene->triangles.push_back(t);
  scene->material_of.push_back(0);
  scene->degenerate.push_back(triangle_area(t) == 0 ? 1 : 0);
}

inline void add_mesh(Scene* scene, const Mesh& m) {
  for (const auto& f : m.faces) add_triangle(scene, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]);
}

inline Scene scene_of(const Mesh& m) {
  Scene s;
  s.path = "synthetic";
  add_mesh(&s, m);
  return s;
}

inline Vec3 uniform_in_box(Rng& rng, const Vec3& lo, const Vec3& hi) {
  return {lo.x + (hi.x - lo.x) * rng.uniform(), lo.y + (hi.y - lo.y) * rng.uniform(),
          lo.z + (hi.z - lo.z) * rng.uniform()};
}

inline Vec3 uniform_on_sphere(Rng& rng) {
  Real z = 1 - 2 * rng.uniform();
  Real r = std::sqrt(std::max(Real(0), 1 - z * z));
  Real phi = 2 * kPi * rng.uniform();
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// `count` random triangles of size about `size` in [0,1]^3.
inline Scene make_triangle_soup(int count, Real size, uint64_t seed) {
  Rng rng(seed);
  Scene s;
  s.path = "soup";
  for (int i = 0; i < count; ++i) {
    Vec3 c = uniform_in_box(rng, {0, 0, 0}, {1, 1, 1});
    add_triangle(&s, c + uniform_on_sphere(rng) * size, c + uniform_on_sphere(rng) * size,
                 c + uniform_on_sphere(rng) * size);
  }
  return s;
}

}  // namespace test
}  // namespace ps
