// The Markov chain of the paper's Section 4 (pseudocode of Section 4.4),
// independent of rendering: a target chain over primary sample space
// u in [0,1)^D whose states should follow F, fed by a companion chain of
// independent uniform paths (replica exchange, Section 4.1), with the
// adaptive mutation of mutation.h for the steps where the uniform path is
// invisible. Readings: notes/equations.md, "Replica exchange".
//
// Path is the caller's type with at least
//   std::vector<Real> u;   // the D primary sample numbers (after used: stale or never made, never read)
//   double F;              // F >= 0, the UNNORMALIZED target (M * U, or RAPT's 0/1 V)
//   size_t used;           // how many leading numbers u[0..used-1] F read (set by the chain)
// plus any data the evaluation caches (e.g. the photon deposits), which
// travels with the path when states are swapped. The chain owns three Paths
// (current, uniform candidate, mutation proposal) and only swaps them, so a
// step allocates nothing once the caller's data has reached its capacity.
//
// eval(Path& p, CandidateNumbers& u) computes p.F (and the caller's data)
// from the numbers it reads through u.read (candidate_numbers.h); the chain
// then sets p.used to the prefix read, u.read(). F must be finite and >= 0
// (else std::invalid_argument), and eval must not resize p.u. What eval
// reads must decide itself: F depends on the numbers read only, and which
// are read depends on them only (a photon path reads its numbers in order
// and stops; photon_path.h). Then under the target the numbers after the
// prefix are independent and uniform: a mutation's proposal gets fresh
// ones there, and a proposal or a uniform candidate makes a number only
// when its evaluation reads it
// (notes/metropolis.md, "Coordinates no path reads" and "Numbers made when
// read", for why this keeps F and leaving them unmoved would not). An
// eval(Path& p) that takes the path alone reads all D numbers (used = D).
// The chain's paths start with used = D.
//
// One step (Section 4.4's loop body):
//   y := uniform path; eval(y); on_uniform(y)
//   if F(y) > 0:   exchange. paper: x := y unconditionally (as published);
//                  mh: x := y with probability min(1, F(y)/F(x)) (Eq. (12)
//                  with the uniform proposal, which is symmetric). The
//                  mutation does not run in this step.
//   else:          x' := mutate(x, d); eval(x'); x := x' with probability
//                  min(1, F(x')/F(x)) (Eq. (12)); adapt d.
// Why the two rules: each step is a mixture, with the x-independent weight
// p = P(F(y) > 0), of an exchange kernel and the mutation kernel. The
// mutation kernel leaves F invariant. The mh exchange is an independence
// Metropolis-Hastings step with the uniform proposal restricted to
// {F > 0}, also F-invariant, so the mixture keeps F. The paper's exchange
// jumps to a uniform point of {F > 0} whatever x is, so its chain's
// stationary law pi solves pi = p U_V + (1 - p) pi K, U_V the uniform law on
// V = {F > 0} and K the mutation kernel:
//   pi = p sum_{n >= 0} (1 - p)^n U_V K^n,
// which is F normalized if and only if F is constant on V, a 0/1 target as
// RAPT's (if pi = F/f, then F/f = p U_V + (1 - p) (F/f) K = p U_V +
// (1 - p) F/f forces F/f = U_V). With F > 0 everywhere (p = 1) the mutation
// never runs and pi = U_V = uniform, whatever F is.
// tests/test_replica_exchange_chain.cpp measures both rules, and solves this
// equation numerically on 1-D targets: the paper chain's histogram matches
// pi, not F.
//
// Order of the random draws (all from the one Rng passed in), so a seed
// gives the same chain bit for bit:
//   step():       one rng.uniform() per number y's evaluation reads, made
//                 in index order as it reads (candidate_numbers.h, fresh):
//                 y.u[0 .. y.used - 1], D of them for an eval of the path
//                 alone;
//                 y visible:   mh: one rng.uniform_double() (the acceptance
//                              test eps < a, drawn even when a = 1);
//                              paper: none;
//                 y invisible: one draw per number the proposal's
//                              evaluation reads, made in index order as it
//                              reads (candidate_numbers.h): below the
//                              current state's used one next_u32() (sign
//                              and xi, mutation.h), from it on one
//                              uniform(); then one uniform_double() for
//                              eps < a.
//   initialize(): per candidate one rng.uniform() per number it reads, as
//                 y's; with resample_count > 1, one more uniform_double()
//                 after each candidate with F > 0.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "math/real.h"
#include "math/rng.h"
#include "metropolis/candidate_numbers.h"
#include "metropolis/mutation_adaptation.h"
#include "paper/metropolis_equations.h"

