#include "hitpoints/hit_point_kdtree.h"

#include <algorithm>
#include <cmath>
#include <numeric>

// Why pruning never loses a point that in_ball() accepts: for p inside a
// node's bounds, the clamped point c = min(max(q, lo), hi) lies, per axis,
// between q and p, so |q.x - c.x| <= |q.x - p.x| exactly. Rounding is
// monotone, so the computed difference, its square and the sum of squares
// for c are each <= those for p, and r_j <= r_max gives r_j^2 <= r_max^2
// after rounding too. Hence in_ball(q, p, r_j) implies may_reach(q, node,
// r_max): the tree and brute force agree bit for bit, on the radius too.

namespace ps {

namespace {

bool valid_radius(Real r) { return r >= 0 && std::isfinite(r); }

}  // namespace

void HitPointKdTree::build(const std::vector<Vec3>& positions, const std::vector<Real>& radii) {
  if (positions.size() != radii.size())
    throw std::invalid_argument("hit point kd-tree: positions and radii differ in number");
  if (positions.size() >= size_t(UINT32_MAX))
    throw std::invalid_argument("hit point kd-tree: too many hit points for 32-bit indices");
  for (size_t j = 0; j < positions.size(); ++j) {
    if (!is_finite(positions[j]))
      throw std::invalid_argument("hit point kd-tree: hit point position is not finite");
    if (!valid_radius(radii[j]))
      throw std::invalid_argument("hit point kd-tree: radius must be finite and >= 0");
  }
  nodes_.clear();
  points_.clear();
  if (positions.empty()) return;
  // A tree of n points with leaves of >= kLeafSize / 2 points has fewer
  // than 4n / kLeafSize + 1 nodes.
  nodes_.reserve(4 * positions.size() / kLeafSize + 1);
  points_.reserve(positions.size());
  std::vector<uint32_t> order(positions.size());
  std::iota(order.begin(), order.end(), 0u);
  build_node(0, uint32_t(order.size()), order, positions, radii);
}

uint32_t HitPointKdTree::build_node(uint32_t begin, uint32_t end, std::vector<uint32_t>& order,
                                    const std::vector<Vec3>& positions,
                                    const std::vector<Real>& radii) {
  uint32_t n = uint32_t(nodes_.size());
  nodes_.emplace_back();
  Vec3 lo = positions[order[begin]], hi = lo;
  for (uint32_t k = begin + 1; k < end; ++k) {
    lo = min(lo, positions[order[k]]);
    hi = max(hi, positions[order[k]]);
  }
  nodes_[n].lo = lo;
  nodes_[n].hi = hi;

  if (end - begin <= kLeafSize) {
    // Points in hit point order, so the visiting order depends on the
    // input alone, not on how nth_element permuted them on the way.
    std::sort(order.begin() + begin, order.begin() + end);
    Real r_max = 0;
    nodes_[n].offset = uint32_t(points_.size());
    nodes_[n].count = end - begin;
    for (uint32_t k = begin; k < end; ++k) {
      uint32_t j = order[k];
      points_.push_back({positions[j], radii[j], j});
      r_max = std::max(r_max, radii[j]);
    }
    nodes_[n].r_max = r_max;
    return n;
  }

  // Median on the widest axis; equal coordinates are ordered by hit point
  // number, a strict total order, so each half is one definite set.
  int axis = max_dimension(hi - lo);
  uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](uint32_t a, uint32_t b) {
                     Real pa = positions[a][axis], pb = positions[b][axis];
                     return pa < pb || (pa == pb && a < b);
                   });
  uint32_t first = build_node(begin, mid, order, positions, radii);
  uint32_t second = build_node(mid, end, order, positions, radii);
  nodes_[n].offset = second;
  nodes_[n].count = 0;
  nodes_[n].r_max = std::max(nodes_[first].r_max, nodes_[second].r_max);
  return n;
}

}  // namespace ps
