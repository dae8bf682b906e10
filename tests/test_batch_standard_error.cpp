// The path tracer's standard error of a pixel's mean
// (render/pt/batch_standard_error.h): by hand, unbiased on synthetic paths,
// and in the rendered image the formula applied to each pixel's own paths,
// which leave R, G, B as they were.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cornell_fixture.h"
#include "math/rng.h"
#include "render/pt/batch_standard_error.h"
#include "render/pt/path_tracer.h"

namespace ps {
namespace {

Rgb standard_error_of(const std::vector<Rgb>& paths) {
  PixelBatches batches;
  reset_batches(batches, int(paths.size()));
  Rgb sum;
  for (size_t s = 0; s < paths.size(); ++s) {
    add_path(batches, int(s), paths[s]);
    sum += paths[s];
  }
  return batch_standard_error(batches, sum / double(paths.size()));
}

TEST(BatchStandardError, BatchCountIsSixteenAtMost) {
  EXPECT_EQ(standard_error_batches(0), 0);
  EXPECT_EQ(standard_error_batches(1), 1);
  EXPECT_EQ(standard_error_batches(2), 2);
  EXPECT_EQ(standard_error_batches(16), 16);
  EXPECT_EQ(standard_error_batches(1 << 20), 16);
  PixelBatches batches;
  EXPECT_THROW(reset_batches(batches, 1), std::invalid_argument);
}

// Four paths in four batches: the sample variance over spp.
//   values 1, 2, 3, 6 (mean 3): sum (x - m)^2 = 4 + 1 + 0 + 9 = 14,
//   sigma^2 = 14 / ((4 - 1) * 4) = 7 / 6.
TEST(BatchStandardError, OnePathPerBatchIsTheSampleStandardErrorByHand) {
  const Rgb s = standard_error_of({Rgb(1, 0, 5), Rgb(2, 0, 5), Rgb(3, 0, 5), Rgb(6, 0, 5)});
  EXPECT_NEAR(s.r, std::sqrt(7.0 / 6.0), 1e-15);
  EXPECT_EQ(s.g, 0.0);
  EXPECT_EQ(s.b, 0.0);
}

// 20 paths in 16 batches of floor or ceil(20 / 16): sizes, by hand,
// 1 1 1 2 | 1 1 1 2 | 1 1 1 2 | 1 1 1 2 (batch b ends at floor((b+1) 20/16)).
// Paths 0..19 with value s: batch sums and sizes from that layout.
TEST(BatchStandardError, UnequalBatchesWeighEachMeanByItsPaths) {
  const int sizes[16] = {1, 1, 1, 2, 1, 1, 1, 2, 1, 1, 1, 2, 1, 1, 1, 2};
  std::vector<Rgb> paths;
  for (int s = 0; s < 20; ++s) paths.push_back(Rgb(double(s), double(s * s), 0));
  double mean_r = 9.5, mean_g = 0;
  for (int s = 0; s < 20; ++s) mean_g += double(s * s) / 20;
  double square_r = 0, square_g = 0;
  int first = 0;
  for (int b = 0; b < 16; ++b) {
    double sum_r = 0, sum_g = 0;
    for (int s = first; s < first + sizes[b]; ++s) {
      sum_r += s;
      sum_g += double(s * s);
    }
    square_r += sizes[b] * std::pow(sum_r / sizes[b] - mean_r, 2);
    square_g += sizes[b] * std::pow(sum_g / sizes[b] - mean_g, 2);
    first += sizes[b];
  }
  ASSERT_EQ(first, 20);
  const Rgb s = standard_error_of(paths);
  EXPECT_NEAR(s.r, std::sqrt(square_r / (15.0 * 20.0)), 1e-12);
  EXPECT_NEAR(s.g, std::sqrt(square_g / (15.0 * 20.0)), 1e-12);
}

// E[sigma^2] = Var(path) / spp for any distribution of the paths: 20000
// pixels of 40 exponential paths (variance 1, skewed like path tracing).
// The mean of sigma^2 has relative standard error sqrt(2 / 15) / sqrt(20000)
// = 0.26 % for normal batch means, somewhat more for these; 1.5 % is about
// 4 of them and is crossed by dividing by B instead of B - 1 (6.3 %).
TEST(BatchStandardError, SquaredStandardErrorIsUnbiasedForTheVarianceOfTheMean) {
  const int pixels = 20000, spp = 40;
  Rng rng(11, 0);
  double mean_square = 0;
  for (int p = 0; p < pixels; ++p) {
    std::vector<Rgb> paths;
    for (int s = 0; s < spp; ++s) paths.push_back(Rgb(-std::log(1 - rng.uniform_double())));
    const Rgb sigma = standard_error_of(paths);
    mean_square += sigma.r * sigma.r / pixels;
  }
  EXPECT_NEAR(mean_square * spp, 1.0, 0.015);
}

// The rendered sigma is the formula on each pixel's own paths, traced again
// here in the path tracer's order; R, G, B stay the mean of those paths.
TEST(BatchStandardError, RenderedSigmaIsTheBatchFormulaOnThePixelsOwnPaths) {
  const testing::Cornell& c = testing::cornell();
  PathTracerSettings s;
  s.spp = 37;  // 16 batches of 2 or 3 paths
  s.seed = 5;
  s.max_depth = 16;
  s.quiet = true;
  PathTracerStats stats;
  const Image image = render_path_traced(c.ctx, s, &stats);
  ASSERT_EQ(image.sigma.size(), image.rgb.size());
  bool some_noise = false;
  for (auto [x, y] : {std::pair{3, 4}, std::pair{16, 16}, std::pair{30, 2}, std::pair{10, 28}}) {
    Rng rng(s.seed, pixel_stream(x, y, c.ctx.width));
    std::vector<Rgb> paths;
    Rgb sum;
    for (int i = 0; i < s.spp; ++i) {
      Real jx = rng.uniform(), jy = rng.uniform();
      Ray ray = camera_ray(c.ctx.camera, c.ctx.width, c.ctx.height, Real(x) + jx, Real(y) + jy);
      paths.push_back(path_radiance(c.ctx, ray, s, rng, &stats));
      sum += paths.back();
    }
    const Rgb mean = sum / double(s.spp);
    const Rgb sigma = standard_error_of(paths);
    const float* px = image.pixel(x, y);
    EXPECT_EQ(px[0], float(mean.r));
    EXPECT_EQ(px[1], float(mean.g));
    EXPECT_EQ(px[2], float(mean.b));
    const float* sx = &image.sigma[size_t(px - image.rgb.data())];
    EXPECT_EQ(sx[0], float(sigma.r)) << x << " " << y;
    EXPECT_EQ(sx[1], float(sigma.g));
    EXPECT_EQ(sx[2], float(sigma.b));
    some_noise = some_noise || sigma.r > 0;
  }
  EXPECT_TRUE(some_noise);
  bool batches_recorded = false;
  for (const auto& [key, value] : image.metadata) batches_recorded = batches_recorded || (key == "sigma_batches" && value == "16");
  EXPECT_TRUE(batches_recorded);
}

TEST(BatchStandardError, OnePathPerPixelCarriesNoSigma) {
  PathTracerSettings s;
  s.spp = 1;
  s.quiet = true;
  PathTracerStats stats;
  const Image image = render_path_traced(testing::cornell().ctx, s, &stats);
  EXPECT_TRUE(image.sigma.empty());
  for (const auto& [key, value] : image.metadata) EXPECT_NE(key, "sigma_batches");
}

}  // namespace
}  // namespace ps
