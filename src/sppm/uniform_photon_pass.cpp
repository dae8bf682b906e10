#include "sppm/uniform_photon_pass.h"

#include "sppm/path_targets.h"
#include "sppm/photon_path.h"
#include "util/json_writer.h"
#include "util/share.h"

namespace ps {

namespace {

// The counters of the k-th path of a pass, `counted` its (deposit, hit
// point) pairs within the current radii.
void count_path(const PhotonPath& path, size_t counted, int64_t k, const std::vector<HitPoint>& hit_points,
                const HitPointKdTree& tree, Real r_vis, UniformPassCounters* c) {
  ++c->paths;
  c->visible += counted > 0;
  c->photons_deposited += path.deposits.size();
  c->photons_counted += counted;
  c->rays += uint64_t(path.segments);
  if (k % kVisibilitySampleStride == 0) {
    ++c->sampled;
    c->sampled_visible_rvis += visible_under_radius(path, hit_points, tree, r_vis);
  }
}

}  // namespace

Rng uniform_pass_rng(uint64_t seed, int64_t iteration) {
  return Rng(mix_seed(seed ^ kPhotonStreamTag, uint64_t(iteration)));
}

void draw_uniform_path(Rng* rng, std::vector<Real>* u) {
  for (Real& v : *u) v = rng->uniform();
}

void add_counters(const UniformPassCounters& c, JsonObject* out) {
  out->add("uniform_pass_paths", c.paths)
      .add("uniform_pass_visible_share", share(c.visible, c.paths))
      .add("uniform_pass_visible_share_rvis", share(c.sampled_visible_rvis, c.sampled))
      .add("photons_deposited", c.photons_deposited)
      .add("photons_counted", c.photons_counted)
      .add("photon_rays", c.rays);
}

int64_t uniform_photon_pass(const RenderContext& ctx, uint64_t seed, int64_t iteration, int64_t photons, int max_depth,
                            const std::vector<HitPoint>& hit_points, const HitPointKdTree& tree, Real r_vis,
                            PhotonSums* sums, UniformPassCounters* counters, const Deadline& deadline,
                            std::vector<PhotonPath>* traced) {
  Rng rng = uniform_pass_rng(seed, iteration);
  std::vector<Real> u(size_t(photon_path_dimension(max_depth)));
  PhotonPath path;
  int64_t k = 0;
  for (; k < photons && !deadline.stops_before(k); ++k) {
    draw_uniform_path(&rng, &u);
    trace_photon_path(ctx, u.data(), max_depth, &path);
    if (traced) traced->push_back(path);
    size_t counted = record_photon_path(path, 1.0, hit_points, tree, ctx.scene, sums);  // 1/F = 1, Eq. (3)
    count_path(path, counted, k, hit_points, tree, r_vis, counters);
  }
  return k;
}

}  // namespace ps
