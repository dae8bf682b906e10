// Triangle meshes for the scene generator (scenes/README.md): rectangles,
// walls with a rectangular hole, boxes and an icosphere.
//
// glTF's front face is the counter-clockwise one (glTF 2.0, "Materials",
// doubleSided): every function here winds its triangles counter-clockwise
// as seen from the side the surface faces, because emitters emit from the
// front only. Neighbouring triangles meet on edges whose end points have
// bit-identical coordinates (no T-junctions), so rays find no cracks.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "math/vec3.h"

namespace ps {

struct TriangleMesh {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<uint16_t> indices;  // three per triangle
  std::vector<Vec3> normals;      // glTF NORMAL, one unit vector per position, or none (flat shading)

  size_t triangle_count() const { return indices.size() / 3; }
};

// The side an axis-aligned rectangle faces.
enum class Facing { PosX, NegX, PosY, NegY, PosZ, NegZ };

inline uint16_t add_vertex(TriangleMesh& mesh, const Vec3& p) {
  // 16-bit indices keep the files small; the scenes stay far below the limit.
  if (mesh.positions.size() >= 65535) throw std::length_error(mesh.name + ": more than 65535 vertices");
  mesh.positions.push_back(p);
  return uint16_t(mesh.positions.size() - 1);
}

inline void add_triangle(TriangleMesh& mesh, uint16_t a, uint16_t b, uint16_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// Quad a b c d, counter-clockwise seen from its front: triangles (a b c), (a c d).
inline void add_quad(TriangleMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  uint16_t ia = add_vertex(mesh, a), ib = add_vertex(mesh, b);
  uint16_t ic = add_vertex(mesh, c), id = add_vertex(mesh, d);
  add_triangle(mesh, ia, ib, ic);
  add_triangle(mesh, ia, ic, id);
}

// Point of the plane perpendicular to `facing` at `level`, from coordinates
// (u, v) along the two other axes in cyclic order (x: y z, y: z x, z: x y),
// so that u x v is the positive axis.
inline Vec3 plane_point(Facing facing, Real level, Real u, Real v) {
  switch (facing) {
    case Facing::PosX: case Facing::NegX: return {level, u, v};
    case Facing::PosY: case Facing::NegY: return {v, level, u};
    default: return {u, v, level};
  }
}

inline bool faces_positive(Facing facing) {
  return facing == Facing::PosX || facing == Facing::PosY || facing == Facing::PosZ;
}

// Corner loop of the rectangle [u0,u1] x [v0,v1], counter-clockwise seen
// from the side it faces.
inline std::array<Vec3, 4> rectangle_corners(Facing facing, Real level, Real u0, Real u1, Real v0, Real v1) {
  std::array<Vec3, 4> c = {plane_point(facing, level, u0, v0), plane_point(facing, level, u1, v0),
                           plane_point(facing, level, u1, v1), plane_point(facing, level, u0, v1)};
  if (!faces_positive(facing)) std::swap(c[1], c[3]);
  return c;
}

// Axis-aligned rectangle: two triangles.
inline void add_rectangle(TriangleMesh& mesh, Facing facing, Real level, Real u0, Real u1, Real v0, Real v1) {
  auto c = rectangle_corners(facing, level, u0, u1, v0, v1);
  add_quad(mesh, c[0], c[1], c[2], c[3]);
}

// Rectangle [u0,u1] x [v0,v1] with the hole [hu0,hu1] x [hv0,hv1] cut out,
// as four trapezoids, each from one outer edge to the matching hole edge.
// They share their corners exactly, so no T-junction can leak light. A hole
// touching an outer edge (a doorway at floor level) leaves that trapezoid
// out: it would have no area.
inline void add_rectangle_with_hole(TriangleMesh& mesh, Facing facing, Real level, Real u0, Real u1, Real v0,
                                    Real v1, Real hu0, Real hu1, Real hv0, Real hv1) {
  if (!(u0 <= hu0 && hu0 < hu1 && hu1 <= u1 && v0 <= hv0 && hv0 < hv1 && hv1 <= v1))
    throw std::invalid_argument(mesh.name + ": hole outside its wall");
  auto outer = rectangle_corners(facing, level, u0, u1, v0, v1);
  auto hole = rectangle_corners(facing, level, hu0, hu1, hv0, hv1);
  for (int i = 0; i < 4; ++i) {
    int j = (i + 1) % 4;
    // Both hole corners on the outer edge i-j: the trapezoid has no area.
    Vec3 e = outer[j] - outer[i];
    Vec3 to_hi = hole[i] - outer[i], to_hj = hole[j] - outer[i];
    if (length_squared(cross(e, to_hi)) == 0 && length_squared(cross(e, to_hj)) == 0) continue;
    // Outer edge i -> j runs counter-clockwise; the hole edge inside it runs
    // the same way, so (outer i, outer j, hole j, hole i) keeps the winding.
    uint16_t a = add_vertex(mesh, outer[i]), b = add_vertex(mesh, outer[j]);
    uint16_t c = add_vertex(mesh, hole[j]), d = add_vertex(mesh, hole[i]);
    if (outer[i] == hole[i]) {
      add_triangle(mesh, a, b, c);
    } else if (outer[j] == hole[j]) {
      add_triangle(mesh, a, b, d);
    } else {
      add_triangle(mesh, a, b, c);
      add_triangle(mesh, a, c, d);
    }
  }
}

// Axis-aligned box [lo, hi]; faces outward (a closed solid) or inward (a
// room seen from inside). Twelve triangles.
inline void add_box(TriangleMesh& mesh, const Vec3& lo, const Vec3& hi, bool outward = true) {
  auto face = [&](Facing out, Facing in, Real level, Real u0, Real u1, Real v0, Real v1) {
    add_rectangle(mesh, outward ? out : in, level, u0, u1, v0, v1);
  };
  face(Facing::NegX, Facing::PosX, lo.x, lo.y, hi.y, lo.z, hi.z);
  face(Facing::PosX, Facing::NegX, hi.x, lo.y, hi.y, lo.z, hi.z);
  face(Facing::NegY, Facing::PosY, lo.y, lo.z, hi.z, lo.x, hi.x);
  face(Facing::PosY, Facing::NegY, hi.y, lo.z, hi.z, lo.x, hi.x);
  face(Facing::NegZ, Facing::PosZ, lo.z, lo.x, hi.x, lo.y, hi.y);
  face(Facing::PosZ, Facing::NegZ, hi.z, lo.x, hi.x, lo.y, hi.y);
}

// Prism over a convex quadrilateral footprint on the floor (y = 0), corners
// (x, z) in either order, up to `height`: four sides and the top, facing
// outward. The bottom is left out: it rests on the floor and is never seen.
inline void add_block(TriangleMesh& mesh, std::array<std::array<Real, 2>, 4> footprint, Real height) {
  // Counter-clockwise seen from above (+y) means clockwise in the (x, z)
  // plane: the signed area x dz - z dx must be negative.
  Real twice_area = 0;
  for (int i = 0; i < 4; ++i) {
    const auto& p = footprint[size_t(i)];
    const auto& q = footprint[size_t((i + 1) % 4)];
    twice_area += p[0] * q[1] - q[0] * p[1];
  }
  if (twice_area > 0) std::swap(footprint[1], footprint[3]);
  auto bottom = [&](int i) { return Vec3(footprint[size_t(i)][0], 0, footprint[size_t(i)][1]); };
  auto top = [&](int i) { return Vec3(footprint[size_t(i)][0], height, footprint[size_t(i)][1]); };
  add_quad(mesh, top(0), top(1), top(2), top(3));
  for (int i = 0; i < 4; ++i) {
    int j = (i + 1) % 4;
    // Seen from outside, the footprint's edge i -> j runs left to right.
    add_quad(mesh, bottom(i), bottom(j), top(j), top(i));
  }
}

// Icosphere of `radius` about the origin: an icosahedron with its poles on
// the y axis (so it can rest on a vertex), each subdivision splitting every
// triangle into four, new vertices pushed onto the sphere. 20 * 4^n
// triangles, every one facing outward (a closed mesh, as glass needs).
inline void add_icosphere(TriangleMesh& mesh, double radius, int subdivisions) {
  // Unit icosahedron: poles at +-y, two rings of five at y = +-1/sqrt(5),
  // the lower ring turned by 36 degrees. Angles come from the exact
  // values cos/sin(k * 36 deg) via sqrt only, so the output is the same on
  // every platform.
  const double s5 = std::sqrt(5.0);
  const double ring_y = 1.0 / s5, ring_r = 2.0 / s5;
  const double c36 = (1.0 + s5) / 4.0, s36 = std::sqrt(10.0 - 2.0 * s5) / 4.0;
  const double c72 = (s5 - 1.0) / 4.0, s72 = std::sqrt(10.0 + 2.0 * s5) / 4.0;
  const double cos_k36[10] = {1, c36, c72, -c72, -c36, -1, -c36, -c72, c72, c36};
  const double sin_k36[10] = {0, s36, s72, s72, s36, 0, -s36, -s72, -s72, -s36};
  std::vector<std::array<double, 3>> v;
  v.push_back({0, 1, 0});
  for (int k = 0; k < 5; ++k) v.push_back({ring_r * cos_k36[2 * k], ring_y, ring_r * sin_k36[2 * k]});
  for (int k = 0; k < 5; ++k) v.push_back({ring_r * cos_k36[2 * k + 1], -ring_y, ring_r * sin_k36[2 * k + 1]});
  v.push_back({0, -1, 0});
  std::vector<std::array<int, 3>> faces;
  for (int k = 0; k < 5; ++k) {
    int u0 = 1 + k, u1 = 1 + (k + 1) % 5;  // upper ring
    int l0 = 6 + k, l1 = 6 + (k + 1) % 5;  // lower ring, l0 between u0 and u1
    faces.push_back({0, u0, u1});
    faces.push_back({u0, l0, u1});
    faces.push_back({u1, l0, l1});
    faces.push_back({11, l0, l1});
  }
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoint_of;
    auto midpoint = [&](int a, int b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = midpoint_of.find(key);
      if (it != midpoint_of.end()) return it->second;
      std::array<double, 3> m = {v[size_t(a)][0] + v[size_t(b)][0], v[size_t(a)][1] + v[size_t(b)][1],
                                 v[size_t(a)][2] + v[size_t(b)][2]};
      double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      v.push_back({m[0] / len, m[1] / len, m[2] / len});
      midpoint_of[key] = int(v.size() - 1);
      return int(v.size() - 1);
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& f : faces) {
      int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({ab, f[1], bc});
      finer.push_back({ca, bc, f[2]});
      finer.push_back({ab, bc, ca});
    }
    faces.swap(finer);
  }
  uint16_t first = uint16_t(mesh.positions.size());
  // A sphere: the shading normal at a vertex is its direction from the
  // centre (glTF NORMAL, written beside POSITION), so it renders smooth.
  if (mesh.normals.size() != mesh.positions.size())
    throw std::invalid_argument(mesh.name + ": an icosphere needs a mesh whose vertices all carry normals");
  for (const auto& p : v) {
    add_vertex(mesh, Vec3(Real(radius * p[0]), Real(radius * p[1]), Real(radius * p[2])));
    mesh.normals.push_back(Vec3(Real(p[0]), Real(p[1]), Real(p[2])));
  }
  for (const auto& f : faces) {
    // The rings above are listed without regard to winding: orient each
    // face outward, which on a convex mesh about the origin means its
    // normal points away from the centre.
    const auto &a = v[size_t(f[0])], &b = v[size_t(f[1])], &c = v[size_t(f[2])];
    double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    bool outward = n[0] * (a[0] + b[0] + c[0]) + n[1] * (a[1] + b[1] + c[1]) + n[2] * (a[2] + b[2] + c[2]) > 0;
    uint16_t i0 = uint16_t(first + f[0]), i1 = uint16_t(first + f[1]), i2 = uint16_t(first + f[2]);
    if (outward) add_triangle(mesh, i0, i1, i2);
    else add_triangle(mesh, i0, i2, i1);
  }
}

}  // namespace ps
