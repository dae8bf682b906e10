// The primary-sample-space mutation of the Metropolis photon shooting
// (Section 4.1; notes/equations.md, "Mutation", after RAPT):
// every coordinate moves,
//   u'_j = u_j +/- xi_j^(1/d + 1),  sign +/- with probability 1/2,  wrapped into [0,1),
// xi_j uniform in [0,1), d the (adapted) mutation size. The displacement on
// the torus [0,1) has a law that does not depend on u and is symmetric under
// t -> -t, so T(u -> u') = T(u' -> u) and T cancels in Eq. (12).
//
// One 32-bit draw per coordinate gives the sign (its lowest bit) and xi
// (its top 24 bits, rng.uniform()'s float of them), and the offset is
// computed in float (paper/metropolis_equations.h,
// mutation_offset_in_float): the law of xi^(1/d + 1) to float precision,
// from a third of the draws of xi in double.
// Real is float: the sum is formed in double and rounded once. A value that
// rounds to 1.0 is the point 1 = 0 of the torus and is stored as 0, so a
// coordinate is always in [0, 1) and never NaN (for u in [0,1) and valid d).
#pragma once

#include <cstddef>
#include <cstdint>

#include "math/real.h"
#include "math/rng.h"

namespace ps {

// v in (-1, 2) wrapped into [0, 1) and rounded to Real. Values outside
// (-1, 2), or NaN, throw std::invalid_argument.
Real wrap_to_unit_interval(double v);

// One coordinate: wrap(u + offset) if positive, else wrap(u - offset).
// u must lie in [0, 1) and offset in [0, 1) (std::invalid_argument).
Real mutate_coordinate(Real u, bool positive, double offset);

// A coordinate's sign and xi from one 32-bit draw b: positive when b's
// lowest bit is 1, xi = (b >> 8) 2^-24 (the float rng.uniform() makes of
// b). The two use disjoint bits of b: independent, each uniform.
struct MutationDraw {
  bool positive;
  float xi;
};
inline MutationDraw mutation_draw(uint32_t b) { return MutationDraw{(b & 1u) != 0, float(b >> 8) * 0x1p-24f}; }

// Writes the mutation of the n numbers u[0..n-1] into u_out[0..n-1] (u_out
// may equal u). d must be finite and > 0 (std::invalid_argument).
// Random draws: per coordinate j = 0, 1, ..., n-1 one rng.next_u32(), read
// by mutation_draw; the offset is mutation_offset_in_float(xi,
// mutation_exponent_in_float(d)). So a mutation consumes exactly n 32-bit
// numbers. Every u[j] outside [0, 1) throws std::invalid_argument, before
// any draw.
void mutate_primary_sample(Rng& rng, double d, const Real* u, Real* u_out, size_t n);

// The same moves with the exponent given and u unchecked: the chain's
// proposal (candidate_numbers.h) moves its state's numbers, which were all
// made in [0, 1) (rng.uniform() or a move, whose wrap stores [0, 1)), a
// block at a time. The plain tier's: one coordinate at a time, its draw,
// offset and move; the fast tier's: the same draws in the same order and
// the same values, a group of coordinates at a time.
void move_state_numbers_plain(Rng& rng, float exponent, const Real* u, Real* u_out, size_t n);
void move_state_numbers(Rng& rng, float exponent, const Real* u, Real* u_out, size_t n);

// The chain's mutation when F reads only a prefix of u (metropolis/
// replica_exchange_chain.h, notes/metropolis.md, "Coordinates no path
// reads"): u[0..used-1] mutated as above, u_out[used..n-1] drawn fresh,
// u_out[j] = rng.uniform(). Draws: those of mutate_primary_sample(rng, d,
// u, u_out, used), then one 32-bit draw per j = used, ..., n-1, so n in
// all. used <= n (else std::invalid_argument).
void mutate_prefix_and_resample_rest(Rng& rng, double d, const Real* u, Real* u_out, size_t used, size_t n);

}  // namespace ps
