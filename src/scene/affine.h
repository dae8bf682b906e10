// Affine maps x -> A x + t, in double: the glTF reader accumulates node
// transforms down the hierarchy with them, so deep or large scenes do not
// pick up float rounding before the final, single conversion to Real.
#pragma once

#include <array>
#include <cmath>

#include "math/vec3.h"

namespace ps {

using Vec3d = std::array<double, 3>;

struct Affine {
  double a[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // linear part, a[row][column]
  double t[3] = {0, 0, 0};                               // translation
};

// outer * inner: apply inner first (glTF: world = parent * local).
inline Affine compose(const Affine& outer, const Affine& inner) {
  Affine r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.a[i][j] = outer.a[i][0] * inner.a[0][j] + outer.a[i][1] * inner.a[1][j] +
                  outer.a[i][2] * inner.a[2][j];
    }
    r.t[i] = outer.a[i][0] * inner.t[0] + outer.a[i][1] * inner.t[1] +
             outer.a[i][2] * inner.t[2] + outer.t[i];
  }
  return r;
}

inline Vec3d apply_to_vector(const Affine& m, const Vec3d& v) {
  Vec3d r;
  for (int i = 0; i < 3; ++i) r[i] = m.a[i][0] * v[0] + m.a[i][1] * v[1] + m.a[i][2] * v[2];
  return r;
}

inline Vec3d apply_to_point(const Affine& m, const Vec3d& p) {
  Vec3d r = apply_to_vector(m, p);
  for (int i = 0; i < 3; ++i) r[i] += m.t[i];
  return r;
}

inline Vec3 apply_to_point(const Affine& m, const Vec3& p) {
  Vec3d r = apply_to_point(m, Vec3d{p.x, p.y, p.z});
  return {Real(r[0]), Real(r[1]), Real(r[2])};
}

// Determinant of the linear part: negative when the map mirrors.
inline double determinant(const Affine& m) {
  const auto& a = m.a;
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
         a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

// Normal vectors map by the inverse transpose of the linear part: the
// cofactor matrix (det A^-T) times the sign of det, then normalized by the
// caller. Zero when the map is singular.
inline Vec3d apply_to_normal(const Affine& m, const Vec3d& n) {
  const auto& a = m.a;
  double c[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[i][j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
    }
  }
  double sign = determinant(m) < 0 ? -1.0 : 1.0;
  Vec3d r;
  for (int i = 0; i < 3; ++i) r[i] = sign * (c[i][0] * n[0] + c[i][1] * n[1] + c[i][2] * n[2]);
  return r;
}

inline bool is_finite(const Affine& m) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(m.t[i])) return false;
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(m.a[i][j])) return false;
  }
  return true;
}

}  // namespace ps
