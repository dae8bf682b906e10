// Kd-tree over one iteration's SPPM hit points, each with its own gather
// radius (Mitsuba's point kd-tree shape; pbrt's SPPM asks the same
// questions of a hash grid).
//
// Nodes live in one array in depth-first order: a node's first child
// follows it, the second is found by index. Each node splits its points at
// the median along the largest axis of their bounds (ties broken by hit
// point number, so one input gives one tree), down to leaves of at most
// kLeafSize points, each leaf's points in hit point order. Every node
// keeps the bounds of its points and the largest radius r_max in its
// subtree; a query q reaches into a subtree only if q lies within r_max of
// those bounds, i.e. inside the bounds inflated by r_max.
//
// Two builds make this one tree, node for node: the plain tier's median
// splits by std::nth_element (hit_point_kdtree_plain.cpp: read it first),
// and the fast tier's, from the points sorted once per axis
// (hit_point_kdtree.cpp). The queries below are shared.
//
// Containment is the closed ball: q is within r of p when |q - p| <= r, so
// a point exactly on the radius counts (pbrt's SPPM does the same), and a
// hit point of radius 0 still receives a photon landing exactly on it.
// The one definition is in_ball() below, in Real arithmetic; brute force
// with in_ball() gives exactly the tree's answers, because the pruning test
// is in_ball() itself applied to the nearest point of a node's bounds
// (hit_point_kdtree_plain.cpp gives the argument).
//
// Positions and radii are Real (float), like every position in the
// renderer: the photon's landing point arrives as Real, and the radius
// compare costs one float multiply. The SPPM statistics keep R in double
// (paper/sppm_equations.h); rounding R to Real is monotone, so a visibility
// radius r_vis >= every R_j in double stays >= every radius here.
//
// Four queries, one traversal: for_each_containing (which hit points
// receive a photon landing at q: Eq. (3)'s "within R_i(S)"),
// any_containing_if (the same, stopping at the first accepted one: RAPT's
// V(p)), for_each_within (the hit points within a fixed distance d: Eq.
// (8)'s neighbours, and M(p) in max_importance_plain.h) and any_within_if
// (is an accepted hit point within the fixed visibility radius: U(p),
// Section 4.3). Callbacks are templates, inlined into the traversal: no
// std::function in the photon pass's inner loop.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "math/vec3.h"
#include "util/tier.h"

namespace ps {

// The containment rule of every query: q within distance r of p, closed.
inline bool in_ball(const Vec3& q, const Vec3& p, Real r) {
  return length_squared(q - p) <= r * r;
}

class HitPointKdTree {
 public:
  // Scanning a leaf's contiguous points is cheaper than another level of
  // box tests, up to a point: 16 was the fastest of the sizes tried, for
  // pixel-sized radii (notes/speed.md, "Hit point kd-tree").
  static constexpr uint32_t kLeafSize = 16;

  HitPointKdTree() = default;  // the empty tree: every query finds nothing
  HitPointKdTree(const std::vector<Vec3>& positions, const std::vector<Real>& radii, Tier tier = Tier::fast) {
    build(positions, radii, tier);
  }

  // Builds over hit points j = 0 .. n-1 at positions[j] with radii[j],
  // replacing the old tree (its memory is reused). Positions must be
  // finite, radii finite and >= 0, the two vectors of one size (fewer than
  // 2^32 points); otherwise std::invalid_argument, and the tree is left
  // empty. The tier picks the build; the tree is the same.
  void build(const std::vector<Vec3>& positions, const std::vector<Real>& radii, Tier tier = Tier::fast);

  // The same tree with hit point j at position_of(j) and radius radius_of(j),
  // j = 0 .. n-1, read once each (no copy of the inputs is made first).
  template <typename PositionOf, typename RadiusOf>
  void build(size_t n, PositionOf&& position_of, RadiusOf&& radius_of, Tier tier = Tier::fast) {
    start_build(n);
    for (size_t j = 0; j < n; ++j) add_point(uint32_t(j), position_of(j), radius_of(j));
    if (tier == Tier::plain)
      build_by_median_splits();
    else
      finish_build();
  }

  // Calls visit(j), j the uint32_t hit point number, for every hit point
  // with q within its own radius r_j of p_j.
  template <typename Visit>
  void for_each_containing(const Vec3& q, Visit&& visit) const {
    traverse(q, OwnRadii{}, [&](uint32_t j) { visit(j); return false; });
  }

  // Whether some hit point j has q within r_j of p_j and accept(j) true;
  // stops at the first (RAPT's visibility: a photon that would count).
  template <typename Accept>
  bool any_containing_if(const Vec3& q, Accept&& accept) const {
    return traverse(q, OwnRadii{}, [&](uint32_t j) { return bool(accept(j)); });
  }

  // Calls visit(j) for every hit point j within distance d of q (d >= 0).
  template <typename Visit>
  void for_each_within(const Vec3& q, Real d, Visit&& visit) const {
    traverse(q, FixedRadius{checked_radius(d)}, [&](uint32_t j) { visit(j); return false; });
  }
  // Whether some hit point j within distance r of q has accept(j) true;
  // stops at the first (the paper's U(p) under the fixed radius r_vis).
  template <typename Accept>
  bool any_within_if(const Vec3& q, Real r, Accept&& accept) const {
    return traverse(q, FixedRadius{checked_radius(r)}, [&](uint32_t j) { return bool(accept(j)); });
  }

