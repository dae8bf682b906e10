// The plain walk of the BVH, the one to read first: the binary SAH tree of
// bvh_build.h, one node at a time, each box by the scalar slab test
// (aabb.h) and each triangle by the scalar watertight test
// (triangle_intersect.h). The default walk (bvh.cpp) visits the 8-wide
// collapse of the same tree with the same answers, bit for bit.
//
// Closest-hit tie rule: of two hits at the same t (a shared edge,
// coincident triangles) the lower triangle number wins. Every walk and the
// brute force use it, so their answers agree bit for bit whatever order
// they visit the triangles in.
//
// Box pruning margin: a triangle's computed t and its box's computed entry
// distance carry independent rounding errors, so a node whose entry lies a
// few ulps beyond the current closest t may still hold a hit at that very t
// (a tie) or just before it. Nodes are therefore pruned against [tmin, tmax]
// widened by this relative margin; the triangle test itself still applies
// the exact interval. 2^-10 exceeds the rounding error of t except for rays
// almost parallel to a surface.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/bvh_build.h"
#include "geometry/hit.h"
#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "geometry/triangle_intersect.h"

namespace ps {

constexpr Real kPruneMargin = Real(0x1p-10);

// The tie rule: whether hit h on triangle `number` beats the best so far
// (best_number < 0: none yet).
inline bool closer_hit(const TriangleHit& h, int32_t number, const TriangleHit& best, int32_t best_number) {
  return best_number < 0 || h.t < best.t || (h.t == best.t && number < best_number);
}

// The pruning interval of a ray's [tmin, tmax], widened by kPruneMargin.
inline Real pruning_tmin(Real tmin) { return tmin - std::abs(tmin) * kPruneMargin; }
inline Real pruning_tmax(Real tmax) { return tmax + tmax * kPruneMargin; }

// Closest hit with ray.tmin <= t <= ray.tmax over the tree's triangles
// (tree.triangles holds their numbers into `triangles`); fills *hit as
// Bvh::intersect does.
bool intersect_binary_bvh(const BvhTree& tree, const std::vector<Triangle>& triangles, const Ray& ray, Hit* hit);

// Any hit with ray.tmin <= t <= ray.tmax (shadow rays).
bool occluded_binary_bvh(const BvhTree& tree, const std::vector<Triangle>& triangles, const Ray& ray);

}  // namespace ps
