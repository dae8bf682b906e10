// False-colour maps: the ramp's ends and middle are viridis' published
// colours, invalid pixels are black, and nothing is ever NaN.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "image/false_colour.h"
#include "image/png_preview.h"
#include "util/error.h"

namespace ps {
namespace {

struct Bytes {
  int r, g, b;
};

// What the PNG preview shows for a pixel: the published colours are sRGB bytes.
Bytes shown(const Image& image, int x, int y) {
  const float* p = image.pixel(x, y);
  return {preview_byte(p[0], 0.0), preview_byte(p[1], 0.0), preview_byte(p[2], 0.0)};
}

void expect_near_bytes(Bytes got, Bytes want, int tolerance) {
  EXPECT_NEAR(got.r, want.r, tolerance);
  EXPECT_NEAR(got.g, want.g, tolerance);
  EXPECT_NEAR(got.b, want.b, tolerance);
}

// Matplotlib's viridis: #440154 at 0, #21918C at 0.5, #FDE725 at 1.
const Bytes kStart = {0x44, 0x01, 0x54}, kMiddle = {0x21, 0x91, 0x8c}, kEnd = {0xfd, 0xe7, 0x25};

void expect_no_nan(const Image& image) {
  for (float v : image.rgb) ASSERT_FALSE(std::isnan(v));
}

TEST(FalseColour, EndpointsHitTheRampEnds) {
  // -3 is the minimum, 5 the maximum; 1 is halfway.
  const std::vector<double> values = {-3.0, 5.0, 1.0};
  const Image image = false_colour(values, 3, 1, {1, 1, 1});
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.height, 1);
  expect_near_bytes(shown(image, 0, 0), kStart, 0);
  expect_near_bytes(shown(image, 1, 0), kEnd, 0);
  // The 17-knot table rounds the middle green one step below matplotlib's.
  expect_near_bytes(shown(image, 2, 0), kMiddle, 1);
}

TEST(FalseColour, MapsLinearlyBetweenTheValidExtremes) {
  // The invalid 100 must not stretch the range.
  const std::vector<double> values = {0.0, 2.0, 8.0, 100.0};
  const Image image = false_colour(values, 2, 2, {1, 1, 1, 0});
  float quarter[3];
  viridis_linear(0.25, quarter);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(image.pixel(1, 0)[c], quarter[c]);
  expect_near_bytes(shown(image, 0, 1), kEnd, 0);
}

TEST(FalseColour, InvalidEntriesAreBlack) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Invalid by flag, and "valid" but NaN or infinite.
  const std::vector<double> values = {1.0, 2.0, 3.0, nan, inf, -inf};
  const Image image = false_colour(values, 3, 2, {1, 0, 1, 1, 1, 1});
  for (int i : {1, 3, 4, 5})
    for (int c = 0; c < 3; ++c) EXPECT_EQ(image.rgb[size_t(3 * i + c)], 0.0f) << "entry " << i;
  expect_near_bytes(shown(image, 0, 0), kStart, 0);
  expect_near_bytes(shown(image, 2, 0), kEnd, 0);
  expect_no_nan(image);
}

TEST(FalseColour, ConstantMapIsTheMiddleColour) {
  const Image image = false_colour({4.0, 4.0, 4.0, 0.0}, 2, 2, {1, 1, 1, 0});
  float middle[3];
  viridis_linear(0.5, middle);
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(image.rgb[size_t(3 * i + c)], middle[c]);
  expect_near_bytes(shown(image, 0, 0), kMiddle, 1);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(image.pixel(1, 1)[c], 0.0f);
  expect_no_nan(image);
}

TEST(FalseColour, NoValidEntriesIsAllBlack) {
  const Image image = false_colour({1.0, 2.0}, 2, 1, {0, 0});
  for (float v : image.rgb) EXPECT_EQ(v, 0.0f);
}

TEST(FalseColour, HugeRangeGivesNoNan) {
  // max - min overflows to infinity for these finite values.
  const double big = std::numeric_limits<double>::max();
  const Image image = false_colour({-big, big, 0.0}, 3, 1, {1, 1, 1});
  expect_no_nan(image);
  expect_near_bytes(shown(image, 0, 0), kStart, 0);
  expect_near_bytes(shown(image, 1, 0), kEnd, 0);
  expect_near_bytes(shown(image, 2, 0), kMiddle, 1);

  // Denormal spread: the range is tiny but positive.
  const double tiny = std::numeric_limits<double>::denorm_min();
  const Image small = false_colour({0.0, 4 * tiny}, 2, 1, {1, 1});
  expect_no_nan(small);
  expect_near_bytes(shown(small, 0, 0), kStart, 0);
  expect_near_bytes(shown(small, 1, 0), kEnd, 0);
}

TEST(FalseColour, RampLuminanceRises) {
  // Viridis' lightness rises monotonically; a mistyped table entry would
  // show up as a dip. Relative luminance from linear Rec. 709 primaries.
  double previous = -1.0;
  for (int i = 0; i <= 256; ++i) {
    float rgb[3];
    viridis_linear(i / 256.0, rgb);
    const double luminance = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
    EXPECT_GT(luminance, previous) << "t = " << i << "/256";
    previous = luminance;
  }
}

TEST(FalseColour, OutOfRangeParameterClamps) {
  float below[3], start[3], above[3], end[3], nan_t[3], middle[3];
  viridis_linear(-1.0, below);
  viridis_linear(0.0, start);
  viridis_linear(2.0, above);
  viridis_linear(1.0, end);
  viridis_linear(std::numeric_limits<double>::quiet_NaN(), nan_t);
  viridis_linear(0.5, middle);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(below[c], start[c]);
    EXPECT_EQ(above[c], end[c]);
    EXPECT_EQ(nan_t[c], middle[c]);
  }
}

TEST(FalseColour, SizeMismatchIsRunError) {
  EXPECT_THROW(false_colour({1.0, 2.0, 3.0}, 2, 2, {1, 1, 1, 1}), RunError);
  EXPECT_THROW(false_colour({1.0, 2.0, 3.0, 4.0}, 2, 2, {1, 1, 1}), RunError);
  EXPECT_THROW(false_colour({}, -1, 2, {}), RunError);
}

}  // namespace
}  // namespace ps
