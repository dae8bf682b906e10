// The one scalar type for geometry and shading (notes/design.md, "Real").
//
// Real is float: the BVH nodes and triangles stay small (cache), the
// ray/hit exchange files are float32, and pbrt's conservative error bounds
// (gamma(n) below) are written for it. Every accumulator (flux, radiance
// sums, photon counts, statistics) is a double regardless.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace ps {

using Real = float;

constexpr Real kPi = Real(3.14159265358979323846);
constexpr double kPiD = 3.14159265358979323846;
constexpr Real kInfinity = std::numeric_limits<Real>::infinity();

// Unit roundoff of Real: half the machine epsilon (pbrt's MachineEpsilon).
constexpr Real kMachineEpsilon = std::numeric_limits<Real>::epsilon() * Real(0.5);

// Conservative bound on the relative error of n chained floating-point
// operations: gamma(n) = n u / (1 - n u) (Higham; pbrt section 3.9).
constexpr Real gamma(int n) {
  return (Real(n) * kMachineEpsilon) / (Real(1) - Real(n) * kMachineEpsilon);
}

// The next representable Real towards +inf / -inf (used to round ray
// origins away from surfaces, never as a fixed epsilon). The same bits as
// std::nextafter(v, +/-kInfinity), written out: libm's is a call, made up
// to three times per coordinate of every spawned ray. Positive floats order
// like their bit patterns and negative ones in reverse, so a step is +/-1
// on the bits (-inf up is -max, max up is +inf); both zeros step to the
// smallest denormal of the direction's sign; the infinity of the direction
// stays, and a NaN stays NaN, quieted as libm's v + y quiets it.
inline Real bits_to_real(uint32_t bits) {
  Real v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
inline uint32_t real_to_bits(Real v) {
  uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}
inline Real next_up(Real v) {
  if (!(v < kInfinity)) return v + v;  // +inf, NaN
  if (v == 0) return bits_to_real(0x00000001u);
  return bits_to_real(v > 0 ? real_to_bits(v) + 1 : real_to_bits(v) - 1);
}
inline Real next_down(Real v) {
  if (!(v > -kInfinity)) return v + v;  // -inf, NaN
  if (v == 0) return bits_to_real(0x80000001u);
  return bits_to_real(v > 0 ? real_to_bits(v) - 1 : real_to_bits(v) + 1);
}

}  // namespace ps
