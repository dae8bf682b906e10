#include "sppm/photon_gather.h"

#include "paper/sppm_equations.h"
#include "render/bsdf.h"

namespace ps {

namespace {

// Eq. (3)/(5) for every (deposit, hit point) pair that for_each_containing(d,
// visit) offers: visit(j) for the hit points j with d.p within R_j.
template <typename ForEachContaining>
size_t record_deposits(const PhotonPath& path, double inv_F, const std::vector<HitPoint>& hit_points,
                       const Scene& scene, PhotonSums* sums, std::vector<PhotonContribution>* contributions,
                       ForEachContaining&& for_each_containing) {
  size_t counted = 0;
  for (const PhotonDeposit& d : path.deposits) {
    for_each_containing(d, [&](uint32_t j) {
      const HitPoint& hp = hit_points[j];
      if (dot(d.wi, hp.n) <= 0) return;  // from behind the hit point's surface
      const Material& m = scene.materials[hp.material];
      sums->M[j] += 1;
      // f_r times the photon's shading cosine per geometric cosine (1 where flat)
      const Rgb phi = hp.beta * photon_flux_contribution(diffuse_brdf(m) * d.shading, d.flux, inv_F);  // Eq. (5)
      sums->phi[j] += phi;
      if (contributions) contributions->push_back(PhotonContribution{j, phi});
      ++counted;
    });
  }
  return counted;
}

}  // namespace

size_t record_photon_path(const PhotonPath& path, double inv_F, const std::vector<HitPoint>& hit_points,
                          const HitPointKdTree& tree, const Scene& scene, PhotonSums* sums,
                          std::vector<PhotonContribution>* contributions) {
  return record_deposits(path, inv_F, hit_points, scene, sums, contributions,
                         [&](const PhotonDeposit& d, auto&& visit) { tree.for_each_containing(d.p, visit); });
}

size_t record_photon_path(const PhotonPath& path, double inv_F, const std::vector<HitPoint>& hit_points,
                          const MaxImportanceGrid& grid, const Scene& scene, PhotonSums* sums,
                          std::vector<PhotonContribution>* contributions) {
  // The grid applies the facing test by groups of one normal; record_deposits
  // applies it again, the same test, so both lookups share one body.
  return record_deposits(path, inv_F, hit_points, scene, sums, contributions, [&](const PhotonDeposit& d, auto&& visit) {
    grid.for_each_containing_facing(d.p, d.wi, visit);
  });
}

void add_contributions(const std::vector<PhotonContribution>& contributions, PhotonSums* sums) {
  for (const PhotonContribution& c : contributions) {
    sums->M[c.hit_point] += 1;
    sums->phi[c.hit_point] += c.phi;
  }
}

}  // namespace ps
