#include "maps/median_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ps {

double median_in_place(double* first, double* last) {
  const std::ptrdiff_t n = last - first;
  if (n <= 0) throw std::invalid_argument("median of no values");
  double* upper = first + n / 2;
  std::nth_element(first, upper, last);
  if (n % 2 == 1) return *upper;
  // nth_element leaves the n/2 smaller values before upper: the lower
  // middle is their largest.
  const double lower = *std::max_element(first, upper);
  return lower / 2 + *upper / 2;
}

PixelMap median_filter(const PixelMap& in, int window) {
  if (window < 1 || window % 2 == 0)
    throw std::invalid_argument("median filter: window must be odd and >= 1, got " + std::to_string(window));
  check_pixel_map(in, "median filter");
  for (size_t i = 0; i < in.size(); ++i)
    if (in.valid[i] && !std::isfinite(in.value[i]))
      throw std::invalid_argument("median filter: pixel " + std::to_string(i) + " holds a non-finite value");

  PixelMap out(in.width, in.height);
  const int half = window / 2;
  // A window never holds more pixels than the image: a huge window costs
  // no memory.
  std::vector<double> buffer;
  buffer.reserve(size_t(std::min(window, in.width)) * size_t(std::min(window, in.height)));
  for (int y = 0; y < in.height; ++y) {
    const int y0 = std::max(0, y - half), y1 = std::min(in.height - 1, y + half);
    for (int x = 0; x < in.width; ++x) {
      const size_t i = in.index(x, y);
      if (!in.valid[i]) continue;
      const int x0 = std::max(0, x - half), x1 = std::min(in.width - 1, x + half);
      buffer.clear();
      for (int wy = y0; wy <= y1; ++wy)
        for (int wx = x0; wx <= x1; ++wx) {
          const size_t j = in.index(wx, wy);
          if (in.valid[j]) buffer.push_back(in.value[j]);
        }
      // The centre is valid, so the buffer is never empty.
      out.value[i] = median_in_place(buffer.data(), buffer.data() + buffer.size());
      out.valid[i] = 1;
    }
  }
  return out;
}

}  // namespace ps