  // The largest radius of any hit point (0 for the empty tree): the root's
  // subtree maximum.
  Real max_radius() const { return nodes_.empty() ? Real(0) : nodes_[0].r_max; }

  // Whether `other` is this tree, node for node (bounds, r_max, children,
  // leaves) and point for point (position and radius bit for bit, number):
  // what the two builds are held to.
  bool same_tree_as(const HitPointKdTree& other) const;

  size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    Vec3 lo, hi;      // bounds of the subtree's points (not inflated)
    Real r_max = 0;   // largest radius in the subtree
    uint32_t offset = 0;  // leaf: first of its points; interior: second child
    uint32_t count = 0;   // leaf: its number of points (> 0); interior: 0
  };
  struct Point {  // in tree order: a leaf's points are contiguous
    Vec3 p;
    Real r;
    uint32_t index;  // the hit point's number j
  };

  // Which radius a query compares against: each point's own (with the
  // subtree maximum for pruning), or one radius for all.
  struct OwnRadii {
    Real node(const Node& n) const { return n.r_max; }
    Real point(const Point& p) const { return p.r; }
  };
  struct FixedRadius {
    Real r;
    Real node(const Node&) const { return r; }
    Real point(const Point&) const { return r; }
  };

  static Real checked_radius(Real r) {
    if (!(r >= 0)) throw std::invalid_argument("hit point kd-tree: query radius must be >= 0");
    return r;
  }

  // Whether a subtree can hold a point within `reach` of q: in_ball() with
  // the point of the subtree's bounds nearest to q.
  static bool may_reach(const Vec3& q, const Node& n, Real reach) {
    return in_ball(q, min(max(q, n.lo), n.hi), reach);
  }

  // The one traversal: calls visit(j) for every point j with
  // in_ball(q, p_j, reach.point(j)), in tree order, until visit returns
  // true ("stop"). Returns whether it stopped.
  template <typename Reach, typename Visit>
  bool traverse(const Vec3& q, const Reach& reach, Visit&& visit) const;

  // The build in three steps: checks n and empties the tree; checks and
  // appends one point to input_; builds (plainly, or fast).
  void start_build(size_t n);
  void add_point(uint32_t j, const Vec3& p, Real r);
  void finish_build();

  // The plain build (hit_point_kdtree_plain.cpp): the subtree over the hit
  // points numbered in [first, last), its node index returned.
  void build_by_median_splits();
  uint32_t median_split_node(uint32_t* first, uint32_t* last);

  // Fills by_axis_[axis] with the hit point numbers in the median order on
  // that axis.
  void sort_on_axis(int axis);

  // Builds the subtree over positions [begin, end) of the three orders
  // (its points go to points_[begin, end) in place_points) and returns its
  // node index; r_max too waits for place_points.
  // Bit `axis` of `in_spare` set: that axis's order of this range is in
  // spare_by_axis_, not by_axis_ (a split writes the two orders it
  // partitions into the other array instead of copying them back).
  // A node whose halves hold at most kLeafSize points each makes them
  // leaves straight from its split axis's order (no partition).
  uint32_t build_node(uint32_t begin, uint32_t end, unsigned in_spare);

  // Appends a leaf over positions [begin, end) of `order` and marks its
  // points; returns its node index. Its bounds and r_max wait for
  // place_points.
  uint32_t add_leaf(uint32_t begin, uint32_t end, const std::vector<uint32_t>& order);

  // Writes every leaf's points to points_ in hit point order, then each
  // leaf's bounds and r_max from its points and each interior node's r_max
  // from its children.
  void place_points();

  std::vector<Node> nodes_;
  std::vector<Point> points_;
  // The build's working memory, kept for the next build: the points in hit
  // point order, the three orders and a spare array for each (where a
  // split partitions them), whether a point lies in the first half of the
  // split being made, each point's leaf and each leaf's next free place in
  // points_, and the sort's buffers.
  std::vector<Point> input_;
  std::vector<uint32_t> by_axis_[3], spare_by_axis_[3];
  std::vector<uint8_t> in_first_half_;
  std::vector<uint32_t> leaf_of_, leaf_cursor_;
  std::vector<uint32_t> keys_, key_buffer_, number_buffer_;
};

template <typename Reach, typename Visit>
bool HitPointKdTree::traverse(const Vec3& q, const Reach& reach, Visit&& visit) const {
  if (nodes_.empty()) return false;
  // Median splits halve every node, so depth <= log2(2^32 / kLeafSize) < 32;
  // only second children wait on the stack.
  uint32_t stack[64];
  int top = 0;
  uint32_t n = 0;
  for (;;) {
    const Node& node = nodes_[n];
    if (may_reach(q, node, reach.node(node))) {
      if (node.count == 0) {
        stack[top++] = node.offset;
        n = n + 1;
        continue;
      }
      for (uint32_t k = node.offset, end = node.offset + node.count; k < end; ++k) {
        const Point& pt = points_[k];
        if (in_ball(q, pt.p, reach.point(pt)) && visit(pt.index)) return true;
      }
    }
    if (top == 0) return false;
    n = stack[--top];
  }
}

}  // namespace ps
