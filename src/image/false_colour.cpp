#include "image/false_colour.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "util/error.h"

namespace ps {

namespace {

// Matplotlib's viridis (van der Walt and Smith, 2015), sRGB-encoded, sampled
// at t = k/16 by linear interpolation of its published 256-entry table. These
// 17 knots follow the full table within 2 steps of 8 bits, but for the last
// sixteenth, where they smooth the blue channel's dip (up to 6 steps): a map
// for looking at needs no more.
constexpr int kKnots = 17;
constexpr double kViridis[kKnots][3] = {
    {0.267004, 0.004874, 0.329415},  // t = 0/16, #440154
    {0.282302, 0.094624, 0.417024},
    {0.278919, 0.174879, 0.482972},
    {0.259266, 0.250672, 0.524378},
    {0.230223, 0.321297, 0.545488},
    {0.199995, 0.386377, 0.554533},
    {0.173302, 0.447386, 0.557850},
    {0.149668, 0.506440, 0.557329},
    {0.128148, 0.565107, 0.550893},  // t = 8/16, the middle colour
    {0.120325, 0.623765, 0.534308},
    {0.155378, 0.681539, 0.503240},
    {0.241467, 0.736626, 0.454543},
    {0.362859, 0.786695, 0.386589},
    {0.508094, 0.829231, 0.299221},
    {0.669358, 0.862217, 0.195444},
    {0.835913, 0.886110, 0.102462},
    {0.993248, 0.906157, 0.143936},  // t = 16/16, #FDE725
};

// The inverse of the IEC 61966-2-1 encoding in png_preview.cpp.
double srgb_decode(double encoded) {
  if (encoded <= 0.04045) return encoded / 12.92;
  return std::pow((encoded + 0.055) / 1.055, 2.4);
}

}  // namespace

void viridis_linear(double t, float rgb[3]) {
  // Interpolating the encoded values, as matplotlib does, keeps the ramp's
  // perceptual spacing; decoding comes last.
  const double x = std::clamp(std::isnan(t) ? 0.5 : t, 0.0, 1.0) * (kKnots - 1);
  const int k = std::min(int(x), kKnots - 2);
  const double f = x - k;
  for (int c = 0; c < 3; ++c)
    rgb[c] = float(srgb_decode((1.0 - f) * kViridis[k][c] + f * kViridis[k + 1][c]));
}

Image false_colour(const std::vector<double>& values, int width, int height,
                   const std::vector<uint8_t>& valid) {
  const size_t pixels = size_t(std::max(width, 0)) * size_t(std::max(height, 0));
  if (width < 0 || height < 0 || values.size() != pixels || valid.size() != pixels)
    throw RunError("false colour map of " + std::to_string(width) + "x" + std::to_string(height) +
                   " given " + std::to_string(values.size()) + " values and " +
                   std::to_string(valid.size()) + " validity flags");

  auto usable = [&](size_t i) { return valid[i] != 0 && std::isfinite(values[i]); };
  bool any = false;
  double lo = 0, hi = 0;
  for (size_t i = 0; i < pixels; ++i) {
    if (!usable(i)) continue;
    lo = any ? std::min(lo, values[i]) : values[i];
    hi = any ? std::max(hi, values[i]) : values[i];
    any = true;
  }
  // Halves, because hi - lo overflows for finite values of huge opposite signs.
  const double half_range = hi / 2 - lo / 2;

  Image image(width, height);  // zero-filled: invalid pixels stay black
  for (size_t i = 0; i < pixels; ++i) {
    if (!usable(i)) continue;
    // A constant map has no range to divide by; its middle colour says
    // "valid" without pretending to be the minimum or the maximum.
    const double t = half_range > 0 ? (values[i] / 2 - lo / 2) / half_range : 0.5;
    viridis_linear(t, &image.rgb[3 * i]);
  }
  return image;
}

}  // namespace ps