namespace ps {

enum class ExchangeRule {
  paper,  // a visible uniform y becomes the state unconditionally (as published)
  mh,     // accepted with probability min(1, F(y)/F(x)): keeps F invariant
};

struct ChainCounters {
  uint64_t steps = 0;
  uint64_t exchanges_proposed = 0;  // steps whose uniform y was visible
  uint64_t exchanges_accepted = 0;
  uint64_t mutations = 0;           // steps whose uniform y was invisible
  uint64_t mutations_accepted = 0;
  uint64_t uniform_candidates = 0;  // uniform paths drawn by step() (one per step)
  uint64_t uniform_visible = 0;     // of those, with F > 0
  // Uniform paths drawn by initialize(); not reported through on_uniform and
  // not in uniform_candidates (the first-visible search stops on success,
  // which would bias a visible/all ratio).
  uint64_t initialization_candidates = 0;
  double d = kInitialMutationSize;  // the current mutation size
};

template <class Path>
class ReplicaExchangeChain {
 public:
  // dimension = D >= 1 (std::invalid_argument); initial_d as in
  // MutationAdaptation (InputError outside [1e-4, 1e3]); the tier picks the
  // twin of the mutation's move (candidate_numbers.h: the same numbers).
  ReplicaExchangeChain(size_t dimension, ExchangeRule rule,
                       double initial_d = kInitialMutationSize, Tier tier = Tier::fast)
      : dimension_(dimension), rule_(rule), tier_(tier), adaptation_(initial_d) {
    if (dimension == 0)
      throw std::invalid_argument("replica exchange chain: dimension must be >= 1");
    current_.u.assign(dimension, Real(0));
    uniform_.u.assign(dimension, Real(0));
    proposal_.u.assign(dimension, Real(0));
    current_.F = uniform_.F = proposal_.F = 0;
    current_.used = uniform_.used = proposal_.used = dimension;
    counters_.d = adaptation_.d();
  }

  // The first state (Section 4.4, InitPhotonPath):
  //  resample_count = 1: the paper's first visible uniform path, trying at
  //    most max_tries; false if none had F > 0 (then the chain stays
  //    uninitialized and step() throws).
  //  resample_count = K > 1: draws exactly K uniform paths and picks one with
  //    probability F_k / sum F (notes/equations.md, "Replica exchange": the
  //    first state resampled from K uniform paths by M * U); false if all F = 0.
  //    max_tries must be >= K: it bounds the evaluated paths in both modes.
  // resample_count < 1 or max_tries < resample_count: std::invalid_argument.
  // stop_before(t), asked before candidate t (0-based) is drawn, ends the
  // search early (a time budget, an interrupt): false, uninitialized, the
  // candidates drawn so far consumed from rng as without it.
  template <class Eval>
  bool initialize(Rng& rng, Eval&& eval, uint64_t max_tries, int resample_count = 1) {
    return initialize(rng, eval, max_tries, resample_count, [](uint64_t) { return false; });
  }
  template <class Eval, class StopBefore>
  bool initialize(Rng& rng, Eval&& eval, uint64_t max_tries, int resample_count, StopBefore&& stop_before) {
    if (resample_count < 1)
      throw std::invalid_argument("replica exchange chain: resample_count must be >= 1, got " +
                                  std::to_string(resample_count));
    if (max_tries < uint64_t(resample_count))
      throw std::invalid_argument("replica exchange chain: max_tries " +
                                  std::to_string(max_tries) + " < resample_count " +
                                  std::to_string(resample_count));
    initialized_ = false;
    if (resample_count == 1) {
      for (uint64_t t = 0; t < max_tries && !stop_before(t); ++t) {
        draw_uniform_candidate(rng, eval);
        ++counters_.initialization_candidates;
        if (uniform_.F > 0) {
          swap_paths(current_, uniform_);
          initialized_ = true;
          break;
        }
      }
      return initialized_;
    }
    double total_F = 0;
    for (int k = 0; k < resample_count; ++k) {
      if (stop_before(uint64_t(k))) return initialized_ = false;  // a pick among fewer than K is not the rule
      draw_uniform_candidate(rng, eval);
      ++counters_.initialization_candidates;
      if (!(uniform_.F > 0)) continue;
      total_F += uniform_.F;
      // Weighted reservoir of size one: candidate k replaces the pick with
      // probability F_k / (F_1 + ... + F_k), which leaves every candidate
      // picked with probability F_k / sum F. The first visible one has ratio 1.
      if (rng.uniform_double() < uniform_.F / total_F) swap_paths(current_, uniform_);
      initialized_ = true;
    }
    return initialized_;
  }

