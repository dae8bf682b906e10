// Recording a photon path's contribution (Eq. (3)/(5)): every deposit adds
// to each hit point whose shared disc holds it, M_i by one and phi_i by
// beta * f_r * phi_p / F(P). A photon arriving from behind a hit point's
// surface (w_p on the other side of its geometric normal, HitPoint::n) is
// neither counted nor weighed there: it would shrink the radius while
// adding no light. With shading normals f_r is multiplied by the photon's
// own PhotonDeposit::shading, from the normals where it landed (a photon
// near a hit point may lie on a neighbouring facet, whose geometric
// cosine is the one its density follows).
#pragma once

#include <vector>

#include "hitpoints/hit_point.h"
#include "hitpoints/hit_point_kdtree.h"
#include "hitpoints/max_importance_grid.h"
#include "scene/scene.h"
#include "sppm/photon_path.h"

namespace ps {

// This iteration's per-hit-point sums, indexed like EyePass::hit_points.
struct PhotonSums {
  std::vector<double> M;   // M_i(x_i): photons counted within R_i
  std::vector<Rgb> phi;    // phi_i(x_i, w_i) of Eq. (5), eye throughput included
  void reset(size_t hit_points) {
    M.assign(hit_points, 0.0);
    phi.assign(hit_points, Rgb());
  }
};

// One (deposit, hit point) pair a recorded path counted: the hit point, whose
// M_i grew by one, and what its phi_i received.
struct PhotonContribution {
  uint32_t hit_point;
  Rgb phi;
};

// Adds path's deposits with weight inv_F = 1/F(P). Returns how many
// (deposit, hit point) pairs were counted: > 0 means the path reached a
// hit point within its current radius ("visible", Table 1's UPS column).
// With `contributions`, the pairs are also appended to it, in the order
// they were added.
size_t record_photon_path(const PhotonPath& path, double inv_F, const std::vector<HitPoint>& hit_points,
                          const HitPointKdTree& tree, const Scene& scene, PhotonSums* sums,
                          std::vector<PhotonContribution>* contributions = nullptr);

// The same from the grid built over these hit points with their gather
// radii (the chain's recorded states, sppm/metropolis_shooter.h): the same
// (deposit, hit point) pairs, so the same sums bit for bit (each hit point
// receives its deposits in path order either way); `contributions` lists
// them in the grid's order.
size_t record_photon_path(const PhotonPath& path, double inv_F, const std::vector<HitPoint>& hit_points,
                          const MaxImportanceGrid& grid, const Scene& scene, PhotonSums* sums,
                          std::vector<PhotonContribution>* contributions = nullptr);

// Adds the pairs again, in their order: the very sums, bit for bit, that
// recording the same path with the same weight against the same hit points
// would add (a Markov chain's state recorded once more after a refused
// proposal, sppm/metropolis_shooter.h).
void add_contributions(const std::vector<PhotonContribution>& contributions, PhotonSums* sums);

}  // namespace ps
