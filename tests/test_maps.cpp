// The maps of Sections 3.1-3.3 (V, D, S, M) one by one against hand-counted
// and hand-computed values, the whole stage on synthetic inputs whose
// outputs follow by hand, and the dumps read back.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "image/exr_io.h"
#include "maps/importance_maps.h"
#include "maps/map_dump.h"
#include "maps/median_filter.h"
#include "maps/photon_density_map.h"
#include "maps/scalar_importance_map.h"
#include "maps/scale_map.h"
#include "maps/visual_importance_map.h"
#include "math/rng.h"
#include "paper/importance_equations.h"

namespace ps {
namespace {

constexpr double kPi = 3.14159265358979323846;

HitPoint hit_point_at(double x, double y, double z, const Rgb& beta, int32_t pixel) {
  HitPoint hp;
  hp.p = Vec3(Real(x), Real(y), Real(z));
  hp.n = Vec3(0, 0, 1);
  hp.beta = beta;
  hp.pixel = pixel;
  return hp;
}

// One hit point per pixel of a w x h image, at world (x, y, 0), with
// throughput beta(x, y); pixels listed in holes get none.
template <typename Beta>
std::vector<HitPoint> grid_hit_points(int w, int h, Beta beta, const std::vector<int>& holes = {}) {
  std::vector<HitPoint> hps;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int pixel = y * w + x;
      if (std::find(holes.begin(), holes.end(), pixel) != holes.end()) continue;
      hps.push_back(hit_point_at(x, y, 0, beta(x, y), pixel));
    }
  return hps;
}

PixelMap map_from(int w, int h, const std::vector<double>& values, const std::vector<uint8_t>& valid) {
  PixelMap m(w, h);
  m.value = values;
  m.valid = valid;
  return m;
}

// ---- Eq. (8): the visual importance map ----

TEST(VisualImportanceMap, Eq8CountsGridNeighboursWithinD) {
  // A 4 x 3 grid of unit spacing with unit throughput: I_j = L = luminance(1).
  const auto hps = grid_hit_points(4, 3, [](int, int) { return Rgb(1); });
  const double L = hit_point_importance(Rgb(1));
  // d = 1: the four axis neighbours at distance exactly 1 count (closed
  // ball), the diagonals (sqrt 2) do not; with the point itself:
  const int count_d1[12] = {3, 4, 4, 3,  //
                            4, 5, 5, 4,  //
                            3, 4, 4, 3};
  // d = 1.5: the diagonals too, distance 2 not.
  const int count_d15[12] = {4, 6, 6, 4,  //
                             6, 9, 9, 6,  //
                             4, 6, 6, 4};
  const PixelMap m1 = visual_importance_map(hps, 4, 3, 1.0);
  const PixelMap m15 = visual_importance_map(hps, 4, 3, 1.5);
  for (size_t i = 0; i < 12; ++i) {
    ASSERT_EQ(m1.valid[i], 1);
    EXPECT_NEAR(m1.value[i], count_d1[i] * L / kPi, 1e-14) << i;
    EXPECT_NEAR(m15.value[i], count_d15[i] * L / (kPi * 2.25), 1e-14) << i;
  }
}

TEST(VisualImportanceMap, Eq8SumsTheNeighboursOwnImportance) {
  // Pixel j has throughput (0, j + 1, 0): I_j = 0.7152 (j + 1).
  const auto hps = grid_hit_points(4, 3, [](int x, int y) { return Rgb(0, 4 * y + x + 1, 0); });
  const PixelMap m = visual_importance_map(hps, 4, 3, 1.0);
  // Pixel (1, 1) = 5: neighbours 1, 4, 5, 6, 9 -> (2 + 5 + 6 + 7 + 10) 0.7152.
  EXPECT_NEAR(m.value[5], 30 * 0.7152 / kPi, 1e-13);
  // Pixel (0, 0): 0, 1, 4 -> (1 + 2 + 5) 0.7152.
  EXPECT_NEAR(m.value[0], 8 * 0.7152 / kPi, 1e-13);
  // Pixel (3, 2) = 11: 7, 10, 11 -> (8 + 11 + 12) 0.7152.
  EXPECT_NEAR(m.value[11], 31 * 0.7152 / kPi, 1e-13);
}

TEST(VisualImportanceMap, Eq8NeighboursAreFoundInWorldSpace) {
  // Pixels 0 and 2 see nearly the same point; pixel 1, their image
  // neighbour, sees a point far away.
  const std::vector<HitPoint> hps = {hit_point_at(0, 0, 0, Rgb(1, 0, 0), 0),
                                     hit_point_at(10, 0, 0, Rgb(1, 0, 0), 1),
                                     hit_point_at(0.1, 0, 0, Rgb(0, 0, 1), 2)};
  const PixelMap m = visual_importance_map(hps, 3, 1, 0.5);
  const double area = kPi * 0.25;
  EXPECT_NEAR(m.value[0], (0.2126 + 0.0722) / area, 1e-14);
  EXPECT_NEAR(m.value[1], 0.2126 / area, 1e-14);
  EXPECT_NEAR(m.value[2], (0.2126 + 0.0722) / area, 1e-14);
}

TEST(VisualImportanceMap, PixelsWithoutHitPointAreInvalid) {
  const auto hps = grid_hit_points(3, 2, [](int, int) { return Rgb(1); }, {1, 5});
  const PixelMap m = visual_importance_map(hps, 3, 2, 0.5);
  const uint8_t want[6] = {1, 0, 1, 1, 1, 0};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(m.valid[i], want[i]) << i;
    if (!want[i]) {
      EXPECT_EQ(m.value[i], 0.0);
    }
  }
  // No hit point at all: an all-invalid map, no error.
  const PixelMap empty = visual_importance_map({}, 3, 2, 0.5);
  for (uint8_t v : empty.valid) EXPECT_EQ(v, 0);
}

