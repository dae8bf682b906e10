// RGB triples in double: radiance, flux, throughput and every accumulator.
#pragma once

#include <algorithm>
#include <cmath>

namespace ps {

struct Rgb {
  double r = 0, g = 0, b = 0;

  constexpr Rgb() = default;
  constexpr Rgb(double r_, double g_, double b_) : r(r_), g(g_), b(b_) {}
  constexpr explicit Rgb(double v) : r(v), g(v), b(v) {}

  Rgb operator+(const Rgb& o) const { return {r + o.r, g + o.g, b + o.b}; }
  Rgb operator-(const Rgb& o) const { return {r - o.r, g - o.g, b - o.b}; }
  Rgb operator*(const Rgb& o) const { return {r * o.r, g * o.g, b * o.b}; }
  Rgb operator*(double s) const { return {r * s, g * s, b * s}; }
  Rgb operator/(double s) const { return {r / s, g / s, b / s}; }
  Rgb& operator+=(const Rgb& o) { r += o.r; g += o.g; b += o.b; return *this; }
  Rgb& operator*=(const Rgb& o) { r *= o.r; g *= o.g; b *= o.b; return *this; }
  Rgb& operator*=(double s) { r *= s; g *= s; b *= s; return *this; }
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }

  double max() const { return std::max(r, std::max(g, b)); }
  double average() const { return (r + g + b) / 3.0; }
  // Rec. 709 luminance: the "power" by which emitters are chosen.
  double luminance() const { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }
  bool is_black() const { return r == 0 && g == 0 && b == 0; }
  bool is_finite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
};

inline Rgb operator*(double s, const Rgb& c) { return c * s; }

}  // namespace ps
