#include "hitpoints/max_importance_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hitpoints/hit_point_kdtree.h"

namespace ps {

namespace {

// Widening of r: in_ball's float rounding keeps an in-ball point within
// r (1 + 2^-22) per axis, and an underflowing r * r within 2^-74 (header).
constexpr double kReachFactor = 1.0 + 0x1p-20;
constexpr double kReachFloor = 0x1p-60;
// The cell side over twice the reach: the margin that absorbs the rounding
// of the double index computation (below 2^-30 of a cell).
constexpr double kCellFactor = 1.0 + 0x1p-10;
// At least the extent / 2^20, so an index never exceeds about 2^21.
constexpr double kCellsPerExtent = 0x1p20;

// Twice the cells, a power of two: a cell is r_vis wide, so a pass's
// thousands of hit points lie in far fewer cells, and a table sized by the
// points (2^16 buckets at 160x120) spreads every query's 8 lookups over
// 512 KB of offsets. `cells` counts the runs of one cell in hit point order,
// at least the distinct cells.
uint32_t bucket_count_for(size_t cells) {
  uint32_t b = 1;
  while (b < 2 * cells && b < (uint32_t(1) << 30)) b <<= 1;
  return b;
}

}  // namespace

uint32_t MaxImportanceGrid::bucket_of(int64_t ix, int64_t iy, int64_t iz) const {
  // The hash of Teschner et al. (2003), as pbrt's SPPM grid.
  uint64_t h = (uint64_t(ix) * 73856093u) ^ (uint64_t(iy) * 19349663u) ^ (uint64_t(iz) * 83492791u);
  return uint32_t(h) & bucket_mask_;
}

double MaxImportanceGrid::cell_coordinate(double x, int axis) const { return (x - double(lo_[axis])) * inv_cell_; }

int64_t MaxImportanceGrid::cell_index(double x, int axis) const { return int64_t(std::floor(cell_coordinate(x, axis))); }

void MaxImportanceGrid::build(const std::vector<HitPoint>& hit_points, const std::vector<double>& m_of_pixel, Real r) {
  if (!(r >= 0) || !std::isfinite(r)) throw std::invalid_argument("max importance grid: radius must be finite and >= 0");
  points_.clear();
  r_ = r;
  reach_ = double(r) * kReachFactor + kReachFloor;
  max_m_ = 0;
  lo_ = hi_ = Vec3();
  for (size_t j = 0; j < hit_points.size(); ++j) {
    const HitPoint& hp = hit_points[j];
    if (!is_finite(hp.p) || !is_finite(hp.n))
      throw std::invalid_argument("max importance grid: a hit point's position or normal is not finite");
    if (hp.pixel < 0 || size_t(hp.pixel) >= m_of_pixel.size())
      throw std::invalid_argument("max importance grid: a hit point's pixel lies outside the map");
    double m = m_of_pixel[size_t(hp.pixel)];
    if (!(m >= 0) || !std::isfinite(m)) throw std::invalid_argument("max importance grid: m must be finite and >= 0");
    lo_ = j == 0 ? hp.p : min(lo_, hp.p);
    hi_ = j == 0 ? hp.p : max(hi_, hp.p);
    max_m_ = std::max(max_m_, m);
  }
  double extent = std::max({double(hi_.x) - lo_.x, double(hi_.y) - lo_.y, double(hi_.z) - lo_.z});
  cell_ = std::max(2 * reach_ * kCellFactor, extent / kCellsPerExtent);
  inv_cell_ = 1.0 / cell_;  // cell_ >= 2^-60 > 0

  size_t cell_runs = 0;
  int64_t last[3] = {0, 0, 0};
  for (size_t j = 0; j < hit_points.size(); ++j) {
    const Vec3& p = hit_points[j].p;
    const int64_t c[3] = {cell_index(p.x, 0), cell_index(p.y, 1), cell_index(p.z, 2)};
    cell_runs += j == 0 || c[0] != last[0] || c[1] != last[1] || c[2] != last[2];
    last[0] = c[0], last[1] = c[1], last[2] = c[2];
  }
  const uint32_t buckets = bucket_count_for(cell_runs);
  bucket_mask_ = buckets - 1;
  bucket_start_.assign(size_t(buckets) + 1, 0);
  point_bucket_.resize(hit_points.size());
  for (size_t j = 0; j < hit_points.size(); ++j) {
    const Vec3& p = hit_points[j].p;
    point_bucket_[j] = bucket_of(cell_index(p.x, 0), cell_index(p.y, 1), cell_index(p.z, 2));
    ++bucket_start_[point_bucket_[j] + 1];
  }
  for (uint32_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
  // Counting sort by bucket (in hit point order), then each bucket by
  // normal and descending m (std::sort of one input gives one layout), cut
  // into groups of one normal.
  points_.resize(hit_points.size());
  next_.assign(bucket_start_.begin(), bucket_start_.end() - 1);
  for (size_t j = 0; j < hit_points.size(); ++j) {
    const HitPoint& hp = hit_points[j];
    points_[next_[point_bucket_[j]]++] = Point{hp.p, hp.n, m_of_pixel[size_t(hp.pixel)]};
  }
  groups_.clear();
  group_start_.assign(size_t(buckets) + 1, 0);
  for (uint32_t b = 0; b < buckets; ++b) {
    const uint32_t first = bucket_start_[b], last = bucket_start_[b + 1];
    std::sort(points_.begin() + first, points_.begin() + last, [](const Point& a, const Point& c) {
      if (a.n.x != c.n.x) return a.n.x < c.n.x;
      if (a.n.y != c.n.y) return a.n.y < c.n.y;
      if (a.n.z != c.n.z) return a.n.z < c.n.z;
      return a.m > c.m;
    });
    for (uint32_t k = first; k < last; ++k) {
      const Point& pt = points_[k];
      if (k == first || !(pt.n == groups_.back().n)) {
        groups_.push_back(Group{pt.n, pt.p, pt.p, pt.m, k, k});
      }
      Group& g = groups_.back();
      g.lo = min(g.lo, pt.p);
      g.hi = max(g.hi, pt.p);
      g.end = k + 1;
    }
    group_start_[b + 1] = uint32_t(groups_.size());
  }
}

double MaxImportanceGrid::max_facing_within(const Vec3& q, const Vec3& w, double best) const {
  if (points_.empty() || best >= max_m_) return best;
  for (int a = 0; a < 3; ++a)  // farther than the reach from the bounds: no point within r
    if (double(q[a]) < double(lo_[a]) - reach_ || double(q[a]) > double(hi_[a]) + reach_) return best;
  // Per axis, q's cell and its neighbour on the side of q's nearer face:
  // the reach is under half a cell, so no point within r lies beyond them.
  int64_t near[3][2];
  for (int a = 0; a < 3; ++a) {
    double t = cell_coordinate(q[a], a);
    int64_t c = int64_t(std::floor(t));
    near[a][0] = t - double(c) < 0.5 ? c - 1 : c;
    near[a][1] = near[a][0] + 1;
  }
  for (int corner = 0; corner < 8; ++corner) {
    const uint32_t b = bucket_of(near[0][corner & 1], near[1][(corner >> 1) & 1], near[2][corner >> 2]);
    for (uint32_t gi = group_start_[b], gend = group_start_[b + 1]; gi < gend; ++gi) {
      const Group& g = groups_[gi];
      // One normal: the group's points face w together or not at all. The
      // nearest point of its bounds passes in_ball if any of its points
      // does (the kd-tree's pruning argument, hit_point_kdtree.h).
      if (g.max_m <= best || !(dot(w, g.n) > 0) || !in_ball(q, min(max(q, g.lo), g.hi), r_)) continue;
      for (uint32_t k = g.begin; k < g.end; ++k) {
        const Point& pt = points_[k];
        if (pt.m <= best) break;  // descending: nothing later in the group beats best
        if (in_ball(q, pt.p, r_)) {
          best = pt.m;  // the group's largest qualifying m
          if (best >= max_m_) return best;
          break;
        }
      }
    }
  }
  return best;
}

}  // namespace ps
