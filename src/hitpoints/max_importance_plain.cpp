#include "hitpoints/max_importance_plain.h"

#include <algorithm>

namespace ps {

double max_importance_within(const HitPointKdTree& tree, const std::vector<HitPoint>& hit_points,
                             const std::vector<double>& m_of_pixel, const Vec3& q, const Vec3& w, Real r,
                             double best) {
  tree.for_each_within(q, r, [&](uint32_t j) {
    const HitPoint& hp = hit_points[j];
    if (dot(w, hp.n) > 0) best = std::max(best, m_of_pixel[size_t(hp.pixel)]);
  });
  return best;
}

}  // namespace ps
