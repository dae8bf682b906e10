#include "sppm/metropolis_shooter.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "paper/metropolis_equations.h"
#include "sppm/path_targets.h"
#include "util/error.h"

namespace ps {

namespace {

constexpr uint64_t kChainStreamTag = 0x636861696eULL;  // "chain"
constexpr uint64_t kRaptShareStride = 16;

NormalizationEstimate make_normalization(const MetropolisSettings& s) {
  return s.normalization == NormalizationMode::frozen ? NormalizationEstimate::frozen_after(s.normalization_iterations)
                                                      : NormalizationEstimate::running();
}

}  // namespace

struct MetropolisShooter::PassView {
  const std::vector<HitPoint>& hit_points;
  const HitPointKdTree& tree;
  Real r_vis;
};

MetropolisShooter::MetropolisShooter(const RenderContext& ctx, PhotonShooting method, const MetropolisSettings& settings,
                                     int max_depth, uint64_t seed)
    : ctx_(ctx),
      method_(method),
      settings_(settings),
      max_depth_(max_depth),
      rng_(mix_seed(seed, kChainStreamTag)),
      chain_(size_t(photon_path_dimension(max_depth)), settings.exchange),
      normalization_(make_normalization(settings)) {
  if (method == PhotonShooting::ups) throw std::invalid_argument("MetropolisShooter: UPS has no chain");
}

// F of a candidate (tracing its path from u when `trace`): RAPT V(p), or
// the paper's M(p) U(p). Counts traced candidates for the visible share
// under r_vis (Table 1's second definition).
void MetropolisShooter::evaluate(ChainPath& p, const PassView& view, bool trace) {
  if (trace) trace_photon_path(ctx_, p.u.data(), max_depth_, &p.path);
  if (method_ == PhotonShooting::rapt) {
    p.F = visible_under_gather_radii(p.path, view.hit_points, view.tree) ? 1.0 : 0.0;
    // RAPT's target does not need r_vis: its share under r_vis is only a
    // statistic, so it is measured on every kRaptShareStride-th candidate
    // (a query per candidate would cost RAPT about 9 % of its time).
    if (trace && candidates_seen_++ % kRaptShareStride == 0) {
      ++record_.candidates;
      record_.candidates_visible += visible_under_radius(p.path, view.hit_points, view.tree, view.r_vis);
    }
  } else {
    p.F = scalar_importance_of_path(p.path, view.hit_points, view.tree, view.r_vis, m_of_pixel_);
    if (trace) {
      ++record_.candidates;
      record_.candidates_visible += p.F > 0;  // every pixel's m > 0, so M U > 0 exactly when U = 1
    }
  }
}

ChainPassRecord MetropolisShooter::run_pass(int64_t iteration, int64_t steps, const std::vector<HitPoint>& hit_points,
                                            const std::vector<Real>& radii, const HitPointKdTree& tree, Real r_vis,
                                            PhotonSums* sums) {
  for (Real r : radii)
    if (r > r_vis) throw std::logic_error("Section 4.3: the visibility radius must be >= every gather radius");
  if (method_ == PhotonShooting::ours && m_of_pixel_.size() != size_t(ctx_.width) * size_t(ctx_.height))
    throw std::logic_error("MetropolisShooter: the paper's method needs the scalar importance map first");

  record_ = ChainPassRecord{};
  record_.iteration = iteration;
  PassView view{hit_points, tree, r_vis};
  auto trace_and_evaluate = [&](ChainPath& p) { evaluate(p, view, true); };
  if (!chain_.initialized()) {
    uint64_t tries = settings_.max_initial_tries ? settings_.max_initial_tries : uint64_t(100) * uint64_t(steps);
    tries = std::max<uint64_t>(tries, uint64_t(settings_.initial_candidates));
    if (!chain_.initialize(rng_, trace_and_evaluate, tries, settings_.initial_candidates))
      throw RunError(ctx_.scene.path + ": no photon path reached a visible surface in " + std::to_string(tries) +
                     " uniform paths; the camera sees no lit surface (try more --photons or check the light)");
  } else {
    // The hit points are new this pass: the state's F is judged afresh.
    chain_.reevaluate_current([&](ChainPath& p) { evaluate(p, view, false); });
  }

  auto on_uniform = [&](const ChainPath& y) {
    ++uniform_paths_;
    uniform_visible_ += y.F > 0;
    if (method_ == PhotonShooting::ours) normalization_.add_uniform_path(y.F);  // Eq. (11)
  };
  const ChainCounters before = chain_.counters();
  for (int64_t k = 0; k < steps; ++k) {
    chain_.step(rng_, trace_and_evaluate, on_uniform);
    const ChainPath& x = chain_.current();
    ++record_.steps;
    if (!(x.F > 0)) continue;  // re-evaluated to F = 0: it adds nothing (r_vis >= every radius)
    double inv_F = chain_path_weight(x.F, method_ == PhotonShooting::rapt);  // Eq. (5)
    size_t counted = record_photon_path(x.path, inv_F, hit_points, tree, ctx_.scene, sums);
    record_.recorded_visible += counted > 0;
  }
  if (method_ == PhotonShooting::ours) normalization_.end_iteration();

  const ChainCounters& after = chain_.counters();
  record_.exchanges = after.exchanges_accepted - before.exchanges_accepted;
  record_.mutations = after.mutations - before.mutations;
  record_.mutations_accepted = after.mutations_accepted - before.mutations_accepted;
  record_.mutation_size = after.d;
  record_.image_scale = image_scale();
  return record_;
}

double MetropolisShooter::image_scale() const {
  if (method_ == PhotonShooting::rapt)
    return uniform_paths_ ? double(uniform_visible_) / double(uniform_paths_) : 0.0;
  return normalization_.available() ? normalization_.value() : 0.0;
}

}  // namespace ps
