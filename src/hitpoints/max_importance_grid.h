// The paper's M(p) from a hash grid: the same answers as
// max_importance_plain.h's walk of the kd-tree, bit for bit, in far fewer
// visits (why: notes/speed.md, "M(p) grid"). The question (Section 3.3):
// the largest value m_j of the hit points j within a fixed radius r of a
// point q that face a direction w, over one pass's hit points; the chain
// asks it of every candidate path's every deposit.
//
// The same cells answer Eq. (3)'s gather for the chain's recorded states:
// every hit point j with q within its own gather radius R_j <= r and
// facing w, the kd-tree's for_each_containing with the deposit rule's
// facing test (photon_gather.h), the same set of points in another order.
// A recorded state is visible, so each of its deposits lands among hit
// points, where the kd-tree's walk from the root is longest. A point
// within R_j is within r (in_ball is monotone in the radius), so it lies
// in the 8 cells below; a bucket reached from two corners is scanned once.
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
// within r (no later one is larger) or once the m left cannot beat the
// best so far. The containment test is in_ball() of the kd-tree (four
// points at a time by in_ball4, the same bits) and the facing test the
// deposit rule's, so the set of qualifying points is exactly the brute
// force's; only points that cannot raise the maximum are skipped, and the
// maximum of a set does not depend on the order it is taken in.
//
// The layout is what a query reads, in few cache lines (most queries lie
// outside the points' bounds, and most corners of the rest in empty
// buckets): the bounds widened by the reach are kept as the floats
// that give a float q the same answer as the double test (the least float
// >= lo - reach, the largest <= hi + reach), so the first test, inline in
// the caller, is six float compares; a bit per bucket says whether it holds a
// point (2 KB for 16K buckets, where their offsets take 64 KB and are read
// only for occupied ones); a group's m and normal lie apart from its bounds
// (most groups fail the first two tests); a group's points sit in blocks
// of four, one cache line each, their coordinates by lane and their m
// rounded up to float (m_up >= m, so m_up <= best proves m <= best: the
// pruning stays sound, and the exact double m, kept aside, is read only for
// the point that answers). A bucket may hold several cells: its groups are
// all tested, which only costs time.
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
// the reach from the points' bounds (or with a NaN coordinate) returns at
// once, so indices stay within about 2^20.
#pragma once

#include <cstdint>
#include <vector>

#include "hitpoints/hit_point.h"
#include "hitpoints/hit_point_kdtree.h"  // in_ball, the one containment rule
#include "hitpoints/in_ball4.h"
#include "math/vec3.h"

namespace ps {

class MaxImportanceGrid {
 public:
  MaxImportanceGrid() = default;  // empty: every query returns its `best`

  // Builds over hit_points[j] with value m_of_pixel[hit_points[j].pixel],
  // gather radius gather_radii[j] and the query radius r, replacing the old
  // grid (its memory is reused). std::invalid_argument: r not finite and
  // >= 0, a pixel outside m_of_pixel, a value not finite and >= 0, a
  // position or normal not finite, gather_radii not one per hit point or a
  // radius not in [0, r].
  void build(const std::vector<HitPoint>& hit_points, const std::vector<double>& m_of_pixel, Real r,
             const std::vector<Real>& gather_radii);
  // For M(p) alone: every gather radius 0.
  void build(const std::vector<HitPoint>& hit_points, const std::vector<double>& m_of_pixel, Real r);

  // max(best, the largest m_j over hit points j with in_ball(q, p_j, r)
  // and dot(w, n_j) > 0); best itself when there is none. Passing the best
  // of earlier deposits lets the scan skip what cannot beat it.
  // Inline up to the bounds test: most deposits return there (those in
  // the part of a scene the camera does not see), without a call
  // (notes/speed.md, "M(p) grid").
  double max_facing_within(const Vec3& q, const Vec3& w, double best) const {
    if (best >= max_m_ || !within_query_bounds(q)) return best;
    return search(q, w, best);
  }

