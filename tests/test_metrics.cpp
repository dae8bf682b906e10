// Image error metrics against numbers worked out by hand on 2x1 images.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "image/metrics.h"
#include "util/error.h"

namespace ps {
namespace {

Image image_2x1(float r0, float g0, float b0, float r1, float g1, float b1) {
  Image image(2, 1);
  const float values[6] = {r0, g0, b0, r1, g1, b1};
  for (int i = 0; i < 6; ++i) image.rgb[size_t(i)] = values[i];
  return image;
}

// Every value is exact in binary, so the hand sums below are exact too.
//   reference: (1, 0, 0.5)   (0.25, 2, 0)
//   test:      (1.5, 0, 0.5) (0, 1, 0.125)
//   d:         0.5, 0, 0, -0.25, -1, 0.125
const Image kReference = image_2x1(1.0f, 0.0f, 0.5f, 0.25f, 2.0f, 0.0f);
const Image kTest = image_2x1(1.5f, 0.0f, 0.5f, 0.0f, 1.0f, 0.125f);

TEST(Metrics, HandComputedValues) {
  const ImageMetrics m = compare_images(kReference, kTest);
  // sum d^2 = 0.25 + 0.0625 + 1 + 0.015625 = 1.328125 over 6 values.
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt(1.328125 / 6.0));
  // sum |d| = 0.5 + 0.25 + 1 + 0.125 = 1.875.
  EXPECT_DOUBLE_EQ(m.mae, 1.875 / 6.0);
  EXPECT_DOUBLE_EQ(m.max_abs, 1.0);
  EXPECT_DOUBLE_EQ(m.mean_r, 0.75);
  EXPECT_DOUBLE_EQ(m.mean_g, 0.5);
  EXPECT_DOUBLE_EQ(m.mean_b, 0.3125);
  EXPECT_DOUBLE_EQ(m.ref_mean_r, 0.625);
  EXPECT_DOUBLE_EQ(m.ref_mean_g, 1.0);
  EXPECT_DOUBLE_EQ(m.ref_mean_b, 0.25);
}

TEST(Metrics, RelMseUsesTheReferenceAndItsEpsilon) {
  // d^2 / (ref^2 + eps), nonzero terms only.
  const double at_default = (0.25 / (1.0 + 0.01) + 0.0625 / (0.0625 + 0.01) +
                             1.0 / (4.0 + 0.01) + 0.015625 / (0.0 + 0.01)) / 6.0;
  const ImageMetrics m = compare_images(kReference, kTest);
  EXPECT_NEAR(m.relmse, at_default, 1e-15);
  EXPECT_EQ(m.relmse_epsilon, kRelMseEpsilon);
  EXPECT_EQ(kRelMseEpsilon, 1e-2);

  const double at_one = (0.25 / 2.0 + 0.0625 / 1.0625 + 1.0 / 5.0 + 0.015625 / 1.0) / 6.0;
  const ImageMetrics one = compare_images(kReference, kTest, 1.0);
  EXPECT_NEAR(one.relmse, at_one, 1e-15);
  EXPECT_EQ(one.relmse_epsilon, 1.0);

  // Swapping the images keeps rmse but changes relmse: the denominator is the
  // reference's. Test values squared: 2.25, 0, 0.25, 0, 1, 0.015625.
  const ImageMetrics swapped = compare_images(kTest, kReference);
  EXPECT_DOUBLE_EQ(swapped.rmse, m.rmse);
  const double swapped_relmse = (0.25 / (2.25 + 0.01) + 0.0625 / (0.0 + 0.01) +
                                 1.0 / (1.0 + 0.01) + 0.015625 / (0.015625 + 0.01)) / 6.0;
  EXPECT_NEAR(swapped.relmse, swapped_relmse, 1e-15);
}

TEST(Metrics, IdenticalImagesHaveZeroError) {
  const ImageMetrics m = compare_images(kReference, kReference);
  EXPECT_EQ(m.rmse, 0.0);
  EXPECT_EQ(m.relmse, 0.0);
  EXPECT_EQ(m.mae, 0.0);
  EXPECT_EQ(m.max_abs, 0.0);
  EXPECT_EQ(m.mean_r, m.ref_mean_r);
  EXPECT_EQ(m.mean_g, m.ref_mean_g);
  EXPECT_EQ(m.mean_b, m.ref_mean_b);
}

TEST(Metrics, AccumulatesInDouble) {
  // Over 3 * 2^20 values a float sum of 0.1f drifts by percents (its spacing
  // near 3e5 is 0.03); a plain double sum stays within ~n * 2^-53 ~ 3e-10.
  const int side = 1024;
  Image reference(side, side), test(side, side);
  for (float& v : test.rgb) v = 0.1f;
  const ImageMetrics m = compare_images(reference, test);
  EXPECT_NEAR(m.mean_r, double(0.1f), 1e-10);
  EXPECT_NEAR(m.mae, double(0.1f), 1e-10);
  EXPECT_NEAR(m.rmse, double(0.1f), 1e-10);
}

void expect_input_error(const Image& reference, const Image& test, const std::string& message) {
  try {
    compare_images(reference, test);
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
  EXPECT_THROW(difference_image(reference, test), InputError);
}

TEST(Metrics, SizeMismatchIsInputError) {
  expect_input_error(Image(64, 64), Image(32, 32), "image sizes differ: reference image is 64x64, test image is 32x32");
  expect_input_error(Image(2, 1), Image(1, 2), "image sizes differ: reference image is 2x1, test image is 1x2");
  expect_input_error(Image(), Image(), "cannot compare empty images (0x0)");
}

TEST(Metrics, NonFiniteValuesAreInputErrorsNamingThePixel) {
  Image bad_test = kTest;
  bad_test.pixel(1, 0)[1] = std::numeric_limits<float>::quiet_NaN();
  expect_input_error(kReference, bad_test, "test image: pixel (1, 0) channel G is nan");

  Image bad_reference(3, 2);
  bad_reference.pixel(2, 1)[2] = std::numeric_limits<float>::infinity();
  bad_reference.pixel(0, 1)[0] = -std::numeric_limits<float>::infinity();
  expect_input_error(bad_reference, Image(3, 2),
                     "reference image: pixel (0, 1) channel R is -inf");
}

TEST(Metrics, EpsilonMustBePositive) {
  EXPECT_THROW(compare_images(kReference, kTest, 0.0), InputError);
  EXPECT_THROW(compare_images(kReference, kTest, -1.0), InputError);
  EXPECT_THROW(compare_images(kReference, kTest, std::numeric_limits<double>::quiet_NaN()),
               InputError);
  EXPECT_THROW(compare_images(kReference, kTest, std::numeric_limits<double>::infinity()),
               InputError);
}

TEST(Metrics, DifferenceImageIsAbsoluteDifference) {
  const Image d = difference_image(kReference, kTest);
  ASSERT_EQ(d.width, 2);
  ASSERT_EQ(d.height, 1);
  const std::vector<float> expected = {0.5f, 0.0f, 0.0f, 0.25f, 1.0f, 0.125f};
  EXPECT_EQ(d.rgb, expected);
}

TEST(Metrics, FormatListsTheFieldsInOrder) {
  ImageMetrics m;
  m.rmse = 0.1;
  m.relmse = 0.123456789012;  // %.9g keeps nine significant digits
  m.mae = 3;
  m.max_abs = 1e-20;
  m.mean_r = 0.5;
  m.mean_g = -2.25;
  m.mean_b = 1234567890123.0;
  m.ref_mean_r = 99;  // not printed
  m.relmse_epsilon = 0.01;
  EXPECT_EQ(format_metrics(m),
            "rmse: 0.1\n"
            "relmse: 0.123456789\n"
            "mae: 3\n"
            "max_abs: 1e-20\n"
            "mean_r: 0.5\n"
            "mean_g: -2.25\n"
            "mean_b: 1.23456789e+12\n"
            "relmse_epsilon: 0.01\n");
}

}  // namespace
}  // namespace ps