  // One step of Section 4.4's loop (see the top of this file). on_uniform(y)
  // sees every uniform candidate, before any swap (Eq. (11) and RAPT's
  // visible/all count need them all). Afterwards current() is the state to
  // record, once (a refused proposal records the previous state again).
  template <class Eval, class OnUniform>
  void step(Rng& rng, Eval&& eval, OnUniform&& on_uniform) {
    require_initialized("step");
    ++counters_.steps;
    // The companion chain's state: an independent uniform path (Section 4.1).
    draw_uniform_candidate(rng, eval);
    ++counters_.uniform_candidates;
    on_uniform(static_cast<const Path&>(uniform_));
    if (uniform_.F > 0) {
      ++counters_.uniform_visible;
      ++counters_.exchanges_proposed;
      if (accept_exchange(rng)) {
        swap_paths(current_, uniform_);
        ++counters_.exchanges_accepted;
      }
      return;
    }
    // y is invisible: adaptive Metropolis on the current state.
    ++counters_.mutations;
    // The numbers after the state's prefix are fresh uniform ones: under the
    // target they are independent of everything (notes/metropolis.md).
    evaluate(eval, proposal_,
             CandidateNumbers::mutation(rng, adaptation_.d(), current_.u.data(), current_.used,
                                        proposal_.u.data(), dimension_, tier_));
    bool accepted =
        rng.uniform_double() < acceptance_probability(current_.F, proposal_.F);  // Eq. (12)
    if (accepted) {
      swap_paths(current_, proposal_);
      ++counters_.mutations_accepted;
    }
    adaptation_.record(accepted);
    counters_.d = adaptation_.d();
  }

  // Re-evaluates the current state (SPPM re-traces the hit points every
  // pass, so the state is judged against the new hit points at the start of
  // each pass: notes/equations.md, "Replica exchange"). If F dropped to 0, the
  // next proposal with F > 0 is accepted under both rules and both moves,
  // because acceptance_probability(0, F' > 0) = 1 (paper/metropolis_equations.h).
  // Until then current().F is 0: such a state deposits no photon within any
  // gather radius (r_vis >= every gather radius), so the caller records it
  // as a zero contribution and must not divide by its F.
  template <class Eval>
  void reevaluate_current(Eval&& eval) {
    require_initialized("reevaluate_current");
    const size_t used = current_.used;
    evaluate(eval, current_, CandidateNumbers::made(current_.u.data(), used, dimension_));
    current_.used = used;  // the same numbers decide the same prefix, whatever eval read again
  }

  const Path& current() const { return current_; }
  const ChainCounters& counters() const { return counters_; }
  double mutation_size() const { return adaptation_.d(); }
  ExchangeRule rule() const { return rule_; }
  size_t dimension() const { return dimension_; }
  bool initialized() const { return initialized_; }

 private:
  static void swap_paths(Path& a, Path& b) {
    using std::swap;
    swap(a, b);
  }

  void require_initialized(const char* what) const {
    if (!initialized_)
      throw std::logic_error(std::string("replica exchange chain: ") + what +
                             " before a successful initialize()");
  }

  template <class Eval>
  void evaluate(Eval& eval, Path& p, CandidateNumbers numbers) {
    if constexpr (std::is_invocable_v<Eval&, Path&, CandidateNumbers&>) {
      eval(p, numbers);
    } else {
      numbers.read(0, dimension_);
      eval(p);
    }
    if (p.u.size() != dimension_)
      throw std::invalid_argument("replica exchange chain: eval resized the path's u");
    p.used = numbers.read();
    if (!(p.F >= 0) || !std::isfinite(p.F))
      throw std::invalid_argument("replica exchange chain: eval gave F = " +
                                  std::to_string(p.F) + ", must be finite and >= 0");
  }

  template <class Eval>
  void draw_uniform_candidate(Rng& rng, Eval& eval) {
    // Made when read, as a proposal's: y's numbers after what it read are
    // never read, by y or by a later move (notes/metropolis.md, "Numbers
    // made when read").
    evaluate(eval, uniform_, CandidateNumbers::fresh(rng, uniform_.u.data(), dimension_));
  }

  bool accept_exchange(Rng& rng) {
    if (rule_ == ExchangeRule::paper) return true;  // Section 4.4, as published
    // The uniform proposal is symmetric, so Eq. (12) applies as it stands.
    return rng.uniform_double() < acceptance_probability(current_.F, uniform_.F);
  }

  size_t dimension_;
  ExchangeRule rule_;
  Tier tier_;
  MutationAdaptation adaptation_;
  bool initialized_ = false;
  ChainCounters counters_;
  Path current_, uniform_, proposal_;
};

}  // namespace ps
