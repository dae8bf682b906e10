#include "sppm/metropolis_shooter.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "paper/metropolis_equations.h"
#include "sppm/path_targets.h"
#include "util/error.h"
#include "util/json_writer.h"
#include "util/share.h"

namespace ps {

namespace {

constexpr uint64_t kChainStreamTag = 0x636861696eULL;  // "chain"
constexpr uint64_t kRaptShareStride = 16;

// The chain's candidate numbers as the photon trace reads them.
struct ChainNumbers final : PrimarySampleSource {
  CandidateNumbers& numbers;
  explicit ChainNumbers(CandidateNumbers& n) : numbers(n) {}
  const Real* block(int first, int count) override { return numbers.read(size_t(first), size_t(count)); }
};

// Moves that replaced the chain's state: while it stays, the state does.
uint64_t accepted_moves(const ChainCounters& c) { return c.exchanges_accepted + c.mutations_accepted; }

NormalizationEstimate make_normalization(const MetropolisSettings& s) {
  return s.normalization == NormalizationMode::frozen ? NormalizationEstimate::frozen_after(s.normalization_iterations)
                                                      : NormalizationEstimate::running();
}

}  // namespace

struct MetropolisShooter::PassView {
  const std::vector<HitPoint>& hit_points;
  const HitPointKdTree& tree;
  Real r_vis;
  const std::vector<double>& m_of_pixel;  // ours: Eq. (10)'s m
  const MaxImportanceGrid* grid;          // ours, fast tier: the hit points with their m (else null)
};

MetropolisShooter::MetropolisShooter(const RenderContext& ctx, PhotonShooting method, const MetropolisSettings& settings,
                                     int max_depth, uint64_t seed)
    : ctx_(ctx),
      method_(method),
      settings_(settings),
      max_depth_(max_depth),
      rng_(mix_seed(seed, kChainStreamTag)),
      chain_(size_t(photon_path_dimension(max_depth)), settings.exchange, kInitialMutationSize, ctx.tier()),
      normalization_(make_normalization(settings)) {
  if (method == PhotonShooting::ups) throw std::invalid_argument("MetropolisShooter: UPS has no chain");
}

// F of a candidate whose path is traced: RAPT V(p), or the paper's M(p) U(p).
void MetropolisShooter::evaluate(ChainPath& p, const PassView& view) const {
  if (method_ == PhotonShooting::rapt)
    p.F = visible_under_gather_radii(p.path, view.hit_points, view.tree) ? 1.0 : 0.0;
  else if (view.grid)
    p.F = scalar_importance_of_path(p.path, *view.grid);
  else
    p.F = scalar_importance_of_path(p.path, view.hit_points, view.m_of_pixel, view.tree, view.r_vis);
}

// The traced candidates visible under r_vis (Table 1's second definition).
// The paper's F tells it: every pixel's m > 0, so M U > 0 exactly when
// U = 1. RAPT's target does not need r_vis: its share is only a statistic,
// so it is measured on every kRaptShareStride-th candidate: a query per
// candidate would add a kd-tree walk per deposit to every step of RAPT for
// a statistic a sample estimates as well (notes/speed.md, "Chain step").
void MetropolisShooter::count_candidate(const ChainPath& p, const PassView& view) {
  if (method_ == PhotonShooting::ours) {
    ++record_.candidates;
    record_.candidates_visible += p.F > 0;
  } else if (candidates_seen_++ % kRaptShareStride == 0) {
    ++record_.candidates;
    record_.candidates_visible += visible_under_radius(p.path, view.hit_points, view.tree, view.r_vis);
  }
}

ChainPassRecord MetropolisShooter::run_pass(int64_t iteration, int64_t steps, const std::vector<HitPoint>& hit_points,
                                            const std::vector<Real>& gather_radii, const HitPointKdTree& tree,
                                            Real r_vis, PhotonSums* sums, const Deadline& deadline) {
  if (tree.max_radius() > r_vis)
    throw std::logic_error("Section 4.3: the visibility radius must be >= every gather radius");
  if (tree.size() != hit_points.size())
    throw std::logic_error("MetropolisShooter: the tree must be over this pass's hit points");
  if (method_ == PhotonShooting::ours && m_of_pixel_.size() != size_t(ctx_.width) * size_t(ctx_.height))
    throw std::logic_error("MetropolisShooter: the paper's method needs the scalar importance map first");

  record_ = ChainPassRecord{};
  record_.iteration = iteration;
  // Ours' fast tier answers M(p) and records its states from a grid over
  // this pass's hit points; the plain tier asks the tree (the same answers).
  const bool use_grid = method_ == PhotonShooting::ours && ctx_.tier() == Tier::fast;
  if (use_grid) grid_.build(hit_points, m_of_pixel_, r_vis, gather_radii);
  PassView view{hit_points, tree, r_vis, m_of_pixel_, use_grid ? &grid_ : nullptr};
  auto trace_and_evaluate = [&](ChainPath& p, CandidateNumbers& numbers) {
    ChainNumbers source(numbers);  // the trace makes only the numbers it reads
    trace_photon_path(ctx_, source, max_depth_, &p.path);
    evaluate(p, view);
    count_candidate(p, view);
  };
  // The pass's deadline, asked as the pass asks it: a search past the
  // budget or an interrupt ends the pass with no step, still searching.
  bool searching = false;
  if (!chain_.initialized()) {
    uint64_t tries = settings_.max_initial_tries ? settings_.max_initial_tries : uint64_t(100) * uint64_t(steps);
    tries = std::max<uint64_t>(tries, uint64_t(settings_.initial_candidates));
    auto stop_before = [&](uint64_t t) { return searching = deadline.stops_before(int64_t(t)); };
    if (!chain_.initialize(rng_, trace_and_evaluate, tries, settings_.initial_candidates, stop_before) && !searching)
      throw RunError(ctx_.scene.path + ": no photon path reached a visible surface in " + std::to_string(tries) +
                     " uniform paths; the camera sees no lit surface (try more --photons or check the light)");
  } else {
    // The hit points are new this pass: the state's F is judged afresh.
    chain_.reevaluate_current([&](ChainPath& p, CandidateNumbers&) { evaluate(p, view); });
  }

  uint64_t pass_uniform = 0, pass_visible = 0;
  auto on_uniform = [&](const ChainPath& y) {
    ++uniform_paths_;
    uniform_visible_ += y.F > 0;
    ++pass_uniform;
    pass_visible += y.F > 0;
    if (method_ == PhotonShooting::ours) normalization_.add_uniform_path(y.F);  // Eq. (11)
  };
  const ChainCounters before = chain_.counters();
  // The current state's pairs against this pass's hit points: a state
  // recorded again (a refused proposal or exchange) adds them again, the
  // same sums as gathering it anew (photon_gather.h).
  bool state_recorded = false;
  int64_t k = 0;
  for (; k < steps && !searching && !deadline.stops_before(k); ++k) {
    const uint64_t moves = accepted_moves(chain_.counters());
    chain_.step(rng_, trace_and_evaluate, on_uniform);
    const ChainPath& x = chain_.current();
    if (accepted_moves(chain_.counters()) != moves) state_recorded = false;
    if (!(x.F > 0)) continue;  // re-evaluated to F = 0: it adds nothing (r_vis >= every radius)
    if (!state_recorded) {
      double inv_F = chain_path_weight(x.F, method_ == PhotonShooting::rapt);  // Eq. (5)
      state_contributions_.clear();
      // With a grid, through the grid (the same sums as the tree's, bit for
      // bit: photon_gather.h).
      if (use_grid)
        record_photon_path(x.path, inv_F, hit_points, grid_, ctx_.scene, sums, &state_contributions_);
      else
        record_photon_path(x.path, inv_F, hit_points, tree, ctx_.scene, sums, &state_contributions_);
      state_recorded = true;
    } else {
      add_contributions(state_contributions_, sums);
    }
    record_.recorded_visible += !state_contributions_.empty();
  }
  if (method_ == PhotonShooting::ours) normalization_.end_iteration();

  const ChainCounters& after = chain_.counters();
  record_.steps = uint64_t(k);
  record_.exchanges = after.exchanges_accepted - before.exchanges_accepted;
  record_.mutations = after.mutations - before.mutations;
  record_.mutations_accepted = after.mutations_accepted - before.mutations_accepted;
  record_.mutation_size = after.d;
  // RAPT's F normalized on this pass's visible set is V / P_i(V), so Eq.
  // (5)'s 1/F of a recorded (visible) path is P_i(V), estimated by this
  // pass's companion paths (notes/metropolis.md, "RAPT's visible share").
  if (method_ == PhotonShooting::rapt && settings_.rapt_share == RaptShare::pass)
    record_.flux_scale = share(pass_visible, pass_uniform);
  record_.image_scale = image_scale();
  return record_;
}

double MetropolisShooter::image_scale() const {
  if (method_ == PhotonShooting::rapt)
    return settings_.rapt_share == RaptShare::pass ? 1.0 : share(uniform_visible_, uniform_paths_);
  return normalization_.available() ? normalization_.value() : 0.0;
}

ChainPassRecord sum_of_chain_passes(const std::vector<ChainPassRecord>& passes) {
  ChainPassRecord sum;
  for (const ChainPassRecord& p : passes) {
    sum.steps += p.steps;
    sum.recorded_visible += p.recorded_visible;
    sum.candidates += p.candidates;
    sum.candidates_visible += p.candidates_visible;
    sum.exchanges += p.exchanges;
    sum.mutations += p.mutations;
    sum.mutations_accepted += p.mutations_accepted;
  }
  if (!passes.empty()) {
    sum.iteration = passes.back().iteration;
    sum.mutation_size = passes.back().mutation_size;
    sum.image_scale = passes.back().image_scale;
  }
  return sum;
}

void add_counters(const std::vector<ChainPassRecord>& passes, JsonObject* out) {
  const ChainPassRecord all = sum_of_chain_passes(passes);
  out->add("chain_paths", all.steps)
      .add("chain_recorded_visible_share", share(all.recorded_visible, all.steps))
      .add("chain_candidates", all.candidates)
      .add("chain_candidates_visible_share_rvis", share(all.candidates_visible, all.candidates));
  if (passes.empty()) return;
  out->add("acceptance_rate", share(all.mutations_accepted, all.mutations))
      .add("mutations", all.mutations)
      .add("exchanges", all.exchanges)
      .add("mutation_size", all.mutation_size)
      .add("image_scale", all.image_scale);
  std::vector<double> iteration, acceptance, d, exchanges, flux_scale, scale, recorded_share, candidate_share;
  for (const ChainPassRecord& p : passes) {
    iteration.push_back(double(p.iteration));
    acceptance.push_back(share(p.mutations_accepted, p.mutations));
    d.push_back(p.mutation_size);
    exchanges.push_back(double(p.exchanges));
    flux_scale.push_back(p.flux_scale);
    scale.push_back(p.image_scale);
    recorded_share.push_back(share(p.recorded_visible, p.steps));
    candidate_share.push_back(share(p.candidates_visible, p.candidates));
  }
  JsonObject rows;
  rows.add("iteration", iteration).add("acceptance_rate", acceptance).add("mutation_size", d)
      .add("exchanges", exchanges).add("flux_scale", flux_scale).add("image_scale", scale).add("recorded_visible_share", recorded_share)
      .add("candidates_visible_share_rvis", candidate_share);
  out->add("chain_passes", rows);
}

}  // namespace ps
