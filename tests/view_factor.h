// Closed-form irradiance from a rectangular emitter, for the analytic tests.
#pragma once

#include <cmath>

#include "math/real.h"

namespace ps::testing {

// View factor from a point to a parallel rectangle of sides a, b with one
// corner straight above it at height h (Howell's catalogue, C-11, in the
// differential-to-finite form). Odd in a and in b, so rectangles anywhere
// follow by inclusion-exclusion (rectangle_view_factor).
inline double corner_view_factor(double a, double b, double h) {
  double X = a / h, Y = b / h;
  double sx = std::sqrt(1 + X * X), sy = std::sqrt(1 + Y * Y);
  return (X / sx * std::atan(Y / sx) + Y / sy * std::atan(X / sy)) / (2 * kPiD);
}

// From the point (x, 0, z) to the rectangle [x0, x1] x [z0, z1] at height h.
inline double rectangle_view_factor(double x, double z, double x0, double x1, double z0, double z1, double h) {
  return corner_view_factor(x1 - x, z1 - z, h) - corner_view_factor(x0 - x, z1 - z, h) -
         corner_view_factor(x1 - x, z0 - z, h) + corner_view_factor(x0 - x, z0 - z, h);
}

}  // namespace ps::testing
