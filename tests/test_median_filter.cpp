// The median filter against hand-worked windows and against a sort-based
// brute force on random maps with holes, at every border and corner.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "maps/median_filter.h"
#include "math/rng.h"

namespace ps {
namespace {

PixelMap map_from(int w, int h, const std::vector<double>& values, const std::vector<uint8_t>& valid) {
  PixelMap m(w, h);
  m.value = values;
  m.valid = valid;
  return m;
}

PixelMap all_valid(int w, int h, const std::vector<double>& values) {
  return map_from(w, h, values, std::vector<uint8_t>(values.size(), 1));
}

// The independent definition: gather the window's valid values, sort them,
// take the middle one or the mean of the two middle ones.
double brute_force_median(const PixelMap& m, int x, int y, int window) {
  std::vector<double> v;
  const int half = window / 2;
  for (int wy = y - half; wy <= y + half; ++wy)
    for (int wx = x - half; wx <= x + half; ++wx) {
      if (wx < 0 || wy < 0 || wx >= m.width || wy >= m.height) continue;
      if (m.valid[m.index(wx, wy)]) v.push_back(m.value[m.index(wx, wy)]);
    }
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

PixelMap random_map(int w, int h, double hole_share, Rng& rng) {
  PixelMap m(w, h);
  for (size_t i = 0; i < m.size(); ++i) {
    m.valid[i] = rng.uniform() >= hole_share;
    // A few repeated values, so ties are exercised too.
    m.value[i] = rng.uniform() < 0.2 ? 0.5 : rng.uniform_double() * 10 - 3;
    if (!m.valid[i]) m.value[i] = 1e6;  // must never leak into a median
  }
  return m;
}

void expect_matches_brute_force(const PixelMap& in, int window) {
  const PixelMap out = median_filter(in, window);
  ASSERT_EQ(out.width, in.width);
  ASSERT_EQ(out.height, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      const size_t i = in.index(x, y);
      ASSERT_EQ(out.valid[i], in.valid[i]) << "pixel " << x << "," << y;
      if (!in.valid[i]) {
        EXPECT_EQ(out.value[i], 0.0);
        continue;
      }
      // Halving is exact, so a/2 + b/2 and (a + b)/2 agree bit for bit.
      EXPECT_EQ(out.value[i], brute_force_median(in, x, y, window))
          << "pixel " << x << "," << y << ", window " << window;
    }
}

TEST(MedianFilter, MedianInPlaceOddAndEvenCounts) {
  std::vector<double> odd = {5, 1, 4, 2, 3};
  EXPECT_EQ(median_in_place(odd.data(), odd.data() + odd.size()), 3.0);
  std::vector<double> even = {7, 1, 4, 2};  // middles 2 and 4
  EXPECT_EQ(median_in_place(even.data(), even.data() + even.size()), 3.0);
  std::vector<double> one = {-2};
  EXPECT_EQ(median_in_place(one.data(), one.data() + 1), -2.0);
  std::vector<double> two_huge = {1.5e308, 1.7e308};  // a + b would overflow
  EXPECT_DOUBLE_EQ(median_in_place(two_huge.data(), two_huge.data() + 2), 1.6e308);
  EXPECT_THROW(median_in_place(one.data(), one.data()), std::invalid_argument);
}

TEST(MedianFilter, HandWorked3x3Windows) {
  // 1 2 3
  // 4 5 6
  // 7 8 9
  const PixelMap out = median_filter(all_valid(3, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9}), 3);
  EXPECT_EQ(out.value[4], 5.0);  // all nine
  EXPECT_EQ(out.value[0], 3.0);  // corner: {1, 2, 4, 5} -> (2 + 4) / 2
  EXPECT_EQ(out.value[8], 7.0);  // corner: {5, 6, 8, 9} -> (6 + 8) / 2
  EXPECT_EQ(out.value[1], 3.5);  // edge: {1, 2, 3, 4, 5, 6} -> (3 + 4) / 2
  EXPECT_EQ(out.value[3], 4.5);  // edge: {1, 2, 4, 5, 7, 8} -> (4 + 5) / 2
}

TEST(MedianFilter, RemovesASpike) {
  std::vector<double> v(25, 1.0);
  v[12] = 100;
  const PixelMap out = median_filter(all_valid(5, 5, v), 3);
  for (double x : out.value) EXPECT_EQ(x, 1.0);
}

TEST(MedianFilter, HolesAreSkippedAndStayInvalid) {
  // 1 . 3
  // . 9 .
  // 7 . 5     (. = no hit point, holding a value that must not be used)
  const PixelMap in = map_from(3, 3, {1, -50, 3, -50, 9, -50, 7, -50, 5}, {1, 0, 1, 0, 1, 0, 1, 0, 1});
  const PixelMap out = median_filter(in, 3);
  EXPECT_EQ(out.value[4], 5.0);  // {1, 3, 5, 7, 9}
  EXPECT_EQ(out.value[0], 5.0);  // {1, 9} -> 5
  EXPECT_EQ(out.value[2], 6.0);  // {3, 9}
  for (size_t i : {1, 3, 5, 7}) {
    EXPECT_EQ(out.valid[i], 0);
    EXPECT_EQ(out.value[i], 0.0);
  }
}

TEST(MedianFilter, WindowOneCopiesValidPixels) {
  Rng rng(3);
  const PixelMap in = random_map(9, 7, 0.3, rng);
  const PixelMap out = median_filter(in, 1);
  for (size_t i = 0; i < in.size(); ++i) {
    ASSERT_EQ(out.valid[i], in.valid[i]);
    EXPECT_EQ(out.value[i], in.valid[i] ? in.value[i] : 0.0);
  }
}

TEST(MedianFilter, MatchesBruteForceOnRandomMapsWithHoles) {
  Rng rng(17);
  // Shapes with borders and corners everywhere: thin strips, a single pixel,
  // maps smaller than the window.
  const int shapes[][2] = {{13, 9}, {1, 11}, {11, 1}, {2, 2}, {1, 1}, {6, 5}, {20, 17}};
  for (const auto& shape : shapes)
    for (int window : {1, 3, 5, 7})
      for (double holes : {0.0, 0.3, 0.8}) {
        SCOPED_TRACE(::testing::Message() << shape[0] << "x" << shape[1] << " holes " << holes);
        expect_matches_brute_force(random_map(shape[0], shape[1], holes, rng), window);
      }
}

TEST(MedianFilter, WindowLargerThanImage) {
  Rng rng(5);
  const PixelMap in = random_map(4, 3, 0.25, rng);
  expect_matches_brute_force(in, 9);
  expect_matches_brute_force(in, 1001);
}

TEST(MedianFilter, AllInvalidMapStaysInvalid) {
  PixelMap in(7, 5);
  std::fill(in.value.begin(), in.value.end(), 4.0);
  const PixelMap out = median_filter(in, 3);
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out.valid[i], 0);
    EXPECT_EQ(out.value[i], 0.0);
  }
  EXPECT_EQ(median_filter(PixelMap(0, 0), 3).size(), 0u);
}

