// The primary-sample-space mutation of the Metropolis photon shooting
// (Section 4.1; notes/equations.md, "Mutation", after RAPT):
// every coordinate moves,
//   u'_j = u_j +/- xi_j^(1/d + 1),  sign +/- with probability 1/2,  wrapped into [0,1),
// xi_j uniform in [0,1), d the (adapted) mutation size. The displacement on
// the torus [0,1) has a law that does not depend on u and is symmetric under
// t -> -t, so T(u -> u') = T(u' -> u) and T cancels in Eq. (12).
//
// Real is float: the sum is formed in double and rounded once. A value that
// rounds to 1.0 is the point 1 = 0 of the torus and is stored as 0, so a
// coordinate is always in [0, 1) and never NaN (for u in [0,1) and valid d).
#pragma once

#include <cstddef>

#include "math/real.h"
#include "math/rng.h"

namespace ps {

// v in (-1, 2) wrapped into [0, 1) and rounded to Real. Values outside
// (-1, 2), or NaN, throw std::invalid_argument.
Real wrap_to_unit_interval(double v);

// One coordinate: wrap(u + offset) if positive, else wrap(u - offset).
// u must lie in [0, 1) and offset in [0, 1) (std::invalid_argument).
Real mutate_coordinate(Real u, bool positive, double offset);

// Writes the mutation of the n numbers u[0..n-1] into u_out[0..n-1] (u_out
// may equal u). d must be finite and > 0 (std::invalid_argument).
// Order of random draws, per coordinate j = 0, 1, ..., n-1:
//   1. rng.uniform() < 0.5 -> sign +, else -     (one 32-bit draw)
//   2. xi = rng.uniform_double()                  (two 32-bit draws)
// so a mutation consumes exactly 3 n 32-bit numbers.
void mutate_primary_sample(Rng& rng, double d, const Real* u, Real* u_out, size_t n);

// The chain's mutation when F reads only a prefix of u (metropolis/
// replica_exchange_chain.h, notes/metropolis.md, "Coordinates no path
// reads"): u[0..used-1] mutated as above, u_out[used..n-1] drawn fresh,
// u_out[j] = rng.uniform(). Draws: those of mutate_primary_sample(rng, d,
// u, u_out, used), then one 32-bit draw per j = used, ..., n-1, so
// 3 used + (n - used) in all. used <= n (else std::invalid_argument).
void mutate_prefix_and_resample_rest(Rng& rng, double d, const Real* u, Real* u_out, size_t used, size_t n);

}  // namespace ps
