// A triangle as every stage sees it: three world-space vertices, counter-
// clockwise on the front side. Its number is its index in the scene's list
// (notes/formats.md, "Rays and hits"); the BVH and the emitters refer to it by that.
#pragma once

#include <array>

#include "math/vec3.h"

namespace ps {

struct Triangle {
  std::array<Vec3, 3> p;  // world-space vertices, in the file's winding
};

// Unnormalized geometric normal cross(p1 - p0, p2 - p0): its direction is
// the front side (counter-clockwise winding), its length twice the area.
inline Vec3 triangle_normal(const Triangle& t) { return cross(t.p[1] - t.p[0], t.p[2] - t.p[0]); }
inline Real triangle_area(const Triangle& t) { return Real(0.5) * length(triangle_normal(t)); }

}  // namespace ps
