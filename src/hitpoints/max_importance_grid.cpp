// The M(p) grid's build and search: the same answers as
// max_importance_plain.cpp's walk of the kd-tree, bit for bit, in far fewer
// visits (why: notes/speed.md, "M(p) grid"; the layout: the header).
#include "hitpoints/max_importance_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// The least float >= x, for x finite (next_up: math/real.h).
float round_up_to_float(double x) {
  if (x > double(std::numeric_limits<float>::max())) return std::numeric_limits<float>::infinity();
  if (x < -double(std::numeric_limits<float>::max())) return -std::numeric_limits<float>::max();
  const float f = float(x);
  return double(f) >= x ? f : next_up(f);
}

}  // namespace

void MaxImportanceGrid::build(const std::vector<HitPoint>& hit_points, const std::vector<double>& m_of_pixel, Real r) {
  build(hit_points, m_of_pixel, r, std::vector<Real>(hit_points.size(), Real(0)));
}

void MaxImportanceGrid::build(const std::vector<HitPoint>& hit_points, const std::vector<double>& m_of_pixel, Real r,
                              const std::vector<Real>& gather_radii) {
  size_ = 0;  // empty until the build completes
  query_lo_ = Vec3(kInfinity, kInfinity, kInfinity), query_hi_ = -query_lo_;
  if (!(r >= 0) || !std::isfinite(r)) throw std::invalid_argument("max importance grid: radius must be finite and >= 0");
  if (gather_radii.size() != hit_points.size())
    throw std::invalid_argument("max importance grid: one gather radius per hit point is needed");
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
    // Within r, a point within its gather radius lies in the 8 cells (header).
    if (!(gather_radii[j] >= 0 && gather_radii[j] <= r))
      throw std::invalid_argument("max importance grid: a gather radius lies outside [0, r]");
    lo_ = j == 0 ? hp.p : min(lo_, hp.p);
    hi_ = j == 0 ? hp.p : max(hi_, hp.p);
    max_m_ = std::max(max_m_, m);
  }
  double extent = std::max({double(hi_.x) - lo_.x, double(hi_.y) - lo_.y, double(hi_.z) - lo_.z});
  cell_ = std::max(2 * reach_ * kCellFactor, extent / kCellsPerExtent);
  inv_cell_ = 1.0 / cell_;  // cell_ >= 2^-60 > 0

  size_t cell_runs = 0;
  int64_t last[3] = {0, 0, 0};
  point_hash_.resize(hit_points.size());
  for (size_t j = 0; j < hit_points.size(); ++j) {
    const Vec3& p = hit_points[j].p;
    const int64_t c[3] = {cell_index(p.x, 0), cell_index(p.y, 1), cell_index(p.z, 2)};
    cell_runs += j == 0 || c[0] != last[0] || c[1] != last[1] || c[2] != last[2];
    last[0] = c[0], last[1] = c[1], last[2] = c[2];
    point_hash_[j] = hash_term(c[0], 0) ^ hash_term(c[1], 1) ^ hash_term(c[2], 2);
  }
  const uint32_t buckets = bucket_count_for(cell_runs);
  bucket_mask_ = buckets - 1;
  // Counting sort by bucket, in hit point order within a bucket: each
  // bucket's end, then the points placed from the last backwards, which
  // leaves bucket_start_[b] at bucket b's start. Then each bucket by
  // normal and descending m, cut into groups of one normal.
  bucket_start_.assign(size_t(buckets) + 1, 0);
  for (uint32_t h : point_hash_) ++bucket_start_[h & bucket_mask_];
  for (uint32_t b = 1; b <= buckets; ++b) bucket_start_[b] += bucket_start_[b - 1];
  entries_.resize(hit_points.size());
  for (size_t j = hit_points.size(); j-- > 0;)
    entries_[--bucket_start_[point_hash_[j] & bucket_mask_]] =
        Entry{hit_points[j].n, uint32_t(j), m_of_pixel[size_t(hit_points[j].pixel)]};
  occupied_.assign((size_t(buckets) + 63) / 64, 0);
  group_keys_.clear();
  group_boxes_.clear();
  blocks_.clear();
  gather_.clear();
  group_radius_.clear();
  m_.clear();
  // At most one group and one block per point: reserved once, these arrays
  // never grow by copying (a first build would touch the pages of every
  // smaller copy, and a page first touched is a page fault: notes/speed.md,
  // "M(p) grid"). Reserved pages not written cost nothing.
  group_radius_.reserve(hit_points.size());
  group_keys_.reserve(hit_points.size());
  group_boxes_.reserve(hit_points.size());
  blocks_.reserve(hit_points.size());
  gather_.reserve(hit_points.size());
  m_.reserve(4 * hit_points.size());
  group_start_.resize(size_t(buckets) + 1);
  group_start_[0] = 0;
  for (uint32_t b = 0; b < buckets; ++b) {
    const uint32_t first = bucket_start_[b], end = bucket_start_[b + 1];
    if (first < end) {
      occupied_[b >> 6] |= uint64_t(1) << (b & 63);
      if (sort_bucket(first, end)) {  // one normal: one group
        append_group(hit_points, gather_radii, first, end);
      } else {
        for (uint32_t k = first; k < end;) {
          const Vec3& n = entries_[k].n;
          uint32_t k_end = k + 1;
          while (k_end < end && entries_[k_end].n == n) ++k_end;
          append_group(hit_points, gather_radii, k, k_end);
          k = k_end;
        }
      }
    }
    group_start_[b + 1] = uint32_t(group_keys_.size());
  }
  // A float q is >= a double d exactly when q >= the least float >= d: the
  // float test is the double one (header), bit for bit.
  for (int a = 0; a < 3; ++a) {
    query_lo_[a] = round_up_to_float(double(lo_[a]) - reach_);
    query_hi_[a] = -round_up_to_float(-(double(hi_[a]) + reach_));
  }
  size_ = hit_points.size();
}

