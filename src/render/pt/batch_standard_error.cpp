#include "render/pt/batch_standard_error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace ps {

namespace {

// Batch b holds paths floor(b spp / B) .. floor((b + 1) spp / B) - 1, so path
// s lies in the largest b with floor(b spp / B) <= s, i.e. b spp / B < s + 1.
int batch_of_path(int s, int spp, int B) { return int((int64_t(s + 1) * B - 1) / spp); }

int paths_in_batch(int b, int spp, int B) {
  return int(int64_t(b + 1) * spp / B - int64_t(b) * spp / B);
}

}  // namespace

int standard_error_batches(int spp) { return std::min(std::max(spp, 0), kStandardErrorBatches); }

void reset_batches(PixelBatches& batches, int spp) {
  const int B = standard_error_batches(spp);
  if (B < 2) throw std::invalid_argument("standard error: needs at least 2 paths per pixel");
  batches.spp = spp;
  batches.sum.assign(size_t(B), Rgb());
}

void add_path(PixelBatches& batches, int s, const Rgb& L) {
  batches.sum[size_t(batch_of_path(s, batches.spp, int(batches.sum.size())))] += L;
}

Rgb batch_standard_error(const PixelBatches& batches, const Rgb& mean) {
  const int B = int(batches.sum.size());
  Rgb square_sum;
  for (int b = 0; b < B; ++b) {
    // n_b (m_b - m)^2 = (sum_b - n_b m)^2 / n_b; reset_batches made every n_b >= 1.
    const double n_b = paths_in_batch(b, batches.spp, B);
    const Rgb deviation = batches.sum[size_t(b)] - mean * n_b;
    square_sum += deviation * deviation / n_b;
  }
  const double scale = 1.0 / (double(B - 1) * double(batches.spp));
  return Rgb(std::sqrt(square_sum.r * scale), std::sqrt(square_sum.g * scale), std::sqrt(square_sum.b * scale));
}

}  // namespace ps
