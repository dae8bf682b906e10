// A linear RGB float image, row-major from the top-left pixel, with the
// run metadata (key, value) that the EXR header carries and, for a
// path-traced image, the standard error of every value.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace ps {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;  // 3 * width * height
  // The standard error of each value's mean, laid out as rgb, or empty
  // (an image without a noise estimate; notes/formats.md).
  std::vector<float> sigma;
  std::vector<std::pair<std::string, std::string>> metadata;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(size_t(3) * size_t(w) * size_t(h), 0.0f) {}

  float* pixel(int x, int y) { return &rgb[3 * (size_t(y) * size_t(width) + size_t(x))]; }
  const float* pixel(int x, int y) const { return &rgb[3 * (size_t(y) * size_t(width) + size_t(x))]; }
};

// No render writes a non-finite pixel (README, "Exit status"): the first
// one, row-major, as "pixel (x, y) is (r, g, b)"; "" when all are finite.
inline std::string first_non_finite_pixel(const Image& image) {
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    const float* v = &image.rgb[i];
    if (std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])) continue;
    const size_t p = i / 3, w = size_t(image.width > 0 ? image.width : 1);
    char text[128];
    std::snprintf(text, sizeof text, "pixel (%zu, %zu) is (%g, %g, %g)", p % w, p / w, double(v[0]), double(v[1]),
                  double(v[2]));
    return text;
  }
  return "";
}

}  // namespace ps
