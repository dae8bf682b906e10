// The adaptive mutation size d of Section 4.1 (adaptive Metropolis
// sampling, after RAPT; notes/equations.md, "Adaptation of the mutation size"):
// d starts at 1 and after each mutation
//   d <- clamp(d + (A - 0.234) / m, 1e-4, 1e3),  A = accepted / m,
// m counting the mutations so far. The formula is adapted_mutation_size in
// paper/metropolis_equations.h; this class keeps its counts.
#pragma once

#include <cstdint>

#include "paper/metropolis_equations.h"

namespace ps {

class MutationAdaptation {
 public:
  // initial_d must be finite and lie in [kMinMutationSize, kMaxMutationSize]:
  // a user's parameter, so anything else (d = 0, d < 0, NaN) throws
  // InputError (util/error.h).
  explicit MutationAdaptation(double initial_d = kInitialMutationSize);

  // Counts one mutation (accepted or not) and adapts d.
  void record(bool accepted);

  double d() const { return d_; }
  uint64_t mutations() const { return mutations_; }
  uint64_t accepted() const { return accepted_; }
  // A = accepted / m; 0 before the first mutation.
  double acceptance_rate() const;

 private:
  double d_;
  uint64_t mutations_ = 0, accepted_ = 0;
};

}  // namespace ps
