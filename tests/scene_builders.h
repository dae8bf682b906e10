// Small scenes built in code for the analytic tests: quads, boxes and a
// look-at camera, with the same conventions as the glTF reader (front side
// = counter-clockwise winding).
#pragma once

#include <cmath>

#include "scene/scene.h"

namespace ps::testing {

inline uint32_t add_material(Scene& s, const Material& m) {
  s.materials.push_back(m);
  return uint32_t(s.materials.size() - 1);
}

inline void add_triangle(Scene& s, const Vec3& a, const Vec3& b, const Vec3& c, uint32_t material) {
  s.triangles.push_back(Triangle{{a, b, c}});
  s.material_of.push_back(material);
  s.degenerate.push_back(triangle_area(s.triangles.back()) > 0 ? 0 : 1);
}

// Quad a b c d (counter-clockwise seen from its front) as two triangles.
inline void add_quad(Scene& s, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, uint32_t material) {
  add_triangle(s, a, b, c, material);
  add_triangle(s, a, c, d, material);
}

// Axis-aligned box [lo, hi] whose six faces face inwards (a closed room).
inline void add_room(Scene& s, const Vec3& lo, const Vec3& hi, uint32_t material) {
  Vec3 p[8];
  for (int i = 0; i < 8; ++i) p[i] = Vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  add_quad(s, p[0], p[1], p[3], p[2], material);  // z = lo, facing +z
  add_quad(s, p[4], p[6], p[7], p[5], material);  // z = hi, facing -z
  add_quad(s, p[0], p[2], p[6], p[4], material);  // x = lo, facing +x
  add_quad(s, p[1], p[5], p[7], p[3], material);  // x = hi, facing -x
  add_quad(s, p[0], p[4], p[5], p[1], material);  // y = lo, facing +y
  add_quad(s, p[2], p[3], p[7], p[6], material);  // y = hi, facing -y
}

// Axis-aligned box [lo, hi] whose six faces face outwards (a closed solid:
// a glass block's outside is its front side).
inline void add_box(Scene& s, const Vec3& lo, const Vec3& hi, uint32_t material) {
  Vec3 p[8];
  for (int i = 0; i < 8; ++i) p[i] = Vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  add_quad(s, p[0], p[2], p[3], p[1], material);  // z = lo, facing -z
  add_quad(s, p[4], p[5], p[7], p[6], material);  // z = hi, facing +z
  add_quad(s, p[0], p[4], p[6], p[2], material);  // x = lo, facing -x
  add_quad(s, p[1], p[3], p[7], p[5], material);  // x = hi, facing +x
  add_quad(s, p[0], p[1], p[5], p[4], material);  // y = lo, facing -y
  add_quad(s, p[2], p[6], p[7], p[3], material);  // y = hi, facing +y
}

inline Camera look_at(const Vec3& eye, const Vec3& target, const Vec3& up_hint, Real yfov_degrees) {
  Camera c;
  c.position = eye;
  c.forward = normalize(target - eye);
  c.right = normalize(cross(c.forward, up_hint));
  c.up = cross(c.right, c.forward);
  c.yfov = yfov_degrees * kPi / 180;
  return c;
}

inline Material diffuse(double rho, Rgb emission = Rgb()) {
  Material m;
  m.kind = MaterialKind::Diffuse;
  m.albedo = Rgb(rho);
  m.emission = emission;
  return m;
}

inline Material mirror(const Rgb& reflectance) {
  Material m;
  m.kind = MaterialKind::Mirror;
  m.albedo = reflectance;
  return m;
}

inline Material glass(Real ior) {
  Material m;
  m.kind = MaterialKind::Glass;
  m.ior = ior;
  return m;
}

}  // namespace ps::testing
