// Bounding volume hierarchy over a list of triangles (hand-written, pbrt
// style): binned SAH build of a binary tree (bvh_build.h). The plain tier
// walks that tree one node at a time (bvh_plain.h: read it first); the
// fast tier, the default, walks it collapsed into an 8-wide tree
// (bvh_wide.h) whose child boxes are tested 4 at a time in SSE lanes,
// nearest child first (bvh.cpp). Both give the same hits, bit for bit.
// Degenerate triangles are left out; every other triangle keeps its number
// (its index in the list) in the hits.
//
// Left out are the triangles flagged in `degenerate` (the scene reader's
// Scene::degenerate) and those whose float normal is zero or not finite
// (no unit normal; has_unit_normal in geometry/triangle_intersect.h). Of
// two hits at the same t (a shared edge, coincident triangles) the lower
// triangle number wins, so the BVH and the brute force return the same hit
// bit for bit whatever the visiting order (bvh_plain.h).
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/bvh_build.h"
#include "geometry/bvh_plain.h"
#include "geometry/bvh_wide.h"
#include "geometry/hit.h"
#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "geometry/triangle_intersect4.h"
#include "util/tier.h"

namespace ps {

class Bvh {
 public:
  // Builds over the non-degenerate triangles; degenerate[t] != 0 leaves
  // triangle t out (the list may be shorter than the triangles: missing
  // entries count as 0). Positions are copied. The tier picks the walk
  // (util/tier.h); the trees are the same in both, node_count() too.
  Bvh(const std::vector<Triangle>& triangles, const std::vector<uint8_t>& degenerate, Tier tier = Tier::fast);

  // Closest hit with ray.tmin <= t <= ray.tmax; fills *hit (position,
  // error bound, unit geometric normal) and returns true, or returns false.
  // The tier is picked here, inline, so that each walk stays a function of
  // its own.
  bool intersect(const Ray& ray, Hit* hit) const {
    return tier_ == Tier::fast ? intersect_wide(ray, hit) : intersect_binary_bvh(binary_, scene_triangles_, ray, hit);
  }

  // Any hit with ray.tmin <= t <= ray.tmax (shadow rays: stops at the first).
  bool occluded(const Ray& ray) const {
    return tier_ == Tier::fast ? occluded_wide(ray) : occluded_binary_bvh(binary_, scene_triangles_, ray);
  }

  size_t node_count() const { return nodes_.size(); }  // wide nodes
  size_t triangle_count() const { return triangle_count_; }  // in the tree (degenerate ones excluded)
  Tier tier() const { return tier_; }

 private:
  // The fast tier's walks (bvh.cpp).
  bool intersect_wide(const Ray& ray, Hit* hit) const;
  bool occluded_wide(const Ray& ray) const;

  Tier tier_;
  // The fast tier's:
  std::vector<BvhWideNode> nodes_;  // the 8-wide tree the queries walk (kBvhWidth)
  // Tree order; in a tree of kBvhBlockLeavesFrom triangles or more, each
  // leaf padded to whole blocks of 4 (its first triangle repeated), a
  // leaf's triangle i of block b at index 4 b + i.
  std::vector<TriangleBlock4> blocks_;  // the leaves' positions, 4 lanes (empty: scalar leaves)
  std::vector<Triangle> triangles_;     // the same positions, one triangle each (scalar redo, fill_hit)
  std::vector<int32_t> numbers_;        // their triangle numbers
  std::vector<Vec3> normals_;           // their unit_normal, computed once (fill_hit)
  size_t triangle_count_ = 0;
  // The plain tier's: the binary tree and the triangles its leaves number
  // (after the fast tier's, which every query of that tier reads).
  BvhTree binary_;
  std::vector<Triangle> scene_triangles_;
};

// The same queries by testing every triangle: the tests' independent check.
bool intersect_brute_force(const std::vector<Triangle>& triangles, const std::vector<uint8_t>& degenerate,
                           const Ray& ray, Hit* hit);
bool occluded_brute_force(const std::vector<Triangle>& triangles, const std::vector<uint8_t>& degenerate,
                          const Ray& ray);

}  // namespace ps
