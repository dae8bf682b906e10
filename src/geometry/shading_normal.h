// Shading normals: unit vertex normals per triangle corner (glTF NORMAL,
// world space), interpolated at a hit by its barycentrics (notes/design.md,
// "Shading normals"). The geometric normal Hit::ng still decides the side
// that was hit; the shading normal only enters the BSDF (render/bsdf.h).
#pragma once

#include <array>
#include <cmath>

#include "geometry/hit.h"
#include "math/vec3.h"

namespace ps {

// One triangle's corner normals, in the order of Triangle::p. All three
// zero: the triangle is shaded flat.
struct VertexNormals {
  std::array<Vec3, 3> n;

  bool flat() const { return length_squared(n[0]) == 0 && length_squared(n[1]) == 0 && length_squared(n[2]) == 0; }
};

// n_s = normalize(b0 n0 + b1 n1 + b2 n2); the geometric normal when the
// triangle is flat or the sum vanishes (opposed corner normals) or is not
// finite, so a hit always has a unit shading normal.
inline Vec3 interpolate_shading_normal(const VertexNormals& v, const Hit& hit) {
  if (v.flat()) return hit.ng;
  Vec3 n = v.n[0] * hit.b0 + v.n[1] * hit.b1 + v.n[2] * hit.b2;
  Real len = length(n);
  if (!(len > 0) || !std::isfinite(len)) return hit.ng;
  return n / len;
}

}  // namespace ps
