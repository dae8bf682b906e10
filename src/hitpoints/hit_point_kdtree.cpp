#include "hitpoints/hit_point_kdtree.h"

#include <algorithm>
#include <cmath>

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
  // The points are partitioned in place, in points_ itself: a subtree's
  // points are one contiguous range at every stage of the build.
  points_.resize(positions.size());
  for (size_t j = 0; j < positions.size(); ++j) points_[j] = {positions[j], radii[j], uint32_t(j)};
  build_node(0, uint32_t(points_.size()));
}

namespace {

// The strict total order of the median split on one axis: by coordinate,
// equal coordinates by hit point number, so each half is one definite set.
template <typename Point>
struct AxisOrder {
  Real Vec3::*coordinate;
  bool operator()(const Point& a, const Point& b) const {
    Real pa = a.p.*coordinate, pb = b.p.*coordinate;
    return pa < pb || (pa == pb && a.index < b.index);
  }
};

constexpr Real Vec3::*kCoordinates[3] = {&Vec3::x, &Vec3::y, &Vec3::z};

}  // namespace

uint32_t HitPointKdTree::build_node(uint32_t begin, uint32_t end) {
  uint32_t n = uint32_t(nodes_.size());
  nodes_.emplace_back();
  auto first_point = points_.begin() + begin, last_point = points_.begin() + end;
  Vec3 lo = first_point->p, hi = lo;
  Real r_max = 0;
  for (auto it = first_point; it != last_point; ++it) {
    lo = min(lo, it->p);
    hi = max(hi, it->p);
    r_max = std::max(r_max, it->r);
  }
  nodes_[n].lo = lo;
  nodes_[n].hi = hi;
  nodes_[n].r_max = r_max;

  if (end - begin <= kLeafSize) {
    // Points in hit point order, so the visiting order depends on the
    // input alone, not on how nth_element permuted them on the way.
    std::sort(first_point, last_point, [](const Point& a, const Point& b) { return a.index < b.index; });
    nodes_[n].offset = begin;
    nodes_[n].count = end - begin;
    return n;
  }

  // Median on the widest axis.
  uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(first_point, points_.begin() + mid, last_point,
                   AxisOrder<Point>{kCoordinates[max_dimension(hi - lo)]});
  build_node(begin, mid);
  uint32_t second = build_node(mid, end);
  nodes_[n].offset = second;
  nodes_[n].count = 0;
  return n;
}

}  // namespace ps
