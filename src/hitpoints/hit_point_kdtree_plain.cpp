// The plain build of the hit point kd-tree, the one to read first: each
// node splits its points at the median of the widest axis of their bounds
// with std::nth_element, recursively, as hit_point_kdtree.h describes. The
// fast build (hit_point_kdtree.cpp) makes the same tree, node for node.
//
// Why pruning never loses a point that in_ball() accepts: for p inside a
// node's bounds, the clamped point c = min(max(q, lo), hi) lies, per axis,
// between q and p, so |q.x - c.x| <= |q.x - p.x| exactly. Rounding is
// monotone, so the computed difference, its square and the sum of squares
// for c are each <= those for p, and r_j <= r_max gives r_j^2 <= r_max^2
// after rounding too. Hence in_ball(q, p, r_j) implies may_reach(q, node,
// r_max): the tree and brute force agree bit for bit, on the radius too.
#include <algorithm>
#include <numeric>

#include "hitpoints/hit_point_kdtree.h"

namespace ps {

void HitPointKdTree::build_by_median_splits() {
  std::vector<uint32_t> numbers(input_.size());
  std::iota(numbers.begin(), numbers.end(), 0u);  // input_[j] is hit point j
  if (!numbers.empty()) median_split_node(numbers.data(), numbers.data() + numbers.size());
}

uint32_t HitPointKdTree::median_split_node(uint32_t* first, uint32_t* last) {
  const uint32_t index = uint32_t(nodes_.size());
  nodes_.emplace_back();
  const uint32_t count = uint32_t(last - first);
  if (count <= kLeafSize) std::sort(first, last);  // a leaf keeps its points in hit point order
  Node node;
  node.lo = node.hi = input_[*first].p;
  for (const uint32_t* j = first; j != last; ++j) {
    node.lo = min(node.lo, input_[*j].p);
    node.hi = max(node.hi, input_[*j].p);
    node.r_max = std::max(node.r_max, input_[*j].r);
  }
  if (count <= kLeafSize) {
    // A leaf: its points are the next ones of points_.
    node.offset = uint32_t(points_.size());
    node.count = count;
    for (const uint32_t* j = first; j != last; ++j) points_.push_back(input_[*j]);
    nodes_[index] = node;
    return index;
  }
  // The median order on the widest axis: by coordinate, equal coordinates
  // by hit point number. A strict total order, so the first half is one
  // definite set of points, whatever the order they arrive in.
  const int axis = max_dimension(node.hi - node.lo);
  uint32_t* mid = first + count / 2;
  std::nth_element(first, mid, last, [&](uint32_t a, uint32_t b) {
    const Real ca = input_[a].p[axis], cb = input_[b].p[axis];
    return ca < cb || (ca == cb && a < b);
  });
  median_split_node(first, mid);  // the first child follows its parent
  node.offset = median_split_node(mid, last);
  node.count = 0;
  nodes_[index] = node;
  return index;
}

bool HitPointKdTree::same_tree_as(const HitPointKdTree& other) const {
  // Bounds compare by value: a zero's sign may differ between the builds
  // (min and max, or the ends of sorted orders), which no query can tell.
  auto same_node = [](const Node& a, const Node& b) {
    return a.lo == b.lo && a.hi == b.hi && a.r_max == b.r_max && a.offset == b.offset && a.count == b.count;
  };
  auto same_point = [](const Point& a, const Point& b) {
    return real_to_bits(a.p.x) == real_to_bits(b.p.x) && real_to_bits(a.p.y) == real_to_bits(b.p.y) &&
           real_to_bits(a.p.z) == real_to_bits(b.p.z) && real_to_bits(a.r) == real_to_bits(b.r) && a.index == b.index;
  };
  return std::equal(nodes_.begin(), nodes_.end(), other.nodes_.begin(), other.nodes_.end(), same_node) &&
         std::equal(points_.begin(), points_.end(), other.points_.begin(), other.points_.end(), same_point);
}

}  // namespace ps
