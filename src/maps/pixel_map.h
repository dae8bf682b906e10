// One scalar per pixel, the image-space maps of Sections 3.1-3.3 (visual
// importance V, photon density D, scale S, scalar importance M: the paper's
// Fig. 2 (a)-(e)). A pixel is valid when its eye ray left a hit point; only
// valid pixels carry a value, enter a map's extremes or a median, and an
// invalid pixel's value is 0 by convention (so dumps show it as 0).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ps {

struct PixelMap {
  int width = 0, height = 0;
  std::vector<double> value;   // row-major from the top-left, width * height
  std::vector<uint8_t> valid;  // 1: the pixel has a hit point

  PixelMap() = default;
  // Every pixel invalid, value 0. Negative sizes throw std::invalid_argument.
  PixelMap(int w, int h) : width(w), height(h) {
    if (w < 0 || h < 0) throw std::invalid_argument("pixel map: negative size");
    value.assign(size_t(w) * size_t(h), 0.0);
    valid.assign(size_t(w) * size_t(h), 0);
  }

  size_t size() const { return value.size(); }
  size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

// Throws std::invalid_argument(who + ...) unless the sizes agree.
inline void check_pixel_map(const PixelMap& m, const std::string& who) {
  const size_t n = m.width >= 0 && m.height >= 0 ? size_t(m.width) * size_t(m.height) : 0;
  if (m.width < 0 || m.height < 0 || m.value.size() != n || m.valid.size() != n)
    throw std::invalid_argument(who + ": pixel map of " + std::to_string(m.width) + " x " +
                                std::to_string(m.height) + " has " + std::to_string(m.value.size()) +
                                " values and " + std::to_string(m.valid.size()) + " validity flags");
}

// The extremes of a map over its valid pixels; count = 0 when none is valid
// (min and max are then 0).
struct ValidRange {
  double min = 0, max = 0;
  size_t count = 0;
};

inline ValidRange valid_range(const PixelMap& m) {
  ValidRange r;
  for (size_t i = 0; i < m.size(); ++i) {
    if (!m.valid[i]) continue;
    const double v = m.value[i];
    if (r.count == 0 || v < r.min) r.min = v;
    if (r.count == 0 || v > r.max) r.max = v;
    ++r.count;
  }
  return r;
}

}  // namespace ps
