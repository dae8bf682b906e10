// What the Markov-chain methods sample by: a photon path's visibility and
// scalar importance, judged against one pass's hit points with the same
// deposit rule the contributions use (photon_gather.h: a deposit counts at
// a hit point only from the hit point's side of its surface).
#pragma once

#include <vector>

#include "hitpoints/hit_point.h"
#include "hitpoints/hit_point_kdtree.h"
#include "hitpoints/max_importance_grid.h"
#include "hitpoints/max_importance_plain.h"
#include "sppm/photon_path.h"

namespace ps {

// RAPT's V(p): 1 when some photon of the path lies within the CURRENT
// gather radius of a hit point that faces it, i.e. when recording the path
// would add to some pixel (Section 4.3's "dynamic" visibility).
bool visible_under_gather_radii(const PhotonPath& path, const std::vector<HitPoint>& hit_points,
                                const HitPointKdTree& tree);

// The paper's U(p) under the fixed visibility radius r_vis (Section 4.3).
bool visible_under_radius(const PhotonPath& path, const std::vector<HitPoint>& hit_points, const HitPointKdTree& tree,
                          Real r_vis);

// The paper's M(p) U(p) (Section 3.3): the largest scalar importance
// m_of_pixel(pixel) over every hit point facing a photon of the path within
// r_vis of it, over all bounces; 0 when there is none (U(p) = 0): every
// hit point within r_vis visited through the tree
// (hitpoints/max_importance_plain.h). m_of_pixel is Eq. (10)'s m.
double scalar_importance_of_path(const PhotonPath& path, const std::vector<HitPoint>& hit_points,
                                 const std::vector<double>& m_of_pixel, const HitPointKdTree& tree, Real r_vis);
// The same value, bit for bit, from the grid that holds the pass's hit
// points with their m and r_vis (hitpoints/max_importance_grid.h).
double scalar_importance_of_path(const PhotonPath& path, const MaxImportanceGrid& grid);

}  // namespace ps
