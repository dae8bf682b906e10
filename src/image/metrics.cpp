#include "image/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/error.h"

namespace ps {

namespace {

std::string image_size(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

// A NaN or infinity would turn every metric into NaN or inf without saying
// where it came from; naming the first one points at the bug.
void check_finite(const Image& image, const std::string& which) {
  const size_t expected = size_t(3) * size_t(image.width) * size_t(image.height);
  if (image.rgb.size() != expected)
    throw InputError(which + ": pixel buffer holds " +
                     std::to_string(image.rgb.size()) + " floats, a " + image_size(image) +
                     " image needs " + std::to_string(expected));
  for (size_t i = 0; i < image.rgb.size(); ++i) {
    const float v = image.rgb[i];
    if (std::isfinite(v)) continue;
    const size_t p = i / 3;
    const int x = int(p % size_t(image.width)), y = int(p / size_t(image.width));
    throw InputError(which + ": pixel (" + std::to_string(x) + ", " +
                     std::to_string(y) + ") channel " + "RGB"[i % 3] + " is " +
                     (std::isnan(v) ? "nan" : (v > 0 ? "+inf" : "-inf")));
  }
}

void check_comparable(const Image& reference, const Image& test, const ImageNames& names) {
  if (reference.width != test.width || reference.height != test.height)
    throw InputError("image sizes differ: " + names.reference + " is " + image_size(reference) + ", " +
                     names.test + " is " + image_size(test));
  if (reference.width <= 0 || reference.height <= 0)
    throw InputError("cannot compare empty images (" + image_size(reference) + ")");
  check_finite(reference, names.reference);
  check_finite(test, names.test);
}

}  // namespace

ImageMetrics compare_images(const Image& reference, const Image& test, double relmse_epsilon,
                            const ImageNames& names) {
  check_comparable(reference, test, names);
  // Zero would divide 0 by 0 wherever the reference is black.
  if (!(relmse_epsilon > 0.0) || !std::isfinite(relmse_epsilon))
    throw InputError("relmse epsilon must be a positive number, not " +
                     std::to_string(relmse_epsilon));

  double sum_sq = 0, sum_rel = 0, sum_abs = 0, max_abs = 0;
  double test_sum[3] = {0, 0, 0}, ref_sum[3] = {0, 0, 0};
  for (size_t i = 0; i < reference.rgb.size(); ++i) {
    const double ref = reference.rgb[i], value = test.rgb[i];
    const double d = value - ref;
    sum_sq += d * d;
    sum_rel += d * d / (ref * ref + relmse_epsilon);
    sum_abs += std::abs(d);
    max_abs = std::max(max_abs, std::abs(d));
    test_sum[i % 3] += value;
    ref_sum[i % 3] += ref;
  }

  // check_comparable has made both counts positive.
  const double values = double(reference.rgb.size());
  const double pixels = values / 3.0;
  ImageMetrics m;
  m.rmse = std::sqrt(sum_sq / values);
  m.relmse = sum_rel / values;
  m.mae = sum_abs / values;
  m.max_abs = max_abs;
  m.mean_r = test_sum[0] / pixels;
  m.mean_g = test_sum[1] / pixels;
  m.mean_b = test_sum[2] / pixels;
  m.ref_mean_r = ref_sum[0] / pixels;
  m.ref_mean_g = ref_sum[1] / pixels;
  m.ref_mean_b = ref_sum[2] / pixels;
  m.relmse_epsilon = relmse_epsilon;
  return m;
}

Image difference_image(const Image& reference, const Image& test, const ImageNames& names) {
  check_comparable(reference, test, names);
  Image difference(reference.width, reference.height);
  for (size_t i = 0; i < reference.rgb.size(); ++i)
    difference.rgb[i] = float(std::abs(double(test.rgb[i]) - double(reference.rgb[i])));
  return difference;
}

std::string format_metrics(const ImageMetrics& metrics) {
  const std::pair<const char*, double> lines[] = {
      {"rmse", metrics.rmse},       {"relmse", metrics.relmse}, {"mae", metrics.mae},
      {"max_abs", metrics.max_abs}, {"mean_r", metrics.mean_r}, {"mean_g", metrics.mean_g},
      {"mean_b", metrics.mean_b},   {"relmse_epsilon", metrics.relmse_epsilon}};
  std::string text;
  char value[64];
  for (const auto& [name, number] : lines) {
    std::snprintf(value, sizeof value, "%.9g", number);
    text += std::string(name) + ": " + value + "\n";
  }
  return text;
}

}  // namespace ps
