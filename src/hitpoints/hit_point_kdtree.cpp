// The fast build of the hit point kd-tree: the same tree as
// hit_point_kdtree_plain.cpp's median splits, node for node, without
// comparing points (why: notes/speed.md, "Hit point kd-tree").
//
// The build sorts the points once per axis (a stable radix sort of the
// coordinates' bits in hit point order) and keeps each subtree's points in
// all three orders: a node's bounds are the ends of its ranges, its median
// split is the first half of one range, and the other two are split by a
// stable partition. A node whose halves are leaves splits no order: the
// leaves are marked, their points placed in one pass in hit point order
// (no sort per leaf), and their bounds and r_max taken from those points.
#include "hitpoints/hit_point_kdtree.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ps {

namespace {

bool valid_radius(Real r) { return r >= 0 && std::isfinite(r); }

}  // namespace

void HitPointKdTree::build(const std::vector<Vec3>& positions, const std::vector<Real>& radii, Tier tier) {
  if (positions.size() != radii.size()) {
    nodes_.clear();
    points_.clear();
    throw std::invalid_argument("hit point kd-tree: positions and radii differ in number");
  }
  build(
      positions.size(), [&](size_t j) { return positions[j]; }, [&](size_t j) { return radii[j]; }, tier);
}

void HitPointKdTree::start_build(size_t n) {
  nodes_.clear();
  points_.clear();
  input_.clear();
  if (n >= size_t(UINT32_MAX))
    throw std::invalid_argument("hit point kd-tree: too many hit points for 32-bit indices");
  input_.reserve(n);
}

void HitPointKdTree::add_point(uint32_t j, const Vec3& p, Real r) {
  if (!is_finite(p) || !valid_radius(r)) {
    input_.clear();
    throw std::invalid_argument(!is_finite(p) ? "hit point kd-tree: hit point position is not finite"
                                              : "hit point kd-tree: radius must be finite and >= 0");
  }
  // Filled in place: a Point made on the stack and copied was read back by
  // a load wider than its stores (a stall per point).
  Point& point = input_.emplace_back();
  point.p = p;
  point.r = r;
  point.index = j;
}

void HitPointKdTree::finish_build() {
  const size_t n = input_.size();
  if (n == 0) return;
  // A tree of n points with leaves of >= kLeafSize / 2 points has fewer
  // than 4n / kLeafSize + 1 nodes.
  nodes_.reserve(4 * n / kLeafSize + 1);
  points_.resize(n);
  in_first_half_.resize(n);
  leaf_of_.resize(n);
  leaf_cursor_.clear();
  number_buffer_.resize(n);
  for (int axis = 0; axis < 3; ++axis) {
    sort_on_axis(axis);
    spare_by_axis_[axis].resize(n);
  }
  build_node(0, uint32_t(n), 0);
  place_points();
}