TEST(VisualImportanceMap, ParameterAndInputErrors) {
  const auto hps = grid_hit_points(2, 2, [](int, int) { return Rgb(1); });
  EXPECT_THROW(visual_importance_map(hps, 2, 2, 0.0), std::invalid_argument);
  EXPECT_THROW(visual_importance_map({}, 2, 2, 0.0), std::invalid_argument);
  EXPECT_THROW(visual_importance_map(hps, 2, 2, -1.0), std::invalid_argument);
  EXPECT_THROW(visual_importance_map(hps, 2, 2, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(visual_importance_map(hps, 2, 2, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  EXPECT_THROW(visual_importance_map(hps, 2, 1, 1.0), std::invalid_argument);  // pixel 3 outside
  std::vector<HitPoint> twice = hps;
  twice.push_back(hit_point_at(5, 5, 5, Rgb(1), 2));
  EXPECT_THROW(visual_importance_map(twice, 2, 2, 1.0), std::invalid_argument);
  std::vector<HitPoint> negative = hps;
  negative[0].beta = Rgb(-1, 0, 0);
  EXPECT_THROW(visual_importance_map(negative, 2, 2, 1.0), std::invalid_argument);
}

// ---- The clamp after Eq. (8) ----

TEST(VisualImportanceMap, ClampNormalizesOverValidPixels) {
  // The invalid pixel's 100 must not set v_max.
  const PixelMap raw = map_from(4, 1, {2, 4, 6, 100}, {1, 1, 1, 0});
  const PixelMap c = clamp_importance_map(raw, 0.10, 0.85);
  EXPECT_EQ(c.value[0], 0.10);
  EXPECT_DOUBLE_EQ(c.value[1], 0.5);
  EXPECT_EQ(c.value[2], 0.85);
  EXPECT_EQ(c.valid[3], 0);
  EXPECT_EQ(c.value[3], 0.0);
}

TEST(VisualImportanceMap, ClampOfConstantMapIsUpperBound) {
  const PixelMap c = clamp_importance_map(map_from(3, 1, {7, 7, 0}, {1, 1, 0}), 0.10, 0.85);
  EXPECT_EQ(c.value[0], 0.85);
  EXPECT_EQ(c.value[1], 0.85);
  EXPECT_EQ(c.valid[2], 0);
  // All invalid: nothing to clamp, no error.
  const PixelMap none = clamp_importance_map(PixelMap(3, 1), 0.10, 0.85);
  for (uint8_t v : none.valid) EXPECT_EQ(v, 0);
  EXPECT_THROW(clamp_importance_map(PixelMap(3, 1), 0.9, 0.85), std::invalid_argument);
}

// ---- The photon density map D and its power law ----

TEST(PhotonDensityMap, CountOverDiscAreaAtPixelsWithHitPoints) {
  std::vector<SppmPixelStats> stats(3);
  stats[0].N = 10, stats[0].R = 2;
  stats[1].N = 7, stats[1].R = 0.5;
  stats[2].N = 3, stats[2].R = 0;  // no hit point: its R is never read
  const PixelMap D = photon_density_map(stats, {1, 1, 0}, 3, 1);
  EXPECT_DOUBLE_EQ(D.value[0], 10 / (4 * kPi));
  EXPECT_DOUBLE_EQ(D.value[1], 28 / kPi);
  EXPECT_EQ(D.valid[2], 0);
  EXPECT_EQ(D.value[2], 0.0);
  EXPECT_THROW(photon_density_map(stats, {1, 1, 1}, 3, 1), std::invalid_argument);  // R = 0
  EXPECT_THROW(photon_density_map(stats, {1, 1}, 3, 1), std::invalid_argument);
  EXPECT_THROW(photon_density_map(stats, {1, 1, 0, 0}, 2, 2), std::invalid_argument);
}

TEST(PhotonDensityMap, PowerLawOverValidMaximum) {
  const PixelMap D = map_from(4, 1, {0, 2, 4, 100}, {1, 1, 1, 0});
  const TransformedDensity t = transform_density_map(D, 0.7);
  EXPECT_FALSE(t.density_was_zero);
  EXPECT_EQ(t.map.value[0], 0.0);
  EXPECT_NEAR(t.map.value[1], 0.6155722066724582, 1e-15);  // 0.5^0.7
  EXPECT_EQ(t.map.value[2], 1.0);
  EXPECT_EQ(t.map.valid[3], 0);
  EXPECT_THROW(transform_density_map(D, 0.0), std::invalid_argument);
}

TEST(PhotonDensityMap, ZeroMaximumGivesZerosAndFlag) {
  const TransformedDensity t = transform_density_map(map_from(3, 1, {0, 0, 5}, {1, 1, 0}), 0.7);
  EXPECT_TRUE(t.density_was_zero);
  EXPECT_EQ(t.map.value[0], 0.0);
  EXPECT_EQ(t.map.value[1], 0.0);
  EXPECT_EQ(t.map.valid[0], 1);
  EXPECT_EQ(t.map.valid[2], 0);
  EXPECT_TRUE(transform_density_map(PixelMap(2, 2), 0.7).density_was_zero);  // nothing valid
}

// ---- Eq. (9): the scale map ----

TEST(ScaleMap, MiddleDensityReadings) {
  // Valid 1, 2, 3, 10; the invalid 1000 takes no part.
  const PixelMap rho = map_from(5, 1, {1, 2, 3, 10, 1000}, {1, 1, 1, 1, 0});
  EXPECT_DOUBLE_EQ(middle_density(rho, RhoMid::mean), 4.0);
  EXPECT_DOUBLE_EQ(middle_density(rho, RhoMid::median), 2.5);
  EXPECT_DOUBLE_EQ(middle_density(rho, RhoMid::mid_range), 5.5);
  const PixelMap odd = map_from(3, 1, {9, 1, 4}, {1, 1, 1});
  EXPECT_EQ(middle_density(odd, RhoMid::median), 4.0);
  EXPECT_EQ(middle_density(PixelMap(2, 1), RhoMid::mean), 0.0);
}

TEST(ScaleMap, Eq9PerPixelWithMeanDensity) {
  // rho_mid = 4: r = 0.25, 0.5, 0.75, 2.5.
  const PixelMap rho = map_from(5, 1, {1, 2, 3, 10, 1000}, {1, 1, 1, 1, 0});
  const ScaleMap s = scale_map(rho, 0.3, 4, RhoMid::mean);
  EXPECT_FALSE(s.flat);
  EXPECT_DOUBLE_EQ(s.rho_mid, 4.0);
  EXPECT_NEAR(s.map.value[0], 1 + 4 * std::exp(0.75), 1e-14);
  EXPECT_NEAR(s.map.value[1], std::exp(0.5), 1e-15);
  EXPECT_NEAR(s.map.value[2], std::exp(0.25), 1e-15);
  EXPECT_EQ(s.map.value[3], 1.0);
  EXPECT_EQ(s.map.valid[4], 0);
  EXPECT_EQ(s.map.value[4], 0.0);
  // With the median 2.5: r = 0.4, 0.8, 1.2, 4.
  const ScaleMap m = scale_map(rho, 0.3, 4, RhoMid::median);
  EXPECT_NEAR(m.map.value[0], std::exp(0.6), 1e-15);
  EXPECT_NEAR(m.map.value[1], std::exp(0.2), 1e-15);
  EXPECT_EQ(m.map.value[2], 1.0);
}

TEST(ScaleMap, ZeroMiddleDensityGivesOneEverywhereAndFlag) {
  const ScaleMap s = scale_map(map_from(3, 1, {0, 0, 7}, {1, 1, 0}), 0.3, 4, RhoMid::mean);
  EXPECT_TRUE(s.flat);
  EXPECT_EQ(s.rho_mid, 0.0);
  EXPECT_EQ(s.map.value[0], 1.0);
  EXPECT_EQ(s.map.value[1], 1.0);
  EXPECT_EQ(s.map.valid[2], 0);
  // The median reading is 0 when most visible pixels got no photon.
  const ScaleMap m = scale_map(map_from(4, 1, {0, 0, 0, 5}, {1, 1, 1, 1}), 0.3, 4, RhoMid::median);
  EXPECT_TRUE(m.flat);
  for (double v : m.map.value) EXPECT_EQ(v, 1.0);
  // The mean of the same map is not.
  EXPECT_FALSE(scale_map(map_from(4, 1, {0, 0, 0, 5}, {1, 1, 1, 1}), 0.3, 4, RhoMid::mean).flat);
}

TEST(ScaleMap, MeanOfEqualDensitiesIsThatDensity) {
  // 0.1 + 0.1 + 0.1 = 0.30000000000000004, a third of which is above 0.1:
  // unclamped, r would be 1 - 2e-16 and s = exp(2e-16) = 1 + 2e-16.
  const PixelMap rho = map_from(3, 1, {0.1, 0.1, 0.1}, {1, 1, 1});
  EXPECT_EQ(middle_density(rho, RhoMid::mean), 0.1);
  for (double v : scale_map(rho, 0.3, 4, RhoMid::mean).map.value) EXPECT_EQ(v, 1.0);
}

TEST(ScaleMap, ParameterErrors) {
  const PixelMap rho = map_from(2, 1, {1, 2}, {1, 1});
  EXPECT_THROW(scale_map(rho, 0.0, 4, RhoMid::mean), std::invalid_argument);
  EXPECT_THROW(scale_map(rho, 1.5, 4, RhoMid::mean), std::invalid_argument);
  EXPECT_THROW(scale_map(rho, 0.3, -1, RhoMid::mean), std::invalid_argument);
  EXPECT_THROW(scale_map(PixelMap(2, 1), 0.0, 4, RhoMid::mean), std::invalid_argument);  // even if empty
  EXPECT_THROW(scale_map(map_from(2, 1, {1, -2}, {1, 1}), 0.3, 4, RhoMid::mean), std::invalid_argument);
  EXPECT_THROW(scale_map(map_from(2, 1, {1, std::nan("")}, {1, 1}), 0.3, 4, RhoMid::mean),
               std::invalid_argument);
}

PixelMap random_density(int w, int h, Rng& rng) {
  PixelMap m(w, h);
  for (size_t i = 0; i < m.size(); ++i) {
    m.valid[i] = rng.uniform() < 0.85;
    // Power-law-like values in [0, 1] with exact zeros (unlit pixels).
    const double u = rng.uniform_double();
    m.value[i] = m.valid[i] ? (u < 0.1 ? 0.0 : std::pow(u, 3.0)) : 0.0;
  }
  return m;
}

TEST(ScaleMap, MinimumIsExactlyOneUnderEveryReading) {
  // notes/equations.md: under the mean reading some pixel has r >= 1, so
  // s_min = 1 and Eq. (10)'s printed (s_i - 1) equals the s_min reading.
  Rng rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const PixelMap rho = random_density(1 + trial % 9, 1 + trial % 7, rng);
    if (valid_range(rho).max == 0) continue;
    for (RhoMid reading : {RhoMid::mean, RhoMid::median, RhoMid::mid_range}) {
      const ScaleMap s = scale_map(rho, 0.3, 4, reading);
      if (s.flat) {
        EXPECT_EQ(reading, RhoMid::median);  // only the median can be 0 here
        continue;
      }
      EXPECT_EQ(valid_range(s.map).min, 1.0) << "trial " << trial << " reading " << int(reading);
    }
  }
}

// ---- Eq. (10): the scalar importance map ----

TEST(ScalarImportanceMap, StaysBetweenVisualImportanceAndItsMaximum) {
  Rng rng(23);
  for (int trial = 0; trial < 40; ++trial) {
    const PixelMap rho = random_density(12, 9, rng);
    const ScaleMap s = scale_map(rho, 0.3, 4, RhoMid::mean);
    PixelMap v(12, 9);
    v.valid = rho.valid;
    for (size_t i = 0; i < v.size(); ++i) v.value[i] = v.valid[i] ? 0.1 + 0.75 * rng.uniform_double() : 0.0;
    const PixelMap m = scalar_importance_map(v, s.map);
    const ValidRange vr = valid_range(v), sr = valid_range(s.map);
    if (vr.count == 0) continue;
    EXPECT_EQ(sr.min, 1.0);
    for (size_t i = 0; i < m.size(); ++i) {
      ASSERT_EQ(m.valid[i], v.valid[i]);
      if (!m.valid[i]) continue;
      EXPECT_GE(m.value[i], v.value[i]);
      EXPECT_LE(m.value[i], vr.max);
      // Through the printed form (s_i - 1), equal here since s_min = 1.
      const double printed =
          sr.max == sr.min ? v.value[i] : v.value[i] + (vr.max - v.value[i]) * (s.map.value[i] - 1) / (sr.max - sr.min);
      EXPECT_NEAR(m.value[i], printed, 1e-15);
      if (s.map.value[i] == sr.min) {
        EXPECT_EQ(m.value[i], v.value[i]);
      }
    }
  }
}

TEST(ScalarImportanceMap, HandValuesAndFlatScale) {
  // v = 0.2, 0.5, 0.8, s = 1, 3, 5: m = 0.2, 0.5 + 0.3 / 2, 0.8.
  const PixelMap v = map_from(4, 1, {0.2, 0.5, 0.8, 0}, {1, 1, 1, 0});
  const PixelMap m = scalar_importance_map(v, map_from(4, 1, {1, 3, 5, 0}, {1, 1, 1, 0}));
  EXPECT_EQ(m.value[0], 0.2);
  EXPECT_DOUBLE_EQ(m.value[1], 0.65);
  EXPECT_DOUBLE_EQ(m.value[2], 0.8);
  EXPECT_EQ(m.valid[3], 0);
  // s_max = s_min: m = v.
  const PixelMap flat = scalar_importance_map(v, map_from(4, 1, {2, 2, 2, 0}, {1, 1, 1, 0}));
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(flat.value[i], v.value[i]);
}

TEST(ScalarImportanceMap, MapsMustCoverTheSamePixels) {
  const PixelMap v = map_from(2, 1, {0.2, 0.5}, {1, 1});
  EXPECT_THROW(scalar_importance_map(v, map_from(2, 1, {1, 2}, {1, 0})), std::invalid_argument);
  EXPECT_THROW(scalar_importance_map(v, map_from(1, 2, {1, 2}, {1, 1})), std::invalid_argument);
}

// ---- The whole stage ----

// An 8 x 4 image, hit points at world (x, y, 0), d = 0.5 (each hit point is
// its own only neighbour). Photon statistics: rows 0-1 lit (N = 100),
// rows 2-3 dim (N = 5), R = 0.5. A row step survives the 3x3 median: each
// pixel's window holds more of its own side than of the other.
std::vector<SppmPixelStats> density_step_statistics(double N_dim = 5) {
  std::vector<SppmPixelStats> stats(32);
  for (int p = 0; p < 32; ++p) {
    stats[size_t(p)].R = 0.5;
    stats[size_t(p)].N = p < 16 ? 100 : N_dim;
  }
  return stats;
}

const double kDim = std::pow(0.05, 0.7);  // (5 / 100)^0.7 = 0.1228

// The m the chain samples by: a pixel without a hit point gets the map's
// smallest m (never 0, or photons landing only near the hit points it
// holds later would never be sampled), the others keep theirs.
TEST(ScalarImportanceMap, FloorGivesPixelsWithoutHitPointTheSmallestM) {
  PixelMap M(3, 2);
  const double values[] = {0.3, 0, 0.7, 0.5, 0, 0.85};
  for (size_t i = 0; i < 6; ++i) {
    M.value[i] = values[i];
    M.valid[i] = values[i] > 0;
  }
  EXPECT_EQ(floored_scalar_importance(M), (std::vector<double>{0.3, 0.3, 0.7, 0.5, 0.3, 0.85}));
}

// No valid pixel, or a smallest m that is not > 0 (a clamp bound of 0):
// the floor is 1, and every pixel's m is at least 1.
TEST(ScalarImportanceMap, FloorIsOneWithoutAPositiveMinimum) {
  EXPECT_EQ(floored_scalar_importance(PixelMap(2, 1)), (std::vector<double>{1, 1}));
  PixelMap M(3, 1);
  M.valid = {1, 1, 0};
  M.value = {0, 0.5, 0};
  EXPECT_EQ(floored_scalar_importance(M), (std::vector<double>{1, 1, 1}));
  M.value = {0.25, 2, 0};
  EXPECT_EQ(floored_scalar_importance(M), (std::vector<double>{0.25, 2, 0.25}));
  M.value.pop_back();
  EXPECT_THROW(floored_scalar_importance(M), std::invalid_argument);
}

TEST(ImportanceMaps, UniformImportanceWithDensityStep) {
  // Unit throughput everywhere, no hit point in pixel 0.
  const auto hps = grid_hit_points(8, 4, [](int, int) { return Rgb(1); }, {0});
  const ImportanceMaps maps = build_importance_maps(hps, 8, 4, 0.5, density_step_statistics(), {});
  const std::vector<double> m = floored_scalar_importance(maps.scalar);
  const double I = hit_point_importance(Rgb(1)) / (kPi * 0.25);
  // rho_mid: 15 lit pixels at 1, 16 dim ones at kDim.
  const double rho_mid = (15 + 16 * kDim) / 31;
  const double s_dim = 1 + 4 * std::exp(1 - kDim / rho_mid);  // r = 0.224 <= delta
  EXPECT_FALSE(maps.density_was_zero);
  EXPECT_FALSE(maps.scale_was_flat);
  EXPECT_NEAR(maps.rho_mid, rho_mid, 1e-15);
  for (int p = 0; p < 32; ++p) {
    SCOPED_TRACE(p);
    const size_t i = size_t(p);
    if (p == 0) {
      for (const PixelMap* m : {&maps.visual_raw, &maps.visual_clamped, &maps.visual, &maps.density_raw,
                                &maps.density, &maps.scale, &maps.scalar})
        EXPECT_EQ(m->valid[0], 0);
      EXPECT_EQ(m[0], 0.85);  // the map's smallest m, not 0
      continue;
    }
    const bool lit = p < 16;
    EXPECT_NEAR(maps.visual_raw.value[i], I, 1e-13);
    EXPECT_EQ(maps.visual_clamped.value[i], 0.85);  // a constant map
    EXPECT_EQ(maps.visual.value[i], 0.85);
    EXPECT_DOUBLE_EQ(maps.density_raw.value[i], (lit ? 100 : 5) / (kPi * 0.25));
    EXPECT_NEAR(maps.density.value[i], lit ? 1.0 : kDim, 1e-15);
    EXPECT_NEAR(maps.scale.value[i], lit ? 1.0 : s_dim, 1e-13);
    // V is constant, so v_i = v_max and Eq. (10) leaves it: M = V.
    EXPECT_EQ(maps.scalar.value[i], 0.85);
    EXPECT_EQ(m[i], 0.85);
  }
}

TEST(ImportanceMaps, OtherMiddleDensityReadings) {
  const auto hps = grid_hit_points(8, 4, [](int, int) { return Rgb(1); }, {0});
  ImportanceMapSettings settings;
  // Median of 15 values 1 and 16 values kDim: kDim, so the dim rows have
  // r = 1 and s = exp(0) = 1: all of S is 1, without the flag.
  settings.rho_mid = RhoMid::median;
  const ImportanceMaps median = build_importance_maps(hps, 8, 4, 0.5, density_step_statistics(), settings);
  EXPECT_FALSE(median.scale_was_flat);
  EXPECT_NEAR(median.rho_mid, kDim, 1e-15);
  for (size_t i = 1; i < 32; ++i) EXPECT_EQ(median.scale.value[i], 1.0);
  // Mid-range (1 + kDim) / 2.
  settings.rho_mid = RhoMid::mid_range;
  const ImportanceMaps mid = build_importance_maps(hps, 8, 4, 0.5, density_step_statistics(), settings);
  const double r = kDim / ((1 + kDim) / 2);
  EXPECT_NEAR(mid.scale.value[20], 1 + 4 * std::exp(1 - r), 1e-13);
}

// Throughput by column: normalized importance 0, 0, 0.3, 0.4, 0.5, 0.6, 1, 1,
// clamped to 0.1, 0.1, 0.3, 0.4, 0.5, 0.6, 0.85, 0.85. Monotone across
// columns and constant down them, so a 3x3 median gives back the same map.
const double kColumnBeta[8] = {0, 0, 0.3, 0.4, 0.5, 0.6, 1, 1};
const double kColumnV[8] = {0.1, 0.1, 0.3, 0.4, 0.5, 0.6, 0.85, 0.85};

std::vector<HitPoint> gradient_hit_points() {
  return grid_hit_points(8, 4, [](int x, int) { return Rgb(kColumnBeta[x]); });
}

TEST(ImportanceMaps, ImportanceGradientMeetsDensityStep) {
  const ImportanceMaps maps = build_importance_maps(gradient_hit_points(), 8, 4, 0.5, density_step_statistics(), {});
  const double s_dim = 1 + 4 * std::exp(1 - kDim / ((1 + kDim) / 2));
  for (int p = 0; p < 32; ++p) {
    SCOPED_TRACE(p);
    const size_t i = size_t(p);
    const int x = p % 8;
    const bool lit = p < 16;
    EXPECT_NEAR(maps.visual_clamped.value[i], kColumnV[x], 1e-14);
    EXPECT_NEAR(maps.visual.value[i], kColumnV[x], 1e-14);
    EXPECT_NEAR(maps.scale.value[i], lit ? 1.0 : s_dim, 1e-13);
    // Lit: s = s_min, M = V. Dim: s = s_max, M = v_max = 0.85.
    EXPECT_NEAR(maps.scalar.value[i], lit ? kColumnV[x] : 0.85, 1e-14);
  }
}

// The 3x3 median inside the pipeline (Sections 3.1, 3.2), on inputs it
// changes. V: unit throughput everywhere but one salt pixel (3, 1), five
// times brighter; normalized and clamped, the salt is 0.85 and every other
// pixel 0.1, and the median of the salt's window (eight 0.1) is 0.1. The
// density is flat (D' = 1, S = 1), so M = V = 0.1 everywhere.
TEST(ImportanceMaps, MedianRemovesASaltPixelFromV) {
  const int salt = 1 * 8 + 3;
  const auto hps = grid_hit_points(8, 4, [](int x, int y) { return Rgb(x == 3 && y == 1 ? 5.0 : 1.0); });
  const ImportanceMaps maps = build_importance_maps(hps, 8, 4, 0.5, density_step_statistics(100), {});
  EXPECT_EQ(maps.visual_clamped.value[salt], 0.85);
  for (size_t i = 0; i < 32; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(maps.visual.value[i], 0.1);
    EXPECT_EQ(maps.scale.value[i], 1.0);
    EXPECT_EQ(maps.scalar.value[i], 0.1);
  }
}

// D': N = 100 everywhere but one salt pixel (4, 2) with N = 1000. After the
// power law the salt is 1 and every other pixel 0.1^0.7; the median gives
// the salt 0.1^0.7 too, so D' is flat, r = 1, S = 1 (Eq. (9)) and Eq. (10)
// leaves M = V, the column gradient. Unfiltered, the salt would raise
// rho_mid above the other pixels (r = 0.89, s = exp(0.11)) and M = v_max there.
TEST(ImportanceMaps, MedianRemovesASaltPixelFromTheDensity) {
  const int salt = 2 * 8 + 4;
  std::vector<SppmPixelStats> stats = density_step_statistics(100);
  stats[salt].N = 1000;
  const ImportanceMaps maps = build_importance_maps(gradient_hit_points(), 8, 4, 0.5, stats, {});
  EXPECT_DOUBLE_EQ(maps.density_raw.value[salt], 1000 / (kPi * 0.25));
  const double flat = std::pow(0.1, 0.7);
  for (int p = 0; p < 32; ++p) {
    SCOPED_TRACE(p);
    const size_t i = size_t(p);
    EXPECT_NEAR(maps.density.value[i], flat, 1e-15);
    EXPECT_NEAR(maps.scale.value[i], 1.0, 1e-14);
    EXPECT_NEAR(maps.scalar.value[i], kColumnV[p % 8], 1e-14);
  }
}

TEST(ImportanceMaps, NoPhotonsGiveZeroDensityFlatScaleAndMEqualsV) {
  std::vector<SppmPixelStats> stats = density_step_statistics();
  for (SppmPixelStats& s : stats) s.N = 0;
  const ImportanceMaps maps = build_importance_maps(gradient_hit_points(), 8, 4, 0.5, stats, {});
  EXPECT_TRUE(maps.density_was_zero);
  EXPECT_TRUE(maps.scale_was_flat);
  EXPECT_EQ(maps.rho_mid, 0.0);
  for (size_t i = 0; i < 32; ++i) {
    EXPECT_EQ(maps.density.valid[i], 1);
    EXPECT_EQ(maps.density.value[i], 0.0);
    EXPECT_EQ(maps.scale.value[i], 1.0);
    EXPECT_EQ(maps.scalar.value[i], maps.visual.value[i]);
  }
}

TEST(ImportanceMaps, ParameterErrors) {
  const auto hps = gradient_hit_points();
  const auto stats = density_step_statistics();
  EXPECT_THROW(build_importance_maps(hps, 8, 4, 0.0, stats, {}), std::invalid_argument);
  EXPECT_THROW(build_importance_maps(hps, 8, 4, 0.5, std::vector<SppmPixelStats>(31), {}),
               std::invalid_argument);
  auto with = [](auto change) {
    ImportanceMapSettings s;
    change(s);
    return s;
  };
  EXPECT_THROW(build_importance_maps(hps, 8, 4, 0.5, stats, with([](auto& s) { s.median_window = 2; })),
               std::invalid_argument);
  EXPECT_THROW(build_importance_maps(hps, 8, 4, 0.5, stats, with([](auto& s) { s.clamp_lo = 0.9; })),
               std::invalid_argument);
  EXPECT_THROW(build_importance_maps(hps, 8, 4, 0.5, stats, with([](auto& s) { s.density_exponent = 0; })),
               std::invalid_argument);
  EXPECT_THROW(build_importance_maps(hps, 8, 4, 0.5, stats, with([](auto& s) { s.delta = 0; })),
               std::invalid_argument);
  EXPECT_THROW(build_importance_maps(hps, 8, 4, 0.5, stats, with([](auto& s) { s.k = -4; })),
               std::invalid_argument);
}

// ---- Dumps ----

// A directory per test and process (ctest may run Release and ASan at
// once), removed however the test ends.
struct TempDir {
  std::string path;
  explicit TempDir(const std::string& name)
      : path((std::filesystem::temp_directory_path() /
              ("photonshoot_maps_" + std::to_string(getpid()) + "_" + name))
                 .string()) {}
  ~TempDir() { std::filesystem::remove_all(path); }
};

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in.gcount() == 8 && std::string(sig + 1, 3) == "PNG";
}

std::string metadata_value(const Image& image, const std::string& key) {
  for (const auto& [k, v] : image.metadata)
    if (k == key) return v;
  return "<missing>";
}

TEST(MapDump, ImportanceMapsDecodeToTheirValues) {
  const TempDir dir("importance");
  const auto hps = grid_hit_points(8, 4, [](int x, int) { return Rgb(kColumnBeta[x]); }, {9});
  const ImportanceMaps maps = build_importance_maps(hps, 8, 4, 0.5, density_step_statistics(), {});
  dump_importance_maps(maps, dir.path + "/maps");
  const std::pair<const char*, const PixelMap*> dumped[] = {
      {"visual_raw", &maps.visual_raw}, {"visual", &maps.visual}, {"density_raw", &maps.density_raw},
      {"density", &maps.density},       {"scale", &maps.scale},   {"scalar", &maps.scalar}};
  for (const auto& [name, map] : dumped) {
    SCOPED_TRACE(name);
    const std::string stem = dir.path + "/maps/" + name;
    const Image image = read_exr(stem + ".exr");
    ASSERT_EQ(image.width, 8);
    ASSERT_EQ(image.height, 4);
    for (size_t i = 0; i < 32; ++i)
      for (size_t c = 0; c < 3; ++c)
        EXPECT_EQ(image.rgb[3 * i + c], map->valid[i] ? float(map->value[i]) : 0.0f) << i;
    EXPECT_EQ(metadata_value(image, "map"), name);
    EXPECT_EQ(metadata_value(image, "valid_pixels"), "31");
    EXPECT_EQ(metadata_value(image, "scale_was_flat"), "0");
    EXPECT_EQ(std::stod(metadata_value(image, "rho_mid")), maps.rho_mid);
    EXPECT_TRUE(is_png(stem + ".png"));
  }
  // The invalid pixel really is 0 in the file, while valid ones are not.
  const Image scale = read_exr(dir.path + "/maps/scale.exr");
  EXPECT_EQ(scale.rgb[3 * 9], 0.0f);
  EXPECT_GE(scale.rgb[3 * 8], 1.0f);
}

TEST(MapDump, PhotonDistributionDecodesToCounts) {
  const TempDir dir("photons");
  std::filesystem::create_directories(dir.path);
  std::vector<double> counts(6 * 5);
  for (size_t i = 0; i < counts.size(); ++i) counts[i] = double(i * i % 7);
  dump_photon_distribution(counts, 6, 5, dir.path + "/photons");
  const Image image = read_exr(dir.path + "/photons.exr");
  ASSERT_EQ(image.width, 6);
  ASSERT_EQ(image.height, 5);
  for (size_t i = 0; i < counts.size(); ++i)
    for (size_t c = 0; c < 3; ++c) EXPECT_EQ(image.rgb[3 * i + c], float(counts[i])) << i;
  EXPECT_EQ(metadata_value(image, "map"), "photon_distribution");
  EXPECT_TRUE(is_png(dir.path + "/photons.png"));
  EXPECT_THROW(dump_photon_distribution(counts, 5, 5, dir.path + "/bad"), std::invalid_argument);
}

}  // namespace
}  // namespace ps
