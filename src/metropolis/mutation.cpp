#include "metropolis/mutation.h"

#include <stdexcept>
#include <string>

#include "paper/metropolis_equations.h"

namespace ps {

namespace {

// The wrap of v in (-1, 2), unchecked: a mutation's loop knows u and the
// offset lie in [0, 1), which keeps v there. Selects, not branches: which
// way a coordinate wraps is a coin toss the branch predictor loses (the
// same values as "if (v >= 1) v -= 1; if (v < 0) v += 1;": at most one
// term is not zero, and adding +0 changes no v this can be, -0 never
// arising from u +/- offset).
Real wrapped(double v) {
  v = v + (v >= 1 ? -1.0 : 0.0) + (v < 0 ? 1.0 : 0.0);  // may give exactly 1.0 for v = -tiny: below
  Real r = Real(v);
  // [1 - 2^-25, 1] rounds to 1.0f, which on the torus is the point 0: the
  // nearest float of [0, 1) to those values, going round the circle.
  return r < Real(1) ? r : Real(0);
}

void require_unit_coordinate(Real u) {
  if (!(u >= 0 && u < 1))
    throw std::invalid_argument("mutation: coordinate " + std::to_string(u) + " is outside [0, 1)");
}

}  // namespace

Real wrap_to_unit_interval(double v) {
  if (!(v > -1 && v < 2))
    throw std::invalid_argument("mutation: " + std::to_string(v) + " is outside (-1, 2)");
  return wrapped(v);
}

Real mutate_coordinate(Real u, bool positive, double offset) {
  require_unit_coordinate(u);
  if (!(offset >= 0 && offset < 1))
    throw std::invalid_argument("mutation: offset " + std::to_string(offset) +
                                " is outside [0, 1)");
  return wrapped(positive ? double(u) + offset : double(u) - offset);
}

namespace {

void move_coordinates(Rng& rng, float exponent, const Real* u, Real* u_out, size_t n) {
  for (size_t j = 0; j < n; ++j) {
    require_unit_coordinate(u[j]);
    const MutationDraw draw = mutation_draw(rng.next_u32());
    const double offset = mutation_offset_in_float(draw.xi, exponent);  // in [0, 1)
    // +/-1 times the offset, not a branch (as in wrapped()): exact, and
    // u + (-offset) is u - offset.
    const double sign = 2.0 * double(draw.positive) - 1.0;
    u_out[j] = wrapped(double(u[j]) + sign * offset);
  }
}

}  // namespace

void mutate_primary_sample(Rng& rng, double d, const Real* u, Real* u_out, size_t n) {
  move_coordinates(rng, mutation_exponent_in_float(d), u, u_out, n);  // checks d
}

void mutate_prefix_and_resample_rest(Rng& rng, double d, const Real* u, Real* u_out, size_t used, size_t n) {
  mutate_prefix_with_exponent(rng, mutation_exponent_in_float(d), u, u_out, used, n);
}

void mutate_prefix_with_exponent(Rng& rng, float exponent, const Real* u, Real* u_out, size_t used, size_t n) {
  if (used > n)
    throw std::invalid_argument("mutation: prefix of " + std::to_string(used) + " coordinates out of " +
                                std::to_string(n));
  move_coordinates(rng, exponent, u, u_out, used);
  for (size_t j = used; j < n; ++j) u_out[j] = rng.uniform();
}

}  // namespace ps
