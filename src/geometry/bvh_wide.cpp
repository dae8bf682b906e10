// The fast tier's collapse of the binary tree into wide nodes (bvh_wide.h);
// the plain tier walks the binary tree as it is (bvh_plain.cpp).
#include "geometry/bvh_wide.h"

#include <algorithm>
#include <utility>

namespace ps {
namespace {

class Collapser {
 public:
  Collapser(const std::vector<BvhNode>& binary, std::vector<BvhWideNode>* wide) : binary_(binary), wide_(*wide) {}

  // Fills wide node `index` from binary node `b`, then its interior
  // children, which take consecutive slots (siblings side by side in memory).
  void build(uint32_t b, uint32_t index) {
    uint32_t slot[kBvhWidth];
    int n = gather_children(b, slot);
    uint32_t first_interior = uint32_t(wide_.size());
    int interior = 0;
    for (int i = 0; i < n; ++i) interior += binary_[slot[i]].count == 0 ? 1 : 0;
    wide_.resize(wide_.size() + size_t(interior));  // invalidates references into wide_: indices only
    BvhWideNode& node = wide_[index];
    node.children = uint32_t(n);
    uint32_t next = first_interior;
    for (int i = 0; i < kBvhWidth; ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        node.bounds[axis][0][i] = i < n ? binary_[slot[i]].bounds.lo()[axis] : kInfinity;
        node.bounds[axis][1][i] = i < n ? binary_[slot[i]].bounds.hi()[axis] : -kInfinity;
      }
      const BvhNode* child = i < n ? &binary_[slot[i]] : nullptr;
      bool leaf = child != nullptr && child->count > 0;
      node.offset[i] = child == nullptr ? 0 : leaf ? child->offset : next++;
      node.count[i] = leaf ? child->count : 0;
    }
    for (int i = 0, k = 0; i < n; ++i) {
      if (binary_[slot[i]].count == 0) build(slot[i], first_interior + uint32_t(k++));
    }
  }

 private:
  // The binary nodes that become the children of the wide node for binary
  // node b; returns how many. A leaf b is its own one child (a root leaf).
  int gather_children(uint32_t b, uint32_t* slot) const {
    if (binary_[b].count > 0) {
      slot[0] = b;
      return 1;
    }
    int n = 0;
    slot[n++] = binary_[b].offset;
    slot[n++] = binary_[b].offset + 1;
    while (n < kBvhWidth) {
      int widest = -1;
      Real widest_area = -1;
      for (int i = 0; i < n; ++i) {
        const BvhNode& c = binary_[slot[i]];
        Real area = c.bounds.surface_area();
        if (c.count == 0 && area > widest_area) {  // ties to the first: deterministic
          widest = i;
          widest_area = area;
        }
      }
      if (widest < 0) break;  // only leaves left
      uint32_t opened = slot[widest];
      slot[widest] = binary_[opened].offset;
      slot[n++] = binary_[opened].offset + 1;
    }
    return n;
  }

  const std::vector<BvhNode>& binary_;
  std::vector<BvhWideNode>& wide_;
};

}  // namespace

std::vector<BvhWideNode> collapse_bvh(const std::vector<BvhNode>& binary) {
  std::vector<BvhWideNode> wide;
  if (binary.empty()) return wide;
  // Every wide node stands for a binary interior node of its own (the one
  // it opens; a root leaf aside), and a binary tree of m nodes has
  // (m - 1) / 2 interior ones.
  wide.reserve(binary.size() / 2 + 1);
  wide.resize(1);
  Collapser(binary, &wide).build(0, 0);
  return wide;
}

int bvh_wide_depth(const std::vector<BvhWideNode>& nodes) {
  if (nodes.empty()) return 0;
  int deepest = 0;
  std::vector<std::pair<uint32_t, int>> todo{{0u, 1}};
  while (!todo.empty()) {
    auto [index, depth] = todo.back();
    todo.pop_back();
    deepest = std::max(deepest, depth);
    const BvhWideNode& node = nodes[index];
    for (uint32_t i = 0; i < node.children; ++i) {
      if (node.count[i] == 0) todo.push_back({node.offset[i], depth + 1});
    }
  }
  return deepest;
}

}  // namespace ps
