// Building the BVH's flat node array (pbrt-v3 section 4.3): binned SAH over
// triangle centroids; the root is node 0 and the two children of an
// interior node are stored side by side, at offset and offset + 1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/aabb.h"
#include "geometry/triangle.h"

namespace ps {

// 32 bytes: two nodes per 64-byte cache line. The build's output: the
// plain tier walks it (bvh_plain.h), the fast tier the wide tree collapsed
// from it (bvh_wide.h).
struct BvhNode {
  Aabb bounds;
  uint32_t offset = 0;  // leaf: first triangle (tree order); interior: index of the first child (the second follows)
  uint16_t count = 0;   // triangles in a leaf; 0 marks an interior node
  uint16_t unused = 0;
};
static_assert(sizeof(BvhNode) == 32, "BvhNode should stay 32 bytes");

// Leaves tested one triangle at a time (the scalar test) hold up to 4.
// Tested in blocks of 4 (triangle_intersect4.h), up to 8: two blocks, so
// that a large tree has far fewer nodes to load for the same triangle
// tests; larger leaves gained nothing more (notes/speed.md, "BVH").
constexpr int kBvhMaxLeafTriangles = 8;
constexpr int kBvhMaxScalarLeafTriangles = 4;

// Blocks of 4 pay only in trees of many triangles, whose nodes miss the
// caches, where fewer and larger leaves save node loads. In a small tree,
// which stays in cache, every block price the SAH was given (1 to 4 node
// visits) lost against scalar leaves, so trees below this size keep those
// (notes/speed.md, "BVH").
constexpr size_t kBvhBlockLeavesFrom = size_t(1) << 15;  // triangles

// The deepest tree the build makes (bvh_build.cpp) and the Bvh accepts;
// the traversal's stack holds kBvhWidth - 1 deferred children per level
// of it (bvh.cpp).
constexpr int kBvhStackSize = 64;

struct BvhTree {
  std::vector<BvhNode> nodes;       // empty when there is nothing to trace
  std::vector<uint32_t> triangles;  // triangle numbers in tree order (leaves index this)
};

// Builds over the triangles listed in `numbers` (indices into `triangles`;
// each must have a finite, nonzero normal: has_unit_normal). Deterministic:
// the same input gives the same tree. With block_leaves the SAH prices a
// leaf by its blocks of 4 triangles (a block costs one node visit however
// many lanes it uses) and allows kBvhMaxLeafTriangles; without, by its
// triangles, up to kBvhMaxScalarLeafTriangles.
BvhTree build_bvh(const std::vector<Triangle>& triangles, const std::vector<uint32_t>& numbers, bool block_leaves);

// Depth of the tree (a single leaf is depth 1); the traversal stack needs
// depth - 1 entries.
int bvh_depth(const std::vector<BvhNode>& nodes);

}  // namespace ps
