#include "geometry/bvh_build.h"

#include <algorithm>
#include <array>
#include <utility>

namespace ps {
namespace {

// Centroid buckets of the binned SAH (pbrt uses 12).
constexpr int kBuckets = 12;
// Cost of visiting a node relative to one triangle test, in the SAH.
constexpr Real kTraversalCost = Real(1.0);
// Splits below this depth follow the SAH, which may cut off one triangle at
// a time; deeper ones halve the count, which adds at most 32 more levels
// for up to 2^32 triangles, so the depth stays under the traversal stack.
constexpr int kSahMaxDepth = kBvhStackSize - 34;

struct BuildItem {
  Aabb bounds;
  Vec3 centroid;
  uint32_t number;
};

// Bucket of a centroid coordinate c in [lo, lo + extent], extent > 0. The
// ratio is at most 1 since c <= lo + extent, so no overflow can occur.
int bucket_of(Real c, Real lo, Real extent) {
  int b = int(Real(kBuckets) * ((c - lo) / extent));
  return std::min(b, kBuckets - 1);
}

class Builder {
 public:
  Builder(std::vector<BuildItem>* items, std::vector<BvhNode>* nodes, bool block_leaves)
      : items_(*items),
        nodes_(*nodes),
        block_leaves_(block_leaves),
        max_leaf_(size_t(block_leaves ? kBvhMaxLeafTriangles : kBvhMaxScalarLeafTriangles)) {}

  // Builds the subtree over items [begin, end) into node `index`; an
  // interior node's two children take the next two free slots, side by side.
  void build(size_t begin, size_t end, int depth, uint32_t index) {
    Aabb bounds, centroids;
    for (size_t i = begin; i < end; ++i) {
      bounds.grow(items_[i].bounds);
      centroids.grow(items_[i].centroid);
    }
    size_t mid = choose_split(begin, end, bounds, centroids, depth);
    nodes_[index].bounds = bounds;
    if (mid == end) {
      nodes_[index].offset = uint32_t(begin);
      nodes_[index].count = uint16_t(end - begin);
      return;
    }
    uint32_t first = uint32_t(nodes_.size());
    nodes_.resize(nodes_.size() + 2);  // invalidates references into nodes_: indices only
    nodes_[index].offset = first;
    nodes_[index].count = 0;
    build(begin, mid, depth + 1, first);
    build(mid, end, depth + 1, first + 1);
  }

 private:
  // Reorders [begin, end) into two halves and returns where the second
  // starts, or returns `end` to make a leaf.
  size_t choose_split(size_t begin, size_t end, const Aabb& bounds, const Aabb& centroids, int depth) {
    size_t n = end - begin;
    if (n == 1) return end;
    int ax = max_dimension(centroids.extent());
    Real lo = centroids.lo()[ax];
    Real extent = centroids.hi()[ax] - lo;
    auto first = items_.begin() + std::ptrdiff_t(begin);
    auto last = items_.begin() + std::ptrdiff_t(end);

    // All centroids coincide: no plane separates them, and halving by index
    // at least keeps the leaves small (coincident triangles).
    if (!(extent > 0)) return n <= max_leaf_ ? end : begin + n / 2;

    if (depth >= kSahMaxDepth) {
      if (n <= max_leaf_) return end;
      size_t mid = begin + n / 2;
      std::nth_element(first, items_.begin() + std::ptrdiff_t(mid), last,
                       [ax](const BuildItem& a, const BuildItem& b) { return a.centroid[ax] < b.centroid[ax]; });
      return mid;
    }

    // Binned SAH: count and bound the triangles per centroid bucket, then
    // sweep the kBuckets - 1 planes between buckets.
    std::array<size_t, kBuckets> count{};
    std::array<Aabb, kBuckets> box{};
    for (auto it = first; it != last; ++it) {
      int b = bucket_of(it->centroid[ax], lo, extent);
      ++count[size_t(b)];
      box[size_t(b)].grow(it->bounds);
    }
    // Costs are kept multiplied by bounds.surface_area(): no division by a
    // zero area.
    std::array<Real, kBuckets - 1> below_cost{};
    Aabb below;
    size_t below_count = 0;
    for (int s = 0; s < kBuckets - 1; ++s) {
      below.grow(box[size_t(s)]);
      below_count += count[size_t(s)];
      below_cost[size_t(s)] = Real(below_count) * below.surface_area();
    }
    Aabb above;
    size_t above_count = 0;
    int best_plane = -1;
    Real best_cost = kInfinity;
    for (int s = kBuckets - 2; s >= 0; --s) {
      above.grow(box[size_t(s + 1)]);
      above_count += count[size_t(s + 1)];
      if (above_count == 0 || above_count == n) continue;  // one side empty: not a split
      Real cost = below_cost[size_t(s)] + Real(above_count) * above.surface_area();
      if (cost <= best_cost) {  // ties go to the lower plane: deterministic
        best_cost = cost;
        best_plane = s;
      }
    }
    // The smallest centroid lands in bucket 0 and the largest in the last,
    // so some plane always splits; the check only guards that reasoning.
    if (best_plane < 0) return n <= max_leaf_ ? end : begin + n / 2;

    Real area = bounds.surface_area();
    Real split_cost = kTraversalCost * area + best_cost;
    Real leaf_cost = Real(block_leaves_ ? (n + 3) / 4 : n) * area;
    if (n <= max_leaf_ && leaf_cost <= split_cost) return end;

    auto mid = std::partition(first, last, [&](const BuildItem& it) {
      return bucket_of(it.centroid[ax], lo, extent) <= best_plane;
    });
    return size_t(mid - items_.begin());
  }

  std::vector<BuildItem>& items_;
  std::vector<BvhNode>& nodes_;
  bool block_leaves_;  // leaves priced by blocks of 4 (build_bvh)
  size_t max_leaf_;
};

}  // namespace

BvhTree build_bvh(const std::vector<Triangle>& triangles, const std::vector<uint32_t>& numbers, bool block_leaves) {
  BvhTree tree;
  if (numbers.empty()) return tree;
  std::vector<BuildItem> items;
  items.reserve(numbers.size());
  for (uint32_t number : numbers) {
    BuildItem item;
    for (const Vec3& p : triangles[number].p) item.bounds.grow(p);
    item.centroid = item.bounds.center();
    item.number = number;
    items.push_back(item);
  }
  // A binary tree with leaves of at least one triangle has < 2n nodes.
  tree.nodes.reserve(2 * items.size());
  tree.nodes.resize(1);
  Builder builder(&items, &tree.nodes, block_leaves);
  builder.build(0, items.size(), 1, 0);
  tree.triangles.reserve(items.size());
  for (const BuildItem& item : items) tree.triangles.push_back(item.number);
  return tree;
}

int bvh_depth(const std::vector<BvhNode>& nodes) {
  if (nodes.empty()) return 0;
  int deepest = 0;
  std::vector<std::pair<uint32_t, int>> todo{{0u, 1}};
  while (!todo.empty()) {
    auto [index, depth] = todo.back();
    todo.pop_back();
    deepest = std::max(deepest, depth);
    const BvhNode& node = nodes[index];
    if (node.count == 0) {
      todo.push_back({node.offset, depth + 1});
      todo.push_back({node.offset + 1, depth + 1});
    }
  }
  return deepest;
}

}  // namespace ps