  // Calls visit(j) once for every hit point j with in_ball(q, p_j, R_j),
  // R_j its gather radius, and dot(w, n_j) > 0 (Eq. (3)'s deposit rule),
  // in no particular order.
  template <typename Visit>
  void for_each_containing_facing(const Vec3& q, const Vec3& w, Visit&& visit) const {
    if (!within_query_bounds(q)) return;
    uint32_t buckets[8];
    const Ball4 ball(q, 0);
    for (uint32_t corners = distinct_occupied_corner_buckets(q, buckets); corners; corners &= corners - 1) {
      const uint32_t b = buckets[__builtin_ctz(corners)];
      for (uint32_t gi = group_start_[b], gend = group_start_[b + 1]; gi < gend; ++gi) {
        // The group's one normal, then its bounds with its largest radius
        // (the kd-tree's pruning argument).
        if (!(dot(w, group_keys_[gi].n) > 0)) continue;
        const GroupBox& box = group_boxes_[gi];
        if (!in_ball(q, min(max(q, box.lo), box.hi), group_radius_[gi])) continue;
        for (uint32_t k = box.begin; k < box.end; ++k) {
          const Block& block = blocks_[k];
          const GatherLanes& lanes = gather_[k];
          for (int within = in_ball4_own_radii(ball, block.x, block.y, block.z, lanes.r); within;
               within &= within - 1)
            visit(lanes.hit_point[__builtin_ctz(unsigned(within))]);
        }
      }
    }
  }

  Real radius() const { return r_; }
  size_t size() const { return size_; }

 private:
  // Four points of one group, coordinates by lane (in_ball4 reads them as
  // they lie): one cache line. A lane past the group's end has NaN
  // coordinates, so it is never within r.
  struct alignas(64) Block {
    float x[4], y[4], z[4];
    float m_up[4];  // each point's m rounded towards +inf
  };
  // The gather's part of a block: each lane's radius R_j and hit point j
  // (a padding lane: 0 and 0, never reached, its coordinates being NaN).
  struct GatherLanes {
    float r[4];
    uint32_t hit_point[4];
  };
  // A bucket's points of one normal, in descending m, in two parts: what
  // rejects most groups (m and the facing test) apart from the rest.
  struct GroupKey {
    float max_m_up;  // the first point's m_up
    Vec3 n;          // the normal
  };
  struct GroupBox {
    Vec3 lo, hi;          // the bounds of the positions
    uint32_t begin, end;  // into blocks_
  };

