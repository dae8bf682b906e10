// Error of a rendered image against a reference image: the numbers that the
// convergence plots (error against time) and the test gates are made of.
#pragma once

#include <string>

#include "image/image.h"

namespace ps {

// The epsilon of relative MSE, d^2 / (ref^2 + eps): it keeps near-black
// reference pixels from dominating the mean, and is printed with every
// relMSE (notes/formats.md, "Convergence"). With 1e-2 a black reference pixel weighs its squared
// error at most 100 times, while lit pixels (radiance ~0.1 and up) are
// measured nearly relative. format_metrics prints it beside every relMSE so
// that numbers measured with another epsilon are not mixed up with ours.
inline constexpr double kRelMseEpsilon = 1e-2;

// All means run over every pixel and all three channels, with d = test - ref.
struct ImageMetrics {
  double rmse = 0;     // sqrt(mean d^2)
  double relmse = 0;   // mean d^2 / (ref^2 + relmse_epsilon)
  double mae = 0;      // mean |d|
  double max_abs = 0;  // max |d|
  double mean_r = 0, mean_g = 0, mean_b = 0;              // the test image's channel means
  double ref_mean_r = 0, ref_mean_g = 0, ref_mean_b = 0;  // the reference's channel means
  double relmse_epsilon = kRelMseEpsilon;
};

// What the error messages call the two images: their files, for compare.
struct ImageNames {
  std::string reference = "reference image";
  std::string test = "test image";
};

// Throws InputError when the sizes differ ("image sizes differ: a.exr is
// 64x64, b.exr is 32x32", reference first), when the images are empty, when
// relmse_epsilon is not a positive finite number, or when either image holds
// a NaN or an infinity ("b.exr: pixel (3, 7) channel G is nan").
ImageMetrics compare_images(const Image& reference, const Image& test,
                            double relmse_epsilon = kRelMseEpsilon, const ImageNames& names = {});

// |test - ref| per pixel and channel, no metadata; the same InputErrors as
// compare_images (but for the epsilon).
Image difference_image(const Image& reference, const Image& test, const ImageNames& names = {});

// One "name: value" line each (values as %.9g): rmse, relmse, mae, max_abs,
// mean_r, mean_g, mean_b, then relmse_epsilon.
std::string format_metrics(const ImageMetrics& metrics);

}  // namespace ps