bool MaxImportanceGrid::sort_bucket(uint32_t first, uint32_t last) {
  const auto begin = entries_.begin() + first, end = entries_.begin() + last;
  const Vec3& n0 = begin->n;
  const bool one_normal = std::all_of(begin, end, [&](const Entry& e) { return e.n == n0; });
  if (one_normal) {  // most buckets: one wall's piece of a cell
    std::sort(begin, end, [](const Entry& a, const Entry& c) { return a.m > c.m; });
    return true;
  }
  std::sort(begin, end, [](const Entry& a, const Entry& c) {
    const Vec3 &na = a.n, &nc = c.n;
    if (na.x != nc.x) return na.x < nc.x;
    if (na.y != nc.y) return na.y < nc.y;
    if (na.z != nc.z) return na.z < nc.z;
    return a.m > c.m;
  });
  return false;
}

void MaxImportanceGrid::append_group(const std::vector<HitPoint>& hit_points, const std::vector<Real>& gather_radii,
                                     uint32_t first, uint32_t last) {
  const Vec3& p0 = hit_points[entries_[first].hit_point].p;
  group_keys_.push_back(GroupKey{round_up_to_float(entries_[first].m), entries_[first].n});
  GroupBox g{p0, p0, uint32_t(blocks_.size()), uint32_t(blocks_.size() + (last - first + 3) / 4)};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  blocks_.resize(g.end, Block{{nan, nan, nan, nan}, {nan, nan, nan, nan}, {nan, nan, nan, nan}, {0, 0, 0, 0}});
  gather_.resize(g.end, GatherLanes{{0, 0, 0, 0}, {0, 0, 0, 0}});
  m_.resize(4 * size_t(g.end), 0.0);
  float radius = 0;
  for (uint32_t k = first; k < last; ++k) {
    const uint32_t i = k - first, lane = i % 4;
    const Entry& e = entries_[k];
    const Vec3& p = hit_points[e.hit_point].p;
    const Real r = gather_radii[e.hit_point];
    Block& block = blocks_[g.begin + i / 4];
    block.x[lane] = p.x, block.y[lane] = p.y, block.z[lane] = p.z;
    block.m_up[lane] = round_up_to_float(e.m);
    gather_[g.begin + i / 4].r[lane] = r;
    gather_[g.begin + i / 4].hit_point[lane] = e.hit_point;
    m_[4 * size_t(g.begin) + i] = e.m;
    g.lo = min(g.lo, p);
    g.hi = max(g.hi, p);
    radius = std::max(radius, r);
  }
  group_boxes_.push_back(g);
  group_radius_.push_back(radius);
}

double MaxImportanceGrid::scan(const GroupBox& g, const Ball4& ball, double best) const {
  for (uint32_t k = g.begin; k < g.end; ++k) {
    const Block& block = blocks_[k];
    if (double(block.m_up[0]) <= best) break;  // descending: no m from here on beats best
    if (const int within = in_ball4(ball, block.x, block.y, block.z))  // the first is the group's largest m
      return std::max(best, m_[4 * size_t(k) + size_t(__builtin_ctz(unsigned(within)))]);
  }
  return best;
}

double MaxImportanceGrid::search(const Vec3& q, const Vec3& w, double best) const {
  uint32_t buckets[8];
  const Ball4 ball(q, r_);
  // A bucket two corners share is scanned twice: the same maximum.
  for (uint32_t corners = occupied_corner_buckets(q, buckets); corners; corners &= corners - 1) {
    const uint32_t b = buckets[__builtin_ctz(corners)];
    for (uint32_t gi = group_start_[b], gend = group_start_[b + 1]; gi < gend; ++gi) {
      const GroupKey& key = group_keys_[gi];
      // One normal: the group's points face w together or not at all.
      if (double(key.max_m_up) <= best || !(dot(w, key.n) > 0)) continue;
      // The nearest point of its bounds passes in_ball if any of its
      // points does (the kd-tree's pruning argument, hit_point_kdtree.h).
      const GroupBox& box = group_boxes_[gi];
      if (!in_ball(q, min(max(q, box.lo), box.hi), r_)) continue;
      best = scan(box, ball, best);
      if (best >= max_m_) return best;
    }
  }
  return best;
}

}  // namespace ps
