// The seed paper's Metropolis photon shooting formulas (Sections 3.3 and 4),
// one small function per formula: Eq. (11) (the normalization f), Eq. (12)
// (the acceptance probability), the primary-sample-space mutation kernel and
// its adaptation (RAPT, Hachisuka and Jensen 2011, used by the paper's
// Section 4.1). Readings and degenerate cases: notes/equations.md, which
// also maps every formula to its function and its tests.
//
// Convention: "Eq. (n)" is the seed paper's numbering; F is the UNNORMALIZED
// target M * U (or RAPT's 0/1 visibility V): f cancels in Eq. (12) and only
// scales the photon image (notes/equations.md, Eq. (11)). Everything is double.
// A bad argument (negative or NaN target value, m = 0) is a programming
// error and throws std::invalid_argument, so the tests can see it.
#pragma once

#include <cmath>
#include <cstdint>

namespace ps {

// Eq. (12), Section 4.2: a(P -> P') = min(1, F(P') T(P' -> P) / (F(P) T(P -> P')))
//                                   = min(1, F(P') / F(P)),
// T cancelling because the mutation (and the uniform proposal) is symmetric
// in primary sample space. P is the current state, P' the proposal.
// Degenerate cases:
//  - F(P') = 0: a = 0 (an invisible proposal is never accepted), also when
//    F(P) = 0.
//  - F(P) = 0 with F(P') > 0: a = 1. The current state has F(P) > 0 by
//    construction (notes/equations.md), except right after SPPM re-traced
//    the hit points and the state was re-evaluated as invisible; then the
//    first proposal with F > 0 is accepted (notes/equations.md, "Replica
//    exchange"), which is the limit F(P') / F(P) -> +inf.
// Negative, NaN or infinite values throw std::invalid_argument.
double acceptance_probability(double F_current, double F_proposed);

// Eq. (11), Section 3.3: f = integral of F(p) dP ~ (1/n) sum_{i=1}^{n} M(p_i) U(p_i),
// over n uniform random photon paths p_i. sum_of_MU is that sum, in which
// invisible paths (U = 0) count as 0 (notes/equations.md: the paper's
// "F(p_i)" read as the unnormalized M * U, or f would be defined through itself).
// n = 0 (no uniform path yet) has no information and gives 0, which callers
// read as "f not yet available" (as does a sum of 0: no visible path yet).
// A negative or non-finite sum throws std::invalid_argument.
double normalization_factor(double sum_of_MU, uint64_t n);

// The mutation kernel's offset (notes/equations.md, "Mutation"):
//   u'_j = u_j +/- xi^(1/d + 1), sign +/- with probability 1/2, wrapped into [0,1),
// xi uniform in [0,1), d the mutation size. This is the magnitude
// s = xi^(1/d + 1), in [0, 1); its law is P(s <= x) = x^(1 / (1/d + 1)), so
// E[s] = 1 / (1/d + 2). d -> inf gives s = xi (uniform: an independent jump
// once wrapped), d -> 0 gives s -> 0 (tiny steps).
// xi outside [0, 1) or d not finite and > 0 throws std::invalid_argument.
double mutation_offset(double xi, double d);

// The offset as the chain computes it, in float: the exponent 1/d + 1
// (d checked) once per mutation, rounded to float, then xi^exponent by
// powf for each coordinate (xi in [0, 1) is the caller's). It has
// mutation_offset's law up to float rounding (relative error about 1e-6 in
// s: the exponent's rounding times |log s|, and powf's), and a coordinate
// is a float; powf costs less than pow (notes/speed.md, "Mutation"). The
// proposal stays symmetric whatever the offset's law: its sign is + or -
// with probability 1/2 and its size does not depend on u.
float mutation_exponent_in_float(double d);
inline float mutation_offset_in_float(float xi, float exponent) { return std::pow(xi, exponent); }

// The adaptation of d (notes/equations.md, "Adaptation of the mutation size"):
// d starts at 1 and after each mutation becomes
//   d <- d + (A - 0.234) / m,   A = accepted / m,
// m the number of mutations so far (this one included), clamped to
// [1e-4, 1e3]. The 1/m step is what makes the adaptation diminish, so the
// chain still converges to its target. 0.234 is the optimal acceptance rate
// of random-walk Metropolis (Roberts, Gelman and Gilks 1997), RAPT's choice.
constexpr double kTargetAcceptanceRate = 0.234;
constexpr double kMinMutationSize = 1e-4;
constexpr double kMaxMutationSize = 1e3;
constexpr double kInitialMutationSize = 1.0;

// One adaptation step: the new d from the old d, the number of accepted
// mutations and m (accepted <= m, m >= 1; else std::invalid_argument).
// The result always lies in [kMinMutationSize, kMaxMutationSize].
double adapted_mutation_size(double d, uint64_t accepted, uint64_t m);

// Eq. (5)'s path weight 1/F(P) for a recorded chain state, up to the
// constant the photon image is multiplied by at display time
// (notes/equations.md, Eq. (5) and (11)):
//   RAPT, F = V / integral(V):  1 / F = 1 on every state (V = 1), the image
//                               times (visible / all uniform paths);
//   ours, F = M U / f:          1 / F = 1 / M(P) on every state (U = 1),
//                               the image times f.
// The state's unnormalized target F_state (V, or M U) must be > 0 and
// finite: a state with F = 0 records nothing (std::invalid_argument).
double chain_path_weight(double F_state, bool binary_target);

}  // namespace ps
