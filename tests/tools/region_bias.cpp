// region_bias BLOCK REFERENCE.exr TEST.exr...: how far the mean of the TEST
// images (several seeds of one run) is from REFERENCE, over the image and
// over its worst BLOCK x BLOCK region, in Rec. 709 luminance. Prints one line:
//   mean_bias B mean_se S worst_bias W worst_se T worst_x X worst_y Y
// B: mean(test) / mean(reference) - 1 over the image; W: the same over the
// block where it is largest in magnitude, among blocks whose reference mean
// is at least 5 % of the image's (darker blocks' ratios are noise); S and T:
// the standard errors of B and W from the spread of the TEST images (0 with
// one image). X, Y: the block's top-left pixel. Used by
// tests/experiments/sppm_bias.sh (notes/sppm_bias.md).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "image/exr_io.h"
#include "math/rgb.h"
#include "util/error.h"

namespace {

// Luminance summed over the block [x0, x0 + b) x [y0, y0 + b), clipped.
double block_sum(const ps::Image& im, int x0, int y0, int b) {
  double sum = 0;
  for (int y = y0; y < std::min(y0 + b, im.height); ++y)
    for (int x = x0; x < std::min(x0 + b, im.width); ++x) {
      const float* p = im.pixel(x, y);
      sum += ps::Rgb(p[0], p[1], p[2]).luminance();
    }
  return sum;
}

// Mean and standard error of the mean of `v` (0 for one value).
void mean_and_se(const std::vector<double>& v, double* mean, double* se) {
  double m = 0;
  for (double x : v) m += x;
  m /= double(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  *mean = m;
  *se = v.size() > 1 ? std::sqrt(ss / double(v.size() - 1) / double(v.size())) : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: region_bias BLOCK REFERENCE.exr TEST.exr...\n");
    return 2;
  }
  try {
    const int b = std::atoi(argv[1]);
    if (b < 1) throw ps::InputError(std::string("region_bias: BLOCK must be a positive integer, got '") + argv[1] + "'");
    const ps::Image ref = ps::read_exr(argv[2]);
    std::vector<ps::Image> tests;
    for (int i = 3; i < argc; ++i) {
      tests.push_back(ps::read_exr(argv[i]));
      if (tests.back().width != ref.width || tests.back().height != ref.height)
        throw ps::InputError(std::string(argv[i]) + ": size differs from the reference's");
    }
    const double ref_total = block_sum(ref, 0, 0, std::max(ref.width, ref.height));
    if (!(ref_total > 0)) throw ps::InputError(std::string(argv[2]) + ": the reference is black");
    const double pixels = double(ref.width) * double(ref.height);
    std::vector<double> image_bias;
    for (const ps::Image& t : tests) image_bias.push_back(block_sum(t, 0, 0, std::max(t.width, t.height)) / ref_total - 1);
    double mean_bias, mean_se;
    mean_and_se(image_bias, &mean_bias, &mean_se);

    double worst = 0, worst_se = 0;
    int worst_x = 0, worst_y = 0;
    for (int y0 = 0; y0 < ref.height; y0 += b)
      for (int x0 = 0; x0 < ref.width; x0 += b) {
        const double area = double(std::min(b, ref.width - x0)) * double(std::min(b, ref.height - y0));
        const double ref_block = block_sum(ref, x0, y0, b);
        if (!(ref_block / area >= 0.05 * ref_total / pixels)) continue;
        std::vector<double> bias;
        for (const ps::Image& t : tests) bias.push_back(block_sum(t, x0, y0, b) / ref_block - 1);
        double m, se;
        mean_and_se(bias, &m, &se);
        if (std::fabs(m) > std::fabs(worst)) worst = m, worst_se = se, worst_x = x0, worst_y = y0;
      }
    std::printf("mean_bias %.5f mean_se %.5f worst_bias %.5f worst_se %.5f worst_x %d worst_y %d\n", mean_bias,
                mean_se, worst, worst_se, worst_x, worst_y);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "region_bias: %s\n", e.what());
    return 1;
  }
  return 0;
}
