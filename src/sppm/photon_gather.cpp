#include "sppm/photon_gather.h"

#include "paper/sppm_equations.h"
#include "render/bsdf.h"

namespace ps {

size_t record_photon_path(const PhotonPath& path, double inv_F, const std::vector<HitPoint>& hit_points,
                          const HitPointKdTree& tree, const Scene& scene, PhotonSums* sums,
                          std::vector<PhotonContribution>* contributions) {
  size_t counted = 0;
  for (const PhotonDeposit& d : path.deposits) {
    tree.for_each_containing(d.p, [&](uint32_t j) {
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

void add_contributions(const std::vector<PhotonContribution>& contributions, PhotonSums* sums) {
  for (const PhotonContribution& c : contributions) {
    sums->M[c.hit_point] += 1;
    sums->phi[c.hit_point] += c.phi;
  }
}

}  // namespace ps
