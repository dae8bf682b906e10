// The one scalar type for geometry and shading (notes/design.md, "Real").
//
// Real is float: the BVH nodes and triangles stay small (cache), the
// ray/hit exchange files are float32, and pbrt's conservative error bounds
// (gamma(n) below) are written for it. Every accumulator (flux, radiance
// sums, photon counts, statistics) is a double regardless.
#pragma once

#include <cmath>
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
// origins away from surfaces, never as a fixed epsilon).
inline Real next_up(Real v) { return std::nextafter(v, kInfinity); }
inline Real next_down(Real v) { return std::nextafter(v, -kInfinity); }

}  // namespace ps
