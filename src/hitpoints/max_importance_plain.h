// The paper's M(p) for one photon, plainly (Section 3.3): the largest value
// m_j of the hit points j within a fixed radius r of the photon's position
// q that face its direction w (dot(w, n_j) > 0, the deposit rule of
// sppm/photon_gather.h), found by visiting every hit point within r through
// the kd-tree and keeping the largest. This is the one to read first;
// max_importance_grid.h answers the same, bit for bit, from a hash grid.
#pragma once

#include <vector>

#include "hitpoints/hit_point.h"
#include "hitpoints/hit_point_kdtree.h"
#include "math/vec3.h"

namespace ps {

// max(best, the largest m_of_pixel[hit_points[j].pixel] over hit points j
// with in_ball(q, p_j, r) and dot(w, n_j) > 0); best itself when there is
// none. `tree` is over `hit_points` (its own radii are not read: the query
// radius is r).
double max_importance_within(const HitPointKdTree& tree, const std::vector<HitPoint>& hit_points,
                             const std::vector<double>& m_of_pixel, const Vec3& q, const Vec3& w, Real r,
                             double best);

}  // namespace ps
