// The primary sample numbers of one candidate path of the Markov chain
// (replica_exchange_chain.h) as its evaluation reads them, and how far it
// read: the prefix the path decides by (notes/metropolis.md, "Numbers made
// when read").
//   made:      numbers already there (the state's own, read again when it
//              is re-evaluated against new hit points); reading past them
//              is a std::logic_error;
//   fresh:     a uniform candidate's numbers, made when first read:
//              u[j] = rng.uniform();
//   mutation:  numbers made when first read: for j below the state's
//              prefix, u[j] = the state's u[j] moved by the kernel
//              (mutation.h, move_state_numbers: mutate_primary_sample's
//              one draw per coordinate); from the prefix on fresh, u[j] =
//              rng.uniform() (mutate_prefix_and_resample_rest). A photon
//              path reads its numbers in order and stops, so the numbers
//              after what the candidate read are never made and their
//              draws not spent.
// Reading u[first .. first + count - 1] makes every number below first +
// count not made yet, in index order, so the draws follow the indices
// whatever the order of the reads; read() is how far the evaluation read
// (the chain's Path::used).
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "math/real.h"
#include "math/rng.h"
#include "metropolis/mutation.h"
#include "paper/metropolis_equations.h"
#include "util/tier.h"

namespace ps {

class CandidateNumbers {
 public:
  // u[0 .. made - 1] are there already (made <= n).
  static CandidateNumbers made(Real* u, size_t made, size_t n) {
    return CandidateNumbers(nullptr, 0, nullptr, 0, u, n, std::min(made, n), Tier::fast);
  }
  // Independent uniform numbers, u[j] = rng.uniform() (the companion chain's y).
  static CandidateNumbers fresh(Rng& rng, Real* u, size_t n) {
    return CandidateNumbers(&rng, 0.0f, nullptr, 0, u, n, 0, Tier::fast);
  }
  // The state's numbers `from`, of which it read the first from_used, moved
  // with size d (by the tier's twin of the move: the same numbers).
  static CandidateNumbers mutation(Rng& rng, double d, const Real* from, size_t from_used, Real* u, size_t n,
                                   Tier tier = Tier::fast) {
    return CandidateNumbers(&rng, mutation_exponent_in_float(d), from, std::min(from_used, n), u, n, 0, tier);
  }

  // u[first .. first + count - 1]; first + count <= n (std::invalid_argument).
  const Real* read(size_t first, size_t count) {
    const size_t end = first + count;
    if (end > n_ || end < first)
      throw std::invalid_argument("candidate numbers: reading " + std::to_string(count) + " from " +
                                  std::to_string(first) + " of " + std::to_string(n_));
    if (end > made_) make_until(end);
    read_ = std::max(read_, end);
    return u_ + first;
  }

  // How many leading numbers were read: u[0 .. read() - 1].
  size_t read() const { return read_; }

 private:
  CandidateNumbers(Rng* rng, float exponent, const Real* from, size_t from_used, Real* u, size_t n, size_t made,
                   Tier tier)
      : rng_(rng), exponent_(exponent), from_(from), from_used_(from_used), u_(u), n_(n), made_(made), tier_(tier) {}

  // u[made_ .. end - 1] in index order: the state's moved below its prefix, then fresh.
  void make_until(size_t end) {
    if (!rng_) throw std::logic_error("candidate numbers: reading past the numbers made");
    const size_t moved_end = std::min(from_used_, end);  // a fresh candidate has none (from_used_ = 0)
    if (made_ < moved_end) {
      if (tier_ == Tier::plain)
        move_state_numbers_plain(*rng_, exponent_, from_ + made_, u_ + made_, moved_end - made_);
      else
        move_state_numbers(*rng_, exponent_, from_ + made_, u_ + made_, moved_end - made_);
      made_ = moved_end;
    }
    for (; made_ < end; ++made_) u_[made_] = rng_->uniform();
  }

  Rng* rng_;           // the mutation's or the fresh candidate's; null: nothing more may be made
  float exponent_;     // the mutation's, mutation_exponent_in_float(d), once per proposal
  const Real* from_;   // the state's numbers (a mutation's)
  size_t from_used_;   // the state's prefix; 0 for a fresh candidate
  Real* u_;
  size_t n_, made_, read_ = 0;
  Tier tier_;
};

}  // namespace ps
