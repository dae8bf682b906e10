// Warps from uniform numbers in [0,1) to the distributions the renderer
// samples, each with its density. Deterministic: the same numbers give the
// same sample (the photon paths of Section 4.1 depend on it).
#pragma once

#include <algorithm>
#include <cmath>

#include "math/vec3.h"

namespace ps {

// Orthonormal basis around unit n (Duff et al. 2017, branchless).
struct Frame {
  Vec3 s, t, n;
  explicit Frame(const Vec3& n_) : n(n_) {
    Real sign = std::copysign(Real(1), n.z);
    Real a = Real(-1) / (sign + n.z);
    Real b = n.x * n.y * a;
    s = Vec3(1 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    t = Vec3(b, sign + n.y * n.y * a, -n.y);
  }
  Vec3 to_world(const Vec3& v) const { return s * v.x + t * v.y + n * v.z; }
  Vec3 to_local(const Vec3& v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
};

// Cosine-weighted direction about +z (Malley's method); pdf = cos / pi.
inline Vec3 sample_cosine_hemisphere(Real u1, Real u2) {
  Real r = std::sqrt(u1);
  Real phi = 2 * kPi * u2;
  Real z = std::sqrt(std::max(Real(0), 1 - u1));
  return {r * std::cos(phi), r * std::sin(phi), z};
}
inline Real cosine_hemisphere_pdf(Real cos_theta) { return cos_theta > 0 ? cos_theta / kPi : 0; }

// Uniform point on a triangle as barycentrics (b0, b1, 1 - b0 - b1); pdf = 1 / area.
inline void sample_uniform_triangle(Real u1, Real u2, Real* b0, Real* b1) {
  Real su = std::sqrt(u1);
  *b0 = 1 - su;
  *b1 = u2 * su;
}

// Power heuristic with beta = 2 (Veach 1997) for multiple importance sampling.
inline double power_heuristic(double pdf_a, double pdf_b) {
  double a2 = pdf_a * pdf_a, b2 = pdf_b * pdf_b;
  return (a2 + b2) > 0 ? a2 / (a2 + b2) : 0.0;
}

}  // namespace ps
