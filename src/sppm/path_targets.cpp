#include "sppm/path_targets.h"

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
                                 const std::vector<double>& m_of_pixel, const HitPointKdTree& tree, Real r_vis) {
  double M = 0;
  for (const PhotonDeposit& d : path.deposits) M = max_importance_within(tree, hit_points, m_of_pixel, d.p, d.wi, r_vis, M);
  return M;
}

double scalar_importance_of_path(const PhotonPath& path, const MaxImportanceGrid& grid) {
  double M = 0;
  for (const PhotonDeposit& d : path.deposits) M = grid.max_facing_within(d.p, d.wi, M);
  return M;
}

}  // namespace ps
