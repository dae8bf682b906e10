// The paper's M(p) as a query (Section 3.3): the largest value m_j of the
// hit points j within a fixed radius r of a point q that face a direction w,
// over one pass's hit points. The same answer as visiting every hit point
// within r (HitPointKdTree::for_each_within) and keeping the largest, bit
// for bit, in far fewer visits: the chain asks it of every candidate path's
// every deposit (issue 13: it was 16 % of a chain step).
//
// A hash grid of cells of side h >= 2 r: the points within r of q lie in
// the 2 x 2 x 2 cells made of q's cell and, per axis, its neighbour on the
// side of q's nearer face. Each bucket holds its points in groups of one
// normal (bit for bit: a room's walls give a few per cell), each group with
// the bounds of its positions and its points in descending m. A group is
// skipped when its normal does not face w (the facing test dot(w, n) > 0
// is then false for every one of its points), when its largest m cannot
// beat the best so far, or when the nearest point of its bounds fails
// in_ball() (then every point of it does: float rounding is monotone, the
// kd-tree's pruning argument). A group's scan stops at its first point
// within r (no later one is larger) or at the first m <= the best so far.
// The containment test is in_ball() of the kd-tree and the facing test the
// deposit rule's, so the set of qualifying points is exactly the brute
// force's; only points that cannot raise the maximum are skipped, and the
// maximum of a set does not depend on the order it is taken in.
//
// Why 8 cells suffice: in_ball(q, p, r) true implies |q_a - p_a| <= r
// (1 + 2^-22) per axis, even in float (fl(dx^2) <= fl(|q - p|^2) <= fl(r^2),
// each rounding relative 2^-24); the reach is r (1 + 2^-20) and the cell
// side h = 2 reach (1 + 2^-10) (or larger, below), so in cell units a point
// lies within 0.4995 of q, while the double computation of the cell
// coordinate (x - lo) / h errs by less than 2^-30: a point's cell is q's or
// the neighbour on q's nearer side. Tiny radii: r * r may underflow in float,
// where in_ball holds for |q - p| up to about 2^-74 whatever r; the reach is
// therefore at least 2^-60, and the cell at least the points' extent /
// 2^20, which bounds the error above and every index. A query farther than
// the reach from the points' bounds returns at once, so indices stay within
// about 2^20.
#pragma once

#include <cstdint>
#include <vector>

#include "hitpoints/hit_point.h"
#include "math/vec3.h"

namespace ps {

class MaxImportanceGrid {
 public:
  MaxImportanceGrid() = default;  // empty: every query returns its `best`

  // Builds over hit_points[j] with value m_of_pixel[hit_points[j].pixel]
  // and the query radius r, replacing the old grid (its memory is reused).
  // std::invalid_argument: r not finite and >= 0, a pixel outside
  // m_of_pixel, a value not finite and >= 0, a position or normal not finite.
  void build(const std::vector<HitPoint>& hit_points, const std::vector<double>& m_of_pixel, Real r);

  // max(best, the largest m_j over hit points j with in_ball(q, p_j, r)
  // and dot(w, n_j) > 0); best itself when there is none. Passing the best
  // of earlier deposits lets the scan skip what cannot beat it.
  double max_facing_within(const Vec3& q, const Vec3& w, double best) const;

  Real radius() const { return r_; }
  size_t size() const { return points_.size(); }

 private:
  struct Point {
    Vec3 p, n;
    double m;
  };
  struct Group {  // a bucket's points of one normal, in descending m
    Vec3 n, lo, hi;  // the normal, the bounds of the positions
    double max_m;    // the first point's m
    uint32_t begin, end;  // into points_
  };

  // The bucket of cell (ix, iy, iz).
  uint32_t bucket_of(int64_t ix, int64_t iy, int64_t iz) const;
  // Coordinate x along one axis in cell units from the bounds' low corner,
  // and its cell: one computation for q and for the points.
  double cell_coordinate(double x, int axis) const;
  int64_t cell_index(double x, int axis) const;

  Real r_ = 0;
  double reach_ = 0;           // r widened for float rounding (see the top)
  double cell_ = 1, inv_cell_ = 1;
  Vec3 lo_, hi_;               // bounds of the points
  double max_m_ = 0;           // the largest m of all: nothing beats it
  uint32_t bucket_mask_ = 0;   // buckets - 1, a power of two minus one
  std::vector<uint32_t> bucket_start_;  // buckets + 1 offsets into points_
  std::vector<Point> points_;           // by bucket, then by group
  std::vector<uint32_t> group_start_;   // buckets + 1 offsets into groups_
  std::vector<Group> groups_;
  std::vector<uint32_t> point_bucket_, next_;  // build scratch: each hit point's bucket, fill positions
};

}  // namespace ps