  // The bucket of cell (ix, iy, iz) before the mask: the hash of Teschner
  // et al. (2003), as pbrt's SPPM grid, on each axis' term apart so that a
  // query combines its 8 corners from 6 products. Modulo 2^32 the same as
  // the 64-bit products truncated.
  static uint32_t hash_term(int64_t i, int axis) {
    static constexpr uint32_t kPrimes[3] = {73856093u, 19349663u, 83492791u};
    return uint32_t(uint64_t(i)) * kPrimes[axis];
  }
  // floor(t) for |t| below 2^62 without a call into libm.
  static int64_t floor_index(double t) {
    const int64_t c = int64_t(t);  // towards zero
    return c - int64_t(double(c) > t);
  }
  // Coordinate x along one axis in cell units from the bounds' low corner,
  // and its cell: one computation for q and for the points.
  double cell_coordinate(double x, int axis) const { return (x - double(lo_[axis])) * inv_cell_; }
  int64_t cell_index(double x, int axis) const { return floor_index(cell_coordinate(x, axis)); }
  bool occupied(uint32_t bucket) const { return (occupied_[bucket >> 6] >> (bucket & 63)) & 1; }
  // Farther than the reach from the bounds (or NaN, or an empty grid,
  // whose bounds are empty) is false: no point lies within r.
  bool within_query_bounds(const Vec3& q) const {
    return q.x >= query_lo_.x && q.y >= query_lo_.y && q.z >= query_lo_.z && q.x <= query_hi_.x &&
           q.y <= query_hi_.y && q.z <= query_hi_.z;
  }
  // The buckets of the 8 cells that can hold a point within r of q, and
  // as bits those that hold a point (two corners may share a bucket).
  uint32_t occupied_corner_buckets(const Vec3& q, uint32_t buckets[8]) const {
    // Per axis, q's cell and its neighbour on the side of q's nearer face
    // (the reach is under half a cell, so no point within r lies beyond
    // them), as their hash terms.
    uint32_t term[3][2];
    for (int a = 0; a < 3; ++a) {
      const double t = cell_coordinate(q[a], a);
      const int64_t c = floor_index(t);
      const int64_t near = c - int64_t(t - double(c) < 0.5);  // no branch: the side is a coin toss
      term[a][0] = hash_term(near, a);
      term[a][1] = hash_term(near + 1, a);
    }
    const uint32_t xy[4] = {term[0][0] ^ term[1][0], term[0][1] ^ term[1][0], term[0][0] ^ term[1][1],
                            term[0][1] ^ term[1][1]};
    // The occupied corners as bits: one loop over them, where a test per
    // corner was a branch the predictor could not learn.
    uint32_t occupied_corners = 0;
    for (int k = 0; k < 8; ++k) {
      buckets[k] = (xy[k & 3] ^ term[2][k >> 2]) & bucket_mask_;
      occupied_corners |= uint32_t(occupied(buckets[k])) << k;
    }
    return occupied_corners;
  }
  // The same, each bucket once: a corner whose bucket an earlier corner
  // has is left out (the gather must not visit a point twice).
  uint32_t distinct_occupied_corner_buckets(const Vec3& q, uint32_t buckets[8]) const {
    uint32_t corners = occupied_corner_buckets(q, buckets);
    for (uint32_t rest = corners; rest; rest &= rest - 1) {
      const uint32_t b = buckets[__builtin_ctz(rest)];
      for (uint32_t later = rest & (rest - 1); later; later &= later - 1)
        if (buckets[__builtin_ctz(later)] == b) corners &= ~(uint32_t(1) << __builtin_ctz(later));
    }
    return corners;
  }
  // max_facing_within for q within the widened bounds.
  double search(const Vec3& q, const Vec3& w, double best) const;
  // The scan of one group: max(best, the first point's m within r).
  double scan(const GroupBox& g, const Ball4& ball, double best) const;
  // Build steps: each bucket's points sorted by normal and descending m
  // (true: they have one normal), then cut into groups and written as blocks.
  bool sort_bucket(uint32_t first, uint32_t last);
  void append_group(const std::vector<HitPoint>& hit_points, const std::vector<Real>& gather_radii, uint32_t first,
                    uint32_t last);

  Real r_ = 0;
  size_t size_ = 0;
  double reach_ = 0;           // r widened for float rounding (see the top)
  double cell_ = 1, inv_cell_ = 1;
  Vec3 lo_, hi_;               // bounds of the points
  double max_m_ = 0;           // the largest m of all: nothing beats it
  uint32_t bucket_mask_ = 0;   // buckets - 1, a power of two minus one
  // The bounds widened by the reach, rounded inwards to float (the same
  // test for a float q); empty (lo +inf, hi -inf) without points.
  Vec3 query_lo_{kInfinity, kInfinity, kInfinity}, query_hi_{-kInfinity, -kInfinity, -kInfinity};
  std::vector<uint64_t> occupied_;     // a bit per bucket: holds a point
  std::vector<uint32_t> group_start_;  // buckets + 1 offsets into the groups
  std::vector<GroupKey> group_keys_;   // by bucket
  std::vector<GroupBox> group_boxes_;
  std::vector<Block> blocks_;          // by group
  std::vector<GatherLanes> gather_;    // beside blocks_
  std::vector<float> group_radius_;    // by group: its largest gather radius
  std::vector<double> m_;              // the exact m of blocks_[k] lane i at 4 k + i
  // Build scratch, kept for its memory: each hit point's unmasked bucket,
  // the bucket offsets, the hit points by bucket with what the sort reads
  // of them in one place (24 bytes, no more: a first build touches every
  // page of it, each a page fault, notes/speed.md, "M(p) grid"; the
  // position and radius are read by number when the blocks are written).
  struct Entry {
    Vec3 n;
    uint32_t hit_point;
    double m;
  };
  std::vector<uint32_t> point_hash_, bucket_start_;
  std::vector<Entry> entries_;
};

}  // namespace ps
