#include "sppm/path_targets.h"

#include <algorithm>

namespace ps {

namespace {

bool faces(const PhotonDeposit& d, const HitPoint& hp) { return dot(d.wi, hp.n) > 0; }

}  // namespace

bool visible_under_gather_radii(const PhotonPath& path, const std::vector<HitPoint>& hit_points,
                                const HitPointKdTree& tree) {
  for (const PhotonDeposit& d : path.deposits)
    if (tree.any_containing_if(d.p, [&](uint32_t j) { return faces(d, hit_points[j]); })) return true;
  return false;
}

bool visible_under_radius(const PhotonPath& path, const std::vector<HitPoint>& hit_points, const HitPointKdTree& tree,
                          Real r_vis) {
  for (const PhotonDeposit& d : path.deposits)
    if (tree.any_within_if(d.p, r_vis, [&](uint32_t j) { return faces(d, hit_points[j]); })) return true;
  return false;
}

double scalar_importance_of_path(const PhotonPath& path, const std::vector<HitPoint>& hit_points,
                                 const HitPointKdTree& tree, Real r_vis, const std::vector<double>& m_of_pixel) {
  double M = 0;
  for (const PhotonDeposit& d : path.deposits) {
    tree.for_each_within(d.p, r_vis, [&](uint32_t j) {
      const HitPoint& hp = hit_points[j];
      if (faces(d, hp)) M = std::max(M, m_of_pixel[size_t(hp.pixel)]);
    });
  }
  return M;
}

}  // namespace ps
