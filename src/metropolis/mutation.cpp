#include "metropolis/mutation.h"

#include <algorithm>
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

void require_unit_coordinates(const Real* u, size_t n) {
  for (size_t j = 0; j < n; ++j) require_unit_coordinate(u[j]);
}

}  // namespace

void move_state_numbers_plain(Rng& rng, float exponent, const Real* u, Real* u_out, size_t n) {
  for (size_t j = 0; j < n; ++j) {
    const MutationDraw draw = mutation_draw(rng.next_u32());
    const double offset = mutation_offset_in_float(draw.xi, exponent);  // in [0, 1)
    const double v = draw.positive ? double(u[j]) + offset : double(u[j]) - offset;
    u_out[j] = wrapped(v);
  }
}

void move_state_numbers(Rng& rng, float exponent, const Real* u, Real* u_out, size_t n) {
  // A group at a time: the draws (a serial chain through the generator),
  // then the offsets (independent powf calls, which overlap), then the
  // moves (notes/speed.md, "Mutation").
  constexpr size_t kGroup = 8;
  for (size_t first = 0; first < n; first += kGroup) {
    const size_t m = std::min(kGroup, n - first);
    uint32_t b[kGroup];
    float offset[kGroup];
    for (size_t j = 0; j < m; ++j) b[j] = rng.next_u32();
    for (size_t j = 0; j < m; ++j)
      offset[j] = mutation_offset_in_float(mutation_draw(b[j]).xi, exponent);  // in [0, 1)
    for (size_t j = 0; j < m; ++j) {
      // +/- the offset by its sign bit, not a branch (as in wrapped()):
      // exact, and u + (-offset) is u - offset, so the same values as
      // move_state_numbers_plain.
      const uint32_t sign = mutation_draw(b[j]).positive ? 0u : 0x80000000u;
      const float signed_offset = bits_to_real(real_to_bits(offset[j]) ^ sign);
      u_out[first + j] = wrapped(double(u[first + j]) + double(signed_offset));
    }
  }
}

void mutate_primary_sample(Rng& rng, double d, const Real* u, Real* u_out, size_t n) {
  const float exponent = mutation_exponent_in_float(d);  // checks d
  require_unit_coordinates(u, n);
  move_state_numbers(rng, exponent, u, u_out, n);
}

void mutate_prefix_and_resample_rest(Rng& rng, double d, const Real* u, Real* u_out, size_t used, size_t n) {
  const float exponent = mutation_exponent_in_float(d);  // checks d
  if (used > n)
    throw std::invalid_argument("mutation: prefix of " + std::to_string(used) + " coordinates out of " +
                                std::to_string(n));
  require_unit_coordinates(u, used);
  move_state_numbers(rng, exponent, u, u_out, used);
  for (size_t j = used; j < n; ++j) u_out[j] = rng.uniform();
}

}  // namespace ps