namespace {

constexpr Real Vec3::*kCoordinates[3] = {&Vec3::x, &Vec3::y, &Vec3::z};

static_assert(sizeof(Real) == sizeof(uint32_t), "monotone_bits holds a float coordinate in 32 bits");

// A finite float's IEEE 754 bits made monotone: a < b exactly when
// monotone_bits(a) < monotone_bits(b), equal floats equal bits (-0 is made
// +0 first). A negative has all bits flipped, a positive its sign bit set.
uint32_t monotone_bits(Real c) {
  if (c == 0) c = 0;
  uint32_t bits;
  std::memcpy(&bits, &c, sizeof bits);
  return (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
}

}  // namespace

// The median order on one axis (by coordinate, equal coordinates by hit
// point number: a strict total order, so each half of a split is one
// definite set): a least-significant-digit radix sort of the coordinates'
// monotone bits, 11 bits a pass, which is stable, started in hit point
// order.
void HitPointKdTree::sort_on_axis(int axis) {
  const size_t n = input_.size();
  const Real Vec3::*coordinate = kCoordinates[axis];
  std::vector<uint32_t>& order = by_axis_[axis];
  order.resize(n);
  keys_.resize(n);
  key_buffer_.resize(n);
  for (size_t j = 0; j < n; ++j) {
    keys_[j] = monotone_bits(input_[j].p.*coordinate);
    order[j] = uint32_t(j);
  }
  constexpr int kDigitBits = 11, kDigits = 1 << kDigitBits;
  for (int shift = 0; shift < 32; shift += kDigitBits) {
    uint32_t start[kDigits + 1] = {};
    for (size_t k = 0; k < n; ++k) ++start[((keys_[k] >> shift) & (kDigits - 1)) + 1];
    for (int d = 0; d < kDigits; ++d) start[d + 1] += start[d];
    for (size_t k = 0; k < n; ++k) {
      uint32_t to = start[(keys_[k] >> shift) & (kDigits - 1)]++;
      key_buffer_[to] = keys_[k];
      number_buffer_[to] = order[k];
    }
    keys_.swap(key_buffer_);
    order.swap(number_buffer_);
  }
}

uint32_t HitPointKdTree::build_node(uint32_t begin, uint32_t end, unsigned in_spare) {
  auto order_of = [&](int axis) -> std::vector<uint32_t>& {
    return (in_spare >> axis & 1u) ? spare_by_axis_[axis] : by_axis_[axis];
  };
  if (end - begin <= kLeafSize) return add_leaf(begin, end, order_of(0));  // the root alone
  uint32_t n = uint32_t(nodes_.size());
  nodes_.emplace_back();
  // The bounds: per axis, the coordinates of the first and last point in that order.
  Vec3 lo, hi;
  for (int axis = 0; axis < 3; ++axis) {
    const std::vector<uint32_t>& order = order_of(axis);
    lo.*kCoordinates[axis] = input_[order[begin]].p.*kCoordinates[axis];
    hi.*kCoordinates[axis] = input_[order[end - 1]].p.*kCoordinates[axis];
  }
  nodes_[n].lo = lo;
  nodes_[n].hi = hi;

  // Median on the widest axis: the first half of that axis's range.
  const int split = max_dimension(hi - lo);
  const uint32_t mid = begin + (end - begin) / 2;
  const std::vector<uint32_t>& split_order = order_of(split);
  uint32_t second;
  if (end - begin <= 2 * kLeafSize) {
    // Both halves are leaves, which need no order: their bounds come from
    // their points once these are in place (finish_build).
    add_leaf(begin, mid, split_order);
    second = add_leaf(mid, end, split_order);
  } else {
    // The other two ranges are split to match, each half kept in its order.
    for (uint32_t k = begin; k < mid; ++k) in_first_half_[split_order[k]] = 1;
    for (uint32_t k = mid; k < end; ++k) in_first_half_[split_order[k]] = 0;
    // The other two orders are partitioned into their other array (no copy
    // back: a third of the partition's memory traffic); the split axis's
    // halves are already in place.
    for (int axis = 0; axis < 3; ++axis) {
      if (axis == split) continue;
      const std::vector<uint32_t>& order = order_of(axis);
      std::vector<uint32_t>& to = (in_spare >> axis & 1u) ? by_axis_[axis] : spare_by_axis_[axis];
      uint32_t to_first = begin, to_second = mid;
      for (uint32_t k = begin; k < end; ++k) {
        uint32_t j = order[k];
        bool first = in_first_half_[j] != 0;
        to[first ? to_first : to_second] = j;
        to_first += first;
        to_second += !first;
      }
    }
    const unsigned children_in_spare = in_spare ^ (7u & ~(1u << split));
    build_node(begin, mid, children_in_spare);
    second = build_node(mid, end, children_in_spare);
  }
  // Children were built depth first: the first one follows this node.
  nodes_[n].offset = second;
  nodes_[n].count = 0;
  return n;
}

uint32_t HitPointKdTree::add_leaf(uint32_t begin, uint32_t end, const std::vector<uint32_t>& order) {
  const uint32_t n = uint32_t(nodes_.size());
  const uint32_t leaf = uint32_t(leaf_cursor_.size());
  nodes_.emplace_back();
  nodes_[n].offset = begin;
  nodes_[n].count = end - begin;
  leaf_cursor_.push_back(begin);
  for (uint32_t k = begin; k < end; ++k) leaf_of_[order[k]] = leaf;
  return n;
}

void HitPointKdTree::place_points() {
  // In hit point order, each point to the next place of its leaf: every
  // leaf's points come out in hit point order, so the visiting order
  // depends on the input alone (no sort per leaf).
  for (size_t j = 0; j < input_.size(); ++j) points_[leaf_cursor_[leaf_of_[j]]++] = input_[j];
  // Children follow their parent, so a backward walk meets them first.
  for (size_t n = nodes_.size(); n-- > 0;) {
    Node& node = nodes_[n];
    if (node.count == 0) {
      node.r_max = std::max(nodes_[n + 1].r_max, nodes_[node.offset].r_max);
      continue;
    }
    // A leaf's bounds by min and max: the numbers the ends of its orders
    // would give (a zero's sign aside, which no query can tell).
    const Point* pts = &points_[node.offset];
    Vec3 lo = pts[0].p, hi = pts[0].p;
    Real r_max = 0;
    for (uint32_t k = 0; k < node.count; ++k) {
      lo = min(lo, pts[k].p);
      hi = max(hi, pts[k].p);
      r_max = std::max(r_max, pts[k].r);
    }
    node.lo = lo;
    node.hi = hi;
    node.r_max = r_max;
  }
}

}  // namespace ps
