// The fast tier's BVH nodes; the plain tier walks the binary tree itself
// (bvh_plain.h), with the same answers. The wide BVH the fast traversal
// walks (bvh.cpp): the binary SAH tree (bvh_build.h)
// collapsed into nodes of up to kBvhWidth children, each node holding its
// children's boxes structure-of-arrays, so that one SSE instruction works
// on the same coordinate of 4 boxes (bvh_wide_slab.h). A wide node tests
// all its children's boxes at once where the binary tree tests one box per
// node fetch: fewer, shallower steps, each a chain of dependent loads
// (Embree's reason for its 4- and 8-wide nodes). The boxes are the binary
// tree's own, so the conservative slab test keeps every guarantee.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/bvh_build.h"

namespace ps {

// 8 children, two SSE groups of 4: a shallower tree than 4 give, faster
// on every scene measured. 16 would make 512-byte nodes, mostly empty, for
// a gain on some scenes only: left out (notes/speed.md, "BVH").
constexpr int kBvhWidth = 8;
static_assert(kBvhWidth % 4 == 0, "the slab test works on groups of 4 SSE lanes");

// 256 bytes, four 64-byte cache lines (aligned, so never five).
struct alignas(64) BvhWideNode {
  // bounds[axis][side][child]: side 0 is the minimum, 1 the maximum, so the
  // slab test picks the near side of an axis by the ray's sign as an index
  // (as Aabb::corner). An unused slot holds the empty box (+inf, -inf).
  float bounds[3][2][kBvhWidth];
  uint32_t offset[kBvhWidth];  // interior child: its wide node index; leaf child: first triangle (tree order)
  uint16_t count[kBvhWidth];   // leaf child: its triangles; 0: an interior child
  uint32_t children = 0;       // used slots, the first `children` ones (1 only for a root that is a leaf)
};
static_assert(sizeof(BvhWideNode) == 256, "BvhWideNode should stay four cache lines");

// Collapses a binary tree (node 0 its root) into wide nodes, root at 0: a
// node's children are found by opening, again and again, the interior child
// of largest surface area (the one a random ray most likely enters, SAH's
// measure) until there are kBvhWidth or only leaves. Leaves and the
// triangle order are the binary tree's. Empty for an empty tree.
std::vector<BvhWideNode> collapse_bvh(const std::vector<BvhNode>& binary);

// Depth of the wide tree (the root alone is depth 1); at most the binary
// tree's, since every wide level takes up at least one binary level.
int bvh_wide_depth(const std::vector<BvhWideNode>& nodes);

}  // namespace ps
