// The 8-wide walk of the BVH: the same answers as bvh_plain.cpp's walk of
// the binary tree, bit for bit, in fewer node visits (why, and what it
// gave: notes/speed.md, "BVH").
#include "geometry/bvh.h"

#include <cmath>
#include <cstdint>
#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include "geometry/aabb.h"
#include "geometry/bvh_plain.h"
#include "geometry/bvh_wide_slab.h"
#include "geometry/triangle_intersect.h"
#include "geometry/triangle_intersect4.h"
#include "util/error.h"

namespace ps {

namespace {

bool traceable(const std::vector<Triangle>& triangles, const std::vector<uint8_t>& degenerate, size_t t) {
  bool flagged = t < degenerate.size() && degenerate[t] != 0;
  return !flagged && has_unit_normal(triangles[t]);
}

// A child waiting on the traversal stack: a wide node (count 0) or a leaf,
// with the entry distance its box test gave.
struct PendingChild {
  uint32_t offset;
  uint32_t count;
  float entry;
};

// A wide node visited pushes at most kBvhWidth children and one of them is
// taken up again, so the stack grows by at most kBvhWidth - 1 per level
// below the root (the constructor bounds the depth by kBvhStackSize).
constexpr int kWideStackSize = (kBvhWidth - 1) * kBvhStackSize + 1;

// Visits the leaves whose boxes the ray's [tmin, tmax] overlaps; `tmax`
// may shrink during the walk (it is re-read at every node). visit_leaf(first,
// count) returns true to stop. All boxes of a wide node are tested at once
// (wide_slab_test); the children hit are walked nearest entry first, the
// others deferred with their entry distance, which is compared again with
// the then current tmax when they are taken up (a child entered beyond it
// would fail its slab test now). Which children are visited first changes
// no answer (the tie rule of bvh_plain.h), only the time. `leaves` (the
// leaves' data, leaf_start) is read only to prefetch: a pushed child's
// first cache lines are requested when it is pushed, so that the loads of
// the node walked first overlap with those of its siblings.
template <class VisitLeaf>
void traverse(const std::vector<BvhWideNode>& nodes, const char* leaves, const Ray& ray,
              const Real& tmax, VisitLeaf visit_leaf) {
  if (nodes.empty()) return;
  const WideSlabRay slab(ray, pruning_tmin(ray.tmin));
  PendingChild stack[kWideStackSize];
  int size = 0;
  uint32_t current = 0;
  for (;;) {
    const BvhWideNode& node = nodes[current];
    float entry[kBvhWidth];
    int hit = wide_slab_test(node, slab, pruning_tmax(tmax), entry) & ((1 << node.children) - 1);
    // Push the children hit, sorted as they come so that the nearest is on
    // top (insertion sort: mostly 1 to 3 of them), so that the nearest
    // hit found first shrinks tmax for the rest.
    int base = size;
    for (int i = 0; i < kBvhWidth; ++i) {
      if ((hit >> i & 1) == 0) continue;
      PendingChild c{node.offset[i], node.count[i], entry[i]};
      if (c.count == 0)
        prefetch_lines(&nodes[c.offset], sizeof(BvhWideNode));
      else
        prefetch_line(leaves + size_t(c.offset) * sizeof(Triangle));
      int k = size++;
      while (k > base && stack[k - 1].entry < c.entry) {
        stack[k] = stack[k - 1];
        --k;
      }
      stack[k] = c;
    }
    // Take up children, nearest first, until the next wide node to open.
    for (;;) {
      if (size == 0) return;
      PendingChild c = stack[--size];
      if (c.entry > pruning_tmax(tmax)) continue;
      if (c.count == 0) {
        current = c.offset;
        break;
      }
      if (visit_leaf(c.offset, c.count)) return;
    }
  }
}

}  // namespace

Bvh::Bvh(const std::vector<Triangle>& triangles, const std::vector<uint8_t>& degenerate, Tier tier) : tier_(tier) {
  // The scene reader refuses more (gltf_reader.cpp), naming the file.
  if (triangles.size() > size_t(std::numeric_limits<int32_t>::max())) {
    throw RunError("BVH: more triangles than 32-bit triangle numbers can hold");
  }
  std::vector<uint32_t> numbers;
  numbers.reserve(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    if (traceable(triangles, degenerate, t)) numbers.push_back(uint32_t(t));
  }
  bool block_leaves = numbers.size() >= kBvhBlockLeavesFrom;
  BvhTree tree = build_bvh(triangles, numbers, block_leaves);
  nodes_ = collapse_bvh(tree.nodes);
  // The build bounds the depth (bvh_build.cpp); a violation would overrun the stack.
  if (bvh_wide_depth(nodes_) > kBvhStackSize) {
    throw RunError("BVH deeper than its traversal stack");
  }
  triangle_count_ = tree.triangles.size();
  if (tier == Tier::plain) {  // the wide tree is kept for node_count() alone
    binary_ = std::move(tree);
    scene_triangles_ = triangles;
    return;
  }
  if (!block_leaves) {
    for (uint32_t number : tree.triangles) {
      triangles_.push_back(triangles[number]);
      numbers_.push_back(int32_t(number));
      normals_.push_back(unit_normal(triangles[number]));
    }
    return;
  }
  // Every leaf starts a block of 4 (TriangleBlock4): the tree-order arrays
  // are padded to it, the leaf's unused lanes repeating its first triangle,
  // and the leaves' offsets moved to their padded start.
  std::vector<std::pair<uint32_t, uint32_t>> leaves;  // (first, count) in tree order
  for (const BvhWideNode& node : nodes_) {
    for (uint32_t i = 0; i < node.children; ++i) {
      if (node.count[i] != 0) leaves.emplace_back(node.offset[i], node.count[i]);
    }
  }
  std::sort(leaves.begin(), leaves.end());
  std::vector<uint32_t> padded_first(tree.triangles.size());
  for (const auto& [first, count] : leaves) {
    uint32_t start = uint32_t(triangles_.size());
    padded_first[first] = start;
    uint32_t padded = (count + 3) / 4 * 4;
    blocks_.resize(blocks_.size() + padded / 4);
    for (uint32_t i = 0; i < padded; ++i) {
      uint32_t number = tree.triangles[first + (i < count ? i : 0)];
      triangles_.push_back(triangles[number]);
      numbers_.push_back(int32_t(number));
      normals_.push_back(unit_normal(triangles[number]));
      set_lane(&blocks_[(start + i) / 4], int(i % 4), triangles[number]);
    }
  }
  for (BvhWideNode& node : nodes_) {
    for (uint32_t i = 0; i < node.children; ++i) {
      if (node.count[i] != 0) node.offset[i] = padded_first[node.offset[i]];
    }
  }
}

namespace {

static_assert(sizeof(TriangleBlock4) == 4 * sizeof(Triangle), "a block takes the room of its 4 triangles");

// Where the leaves' data starts (blocks of 4 if the tree has them).
inline const char* leaf_start(const std::vector<TriangleBlock4>& blocks, const std::vector<Triangle>& triangles) {
  if (blocks.empty()) return reinterpret_cast<const char*>(triangles.data());
  return reinterpret_cast<const char*>(blocks.data());
}

// The closest hit among the leaves, for rays with r.kz == kz: one triangle
// at a time in a tree without blocks (kBvhBlockLeavesFrom), a block of 4 at
// a time in a tree with them (kBlocks). All lanes of a block see the tmax
// of the block's start, which changes no answer: a lane beyond a hit found
// meanwhile loses to it in `closer_hit`.
template <int kz, bool kBlocks>
bool closest_hit(const std::vector<BvhWideNode>& nodes, const std::vector<TriangleBlock4>& blocks,
                 const std::vector<Triangle>& triangles, const std::vector<int32_t>& numbers, const Ray& ray,
                 const WatertightRay& wr, TriangleHit* best, uint32_t* best_index) {
  int32_t best_number = -1;
  Real tmax = ray.tmax;
  // Two walks, not one with a branch per leaf: the scalar trees' walk then
  // neither builds the 4-lane ray nor carries it in its closure, a cost
  // every short walk of a small scene would pay (notes/speed.md, "BVH").
  if constexpr (!kBlocks) {
    traverse(nodes, leaf_start(blocks, triangles), ray, tmax, [&](uint32_t first, uint32_t count) {
      for (uint32_t i = first; i < first + count; ++i) {
        TriangleHit h;
        if (intersect_triangle_along<kz>(wr, ray.tmin, tmax, triangles[i], &h) &&
            closer_hit(h, numbers[i], *best, best_number)) {
          *best = h;
          best_number = numbers[i];
          *best_index = i;
          tmax = h.t;
        }
      }
      return false;
    });
  } else {
    const WatertightRay4 wr4(wr);
    traverse(nodes, leaf_start(blocks, triangles), ray, tmax, [&](uint32_t first, uint32_t count) {
      for (uint32_t base = first; base < first + count; base += 4) {
        TriangleHit4 h4;
        int redo = 0;
        int hits = intersect_triangles4_along<kz>(wr4, ray.tmin, tmax, blocks[base / 4],
                                                  leaf_lanes(base, first, count), &h4, &redo);
        for (int j = 0; (hits | redo) >> j != 0; ++j) {
          TriangleHit h;
          if (hits >> j & 1) {
            h.t = h4.t[j];
            h.b0 = h4.b0[j];
            h.b1 = h4.b1[j];
            h.b2 = h4.b2[j];
          } else if ((redo >> j & 1) == 0 ||
                     !intersect_triangle_along<kz>(wr, ray.tmin, tmax, triangles[base + j], &h)) {
            continue;
          }
          uint32_t i = base + uint32_t(j);
          if (closer_hit(h, numbers[i], *best, best_number)) {
            *best = h;
            best_number = numbers[i];
            *best_index = i;
            tmax = h.t;
          }
        }
      }
      return false;
    });
  }
  return best_number >= 0;
}

template <int kz, bool kBlocks>
bool any_hit(const std::vector<BvhWideNode>& nodes, const std::vector<TriangleBlock4>& blocks,
             const std::vector<Triangle>& triangles, const Ray& ray, const WatertightRay& wr) {
  bool found = false;
  if constexpr (!kBlocks) {  // two walks, as closest_hit
    traverse(nodes, leaf_start(blocks, triangles), ray, ray.tmax, [&](uint32_t first, uint32_t count) {
      TriangleHit h;
      for (uint32_t i = first; i < first + count; ++i) {
        if (intersect_triangle_along<kz>(wr, ray.tmin, ray.tmax, triangles[i], &h)) return found = true;
      }
      return false;
    });
  } else {
    const WatertightRay4 wr4(wr);
    traverse(nodes, leaf_start(blocks, triangles), ray, ray.tmax, [&](uint32_t first, uint32_t count) {
      for (uint32_t base = first; base < first + count; base += 4) {
        TriangleHit4 h4;
        int redo = 0;
        if (intersect_triangles4_along<kz>(wr4, ray.tmin, ray.tmax, blocks[base / 4], leaf_lanes(base, first, count),
                                           &h4, &redo) != 0) {
          return found = true;
        }
        TriangleHit h;
        for (int j = 0; redo >> j != 0; ++j) {
          if ((redo >> j & 1) && intersect_triangle_along<kz>(wr, ray.tmin, ray.tmax, triangles[base + j], &h)) {
            return found = true;
          }
        }
      }
      return false;
    });
  }
  return found;
}

}  // namespace

bool Bvh::intersect_wide(const Ray& ray, Hit* hit) const {
  WatertightRay wr;
  if (!make_watertight_ray(ray, &wr)) return false;
  TriangleHit best;
  uint32_t i = 0;
  bool found;
  if (blocks_.empty()) {
    found = wr.kz == 0   ? closest_hit<0, false>(nodes_, blocks_, triangles_, numbers_, ray, wr, &best, &i)
            : wr.kz == 1 ? closest_hit<1, false>(nodes_, blocks_, triangles_, numbers_, ray, wr, &best, &i)
                         : closest_hit<2, false>(nodes_, blocks_, triangles_, numbers_, ray, wr, &best, &i);
  } else {
    found = wr.kz == 0   ? closest_hit<0, true>(nodes_, blocks_, triangles_, numbers_, ray, wr, &best, &i)
            : wr.kz == 1 ? closest_hit<1, true>(nodes_, blocks_, triangles_, numbers_, ray, wr, &best, &i)
                         : closest_hit<2, true>(nodes_, blocks_, triangles_, numbers_, ray, wr, &best, &i);
  }
  if (!found) return false;
  fill_hit(triangles_[i], normals_[i], numbers_[i], best, hit);
  return true;
}

bool Bvh::occluded_wide(const Ray& ray) const {
  WatertightRay wr;
  if (!make_watertight_ray(ray, &wr)) return false;
  if (blocks_.empty()) {
    return wr.kz == 0   ? any_hit<0, false>(nodes_, blocks_, triangles_, ray, wr)
           : wr.kz == 1 ? any_hit<1, false>(nodes_, blocks_, triangles_, ray, wr)
                        : any_hit<2, false>(nodes_, blocks_, triangles_, ray, wr);
  }
  return wr.kz == 0   ? any_hit<0, true>(nodes_, blocks_, triangles_, ray, wr)
         : wr.kz == 1 ? any_hit<1, true>(nodes_, blocks_, triangles_, ray, wr)
                      : any_hit<2, true>(nodes_, blocks_, triangles_, ray, wr);
}

bool intersect_brute_force(const std::vector<Triangle>& triangles, const std::vector<uint8_t>& degenerate,
                           const Ray& ray, Hit* hit) {
  WatertightRay wr;
  if (!make_watertight_ray(ray, &wr)) return false;
  TriangleHit best;
  int32_t best_number = -1;
  for (size_t t = 0; t < triangles.size(); ++t) {
    if (!traceable(triangles, degenerate, t)) continue;
    TriangleHit h;
    if (intersect_triangle(wr, ray.tmin, ray.tmax, triangles[t], &h) &&
        closer_hit(h, int32_t(t), best, best_number)) {
      best = h;
      best_number = int32_t(t);
    }
  }
  if (best_number < 0) return false;
  fill_hit(triangles[size_t(best_number)], best_number, best, hit);
  return true;
}

bool occluded_brute_force(const std::vector<Triangle>& triangles, const std::vector<uint8_t>& degenerate,
                          const Ray& ray) {
  WatertightRay wr;
  if (!make_watertight_ray(ray, &wr)) return false;
  TriangleHit h;
  for (size_t t = 0; t < triangles.size(); ++t) {
    if (traceable(triangles, degenerate, t) && intersect_triangle(wr, ray.tmin, ray.tmax, triangles[t], &h)) return true;
  }
  return false;
}

}  // namespace ps