TEST(MedianFilter, WindowMustBeOddAndPositive) {
  const PixelMap in = all_valid(2, 2, {1, 2, 3, 4});
  for (int window : {0, -1, -3, 2, 4}) EXPECT_THROW(median_filter(in, window), std::invalid_argument) << window;
  EXPECT_THROW(median_filter(PixelMap(0, 0), 2), std::invalid_argument);
}

TEST(MedianFilter, NonFiniteValidInputIsAnError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(median_filter(all_valid(2, 2, {1, nan, 3, 4}), 3), std::invalid_argument);
  EXPECT_THROW(median_filter(all_valid(2, 2, {1, 2, -inf, 4}), 3), std::invalid_argument);
  // At an invalid pixel it is no input, so no error, and no NaN out.
  const PixelMap out = median_filter(map_from(2, 2, {1, nan, 3, 4}, {1, 0, 1, 1}), 3);
  for (size_t i = 0; i < out.size(); ++i) EXPECT_FALSE(std::isnan(out.value[i]));
  EXPECT_EQ(out.value[0], 3.0);  // {1, 3, 4}
}

TEST(MedianFilter, InconsistentMapIsAnError) {
  PixelMap in(3, 3);
  in.valid.pop_back();
  EXPECT_THROW(median_filter(in, 3), std::invalid_argument);
}

TEST(MedianFilter, FullSize640x480MatchesBruteForceOnSampledPixels) {
  Rng rng(29);
  const PixelMap in = random_map(640, 480, 0.1, rng);
  for (int window : {3, 5}) {
    const auto start = std::chrono::steady_clock::now();
    const PixelMap out = median_filter(in, window);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("640x480, %dx%d window: %.3f s\n", window, window, seconds);
    // Corners and edges, then random pixels.
    std::vector<std::pair<int, int>> pixels = {{0, 0}, {639, 0}, {0, 479}, {639, 479}, {1, 1}, {320, 0}, {0, 240}};
    for (int n = 0; n < 500; ++n) pixels.push_back({int(rng.uniform() * 640), int(rng.uniform() * 480)});
    for (auto [x, y] : pixels) {
      const size_t i = in.index(x, y);
      ASSERT_EQ(out.valid[i], in.valid[i]);
      if (in.valid[i]) {
        EXPECT_EQ(out.value[i], brute_force_median(in, x, y, window)) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace ps
