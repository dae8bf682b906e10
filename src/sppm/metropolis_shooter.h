// Photon shooting by adaptive Metropolis with replica exchange (Section 4),
// for RAPT and for the paper's method: the photon pass that replaces UPS's
// "fresh uniform path, weight 1".
//
// Each path slot of a pass is one chain step (metropolis/
// replica_exchange_chain.h); the state after the step is recorded once,
// a refused proposal recording the previous state again:
//   RAPT: target V(p), visibility under the hit points' current gather
//         radii; recorded with weight 1, the pass's flux scaled by the
//         pass's own visible share of its uniform companion paths
//         (--rapt-share pass), or the photon image by one running share
//         over the whole run (running, as published: biased while the
//         radii shrink; notes/metropolis.md).
//   ours: target M(p) U(p), U under the fixed visibility radius r_vis;
//         recorded with weight 1 / M(p), the photon image scaled by f,
//         Eq. (11), from the uniform companion paths (F = M U / f, Eq. (5)).
#pragma once

#include <cstdint>
#include <vector>

#include "hitpoints/max_importance_grid.h"
#include "metropolis/normalization.h"
#include "metropolis/replica_exchange_chain.h"
#include "render/render_context.h"
#include "sppm/photon_gather.h"
#include "sppm/photon_path.h"
#include "util/deadline.h"
#include "util/option_table.h"

namespace ps {

class JsonObject;

enum class PhotonShooting { ups, rapt, ours };

// RAPT's visible share, in the option table's order (--rapt-share).
enum class RaptShare {
  pass,     // each pass's own share scales that pass's flux before Eq. (4): consistent
  running,  // one count over the run scales the image at display (as published)
};

// Defaults of the command line's options: the option table's (util/option_table.h).
struct MetropolisSettings {
  // mh: F-invariant (the published swap is biased for F = M U, notes/metropolis.md).
  ExchangeRule exchange = option_default<ExchangeRule>(option::exchange);
  // f of Eq. (11) running (the paper freezes it after 10 iterations).
  NormalizationMode normalization = option_default<NormalizationMode>(option::normalization);
  // RAPT: each pass's own visible share (RAPT as published: a running one).
  RaptShare rapt_share = option_default<RaptShare>(option::rapt_share);
  int normalization_iterations = kNormalizationIterations;
  // 1: the first visible uniform path (paper); K > 1: resampled by F among K.
  int initial_candidates = option_default<int>(option::initial_state);
  uint64_t max_initial_tries = 0;  // uniform paths tried for a first state; 0: 100 x photons per pass
};

// One chain pass's counters (--stats: the totals and the per-pass rows,
// notes/formats.md).
struct ChainPassRecord {
  int64_t iteration = 0;
  uint64_t steps = 0;
  uint64_t recorded_visible = 0;     // recorded states counted at some hit point within its current radius
  uint64_t candidates = 0;           // traced candidate paths (uniform and mutated); RAPT: every 16th
  uint64_t candidates_visible = 0;   // of those, visible under r_vis
  uint64_t exchanges = 0, mutations = 0, mutations_accepted = 0;
  double mutation_size = 0;          // d at the end of the pass
  // What the pass's flux phi_i is multiplied by before Eq. (4): RAPT with
  // --rapt-share pass its uniform companion paths' visible share, else 1.
  double flux_scale = 1;
  // What the chain's tau is multiplied by at display, at the end of the
  // pass: f (ours), the running visible share (RAPT, running) or 1 (RAPT, pass).
  double image_scale = 0;
};

// The passes' counts summed; iteration, mutation_size and image_scale are
// the last pass's (all zero without a pass).
ChainPassRecord sum_of_chain_passes(const std::vector<ChainPassRecord>& passes);

// Adds chain_paths, chain_recorded_visible_share, chain_candidates,
// chain_candidates_visible_share_rvis and, after at least one pass,
// acceptance_rate, mutations, exchanges, mutation_size, image_scale and
// chain_passes (the per-pass rows as arrays, flux_scale among them).
void add_counters(const std::vector<ChainPassRecord>& passes, JsonObject* out);

class MetropolisShooter {
 public:
  MetropolisShooter(const RenderContext& ctx, PhotonShooting method, const MetropolisSettings& settings, int max_depth,
                    uint64_t seed);

  // The paper's method: m per pixel (Eq. (10)), set once the maps exist.
  void set_scalar_importance(std::vector<double> m_of_pixel) { m_of_pixel_ = std::move(m_of_pixel); }

  // Runs `steps` chain steps against this pass's hit points and records the
  // states into *sums; the record's flux_scale is what the caller must
  // multiply the pass's phi by before Eq. (4). gather_radii[j] is hit point
  // j's radius, the one the tree was built with (ours records through the
  // grid, which needs them by hit point; RAPT does not read them). r_vis must be >= every hit point's gather radius
  // (the tree's largest) or photons could count through paths the target
  // calls invisible; that is checked (std::logic_error), as is a tree over
  // these hit points (and, by the grid's build, ours' one radius per hit
  // point: std::invalid_argument). Throws RunError
  // naming the scene when no first state is found. Once the deadline has
  // passed (util/deadline.h) the pass ends after fewer steps; the record's
  // steps are those run, the N of Eq. (3) for this pass. The search for the
  // first state asks the deadline too: past it, the pass runs no step and
  // the chain has no state yet (has_state).
  ChainPassRecord run_pass(int64_t iteration, int64_t steps, const std::vector<HitPoint>& hit_points,
                           const std::vector<Real>& gather_radii, const HitPointKdTree& tree, Real r_vis,
                           PhotonSums* sums,
                           const Deadline& deadline = Deadline());

  // What the chain's tau is multiplied by at display time; 0 until known.
  double image_scale() const;

  const ChainCounters& counters() const { return chain_.counters(); }
  // False until the first state is found.
  bool has_state() const { return chain_.initialized(); }
  const NormalizationEstimate& normalization() const { return normalization_; }

 private:
  struct ChainPath {
    std::vector<Real> u;
    double F = 0;
    size_t used = 0;  // the leading numbers of u its trace read (set by the chain)
    PhotonPath path;
  };
  struct PassView;  // the hit points and tree a pass evaluates against

  void evaluate(ChainPath& p, const PassView& view) const;
  void count_candidate(const ChainPath& p, const PassView& view);

  const RenderContext& ctx_;
  PhotonShooting method_;
  MetropolisSettings settings_;
  int max_depth_;
  Rng rng_;
  ReplicaExchangeChain<ChainPath> chain_;
  NormalizationEstimate normalization_;
  uint64_t uniform_paths_ = 0, uniform_visible_ = 0;  // RAPT's running ratio
  uint64_t candidates_seen_ = 0;
  std::vector<double> m_of_pixel_;
  MaxImportanceGrid grid_;  // this pass's hit points with their m and radii (ours: M(p) and the record)
  std::vector<PhotonContribution> state_contributions_;  // what recording the current state adds
  ChainPassRecord record_;
};

}  // namespace ps
