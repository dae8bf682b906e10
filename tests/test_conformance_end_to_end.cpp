// Issue 24's part 5: behaviours one unit test each guarded, seen here end
// to end in the command line's outputs, on conformance scenes
// (tests/data/conformance/): the frozen f of Eq. (11) after ten chain
// passes, the median filters in the dumped maps, M(p) as a maximum. (The
// eye throughput in the gather, the eye roulette's 1/q and the shading
// factor of trace-photons have theirs in tests/test_conformance.cpp; the
// lazy mutation's fresh numbers in tests/test_random_streams.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "conformance_files.h"
#include "image/exr_io.h"

namespace ps {
namespace {

using testing::CsvHitPoint;
using testing::read_hit_points;
using testing::read_json;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;

// A render of conformance scene `name` with `arguments` into a fresh
// directory *dir (stats.json, image.exr; "DIR" in `arguments` stands for
// it), its --stats parsed.
JsonValue render_conformance(const std::string& test, const std::string& name, std::string arguments,
                             std::string* dir) {
  *dir = scratch_dir("conformance_" + test);
  for (size_t at; (at = arguments.find("DIR")) != std::string::npos;) arguments.replace(at, 3, *dir);
  const auto r = run_cli("render " + source_path("tests/data/conformance/" + name + ".gltf") + " " + arguments +
                         " --seed 1 --quiet --stats " + *dir + "/stats.json --out " + *dir + "/image.exr");
  EXPECT_EQ(r.status, 0) << r.output;
  return read_json(*dir + "/stats.json");
}

std::vector<double> json_numbers(const JsonValue* array) {
  std::vector<double> out;
  if (!array) {
    ADD_FAILURE() << "no such array";
    return out;
  }
  for (const JsonValue& v : array->items) out.push_back(v.number);
  return out;
}

// Eq. (11)'s f is frozen at the end of the tenth chain pass
// (--normalization frozen): the chain passes' image_scale, f after each
// pass, moves until the tenth and stays from then on, while the running f
// keeps moving. (The unit test: Normalization.FrozenAtTheTenthIterationEndVersusRunning.)
TEST(ConformanceEndToEnd, FrozenFStopsMovingAtTheEndOfTheTenthChainPass) {
  const std::string args = "--method ours --preprocess-passes 1 --iterations 13 --photons 200 --width 16 --height 16";
  std::string dir;
  for (const char* mode : {"frozen", "running"}) {
    JsonValue stats = render_conformance(std::string("frozen_f_") + mode, "roulette",
                                         args + " --normalization " + mode, &dir);
    const JsonValue* counters = json_member(stats, "counters");
    ASSERT_TRUE(counters);
    const JsonValue* passes = json_member(*counters, "chain_passes");
    ASSERT_TRUE(passes);
    const std::vector<double> iteration = json_numbers(json_member(*passes, "iteration"));
    const std::vector<double> f = json_numbers(json_member(*passes, "image_scale"));
    ASSERT_EQ(f.size(), 12u) << mode;  // chain passes at iterations 2 .. 13
    ASSERT_EQ(iteration.front(), 2);
    for (size_t k = 1; k < 10; ++k) EXPECT_NE(f[k], f[k - 1]) << mode << ": chain pass " << k + 1;
    for (size_t k = 10; k < 12; ++k) {
      if (std::string(mode) == "frozen")
        EXPECT_EQ(f[k], f[9]) << "chain pass " << k + 1 << " moved the frozen f";
      else
        EXPECT_NE(f[k], f[k - 1]) << "chain pass " << k + 1 << " left the running f where it was";
    }
  }
}

// The median of the valid values among the window x window square about
// (x, y), truncated at the borders; an even count's median is the mean of
// its two middle values (notes/equations.md, "Post-processing").
double median_at(const std::vector<double>& v, const std::vector<bool>& valid, int width, int height, int x, int y,
                 int window) {
  std::vector<double> values;
  for (int yy = std::max(0, y - window / 2); yy <= std::min(height - 1, y + window / 2); ++yy)
    for (int xx = std::max(0, x - window / 2); xx <= std::min(width - 1, x + window / 2); ++xx)
      if (valid[size_t(yy * width + xx)]) values.push_back(v[size_t(yy * width + xx)]);
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : values[n / 2 - 1] / 2 + values[n / 2] / 2;
}

// Checks that `filtered` is the 3x3 median of `unfiltered` at every valid
// pixel (to float rounding: the dumps are float, the run's maps double) and
// returns how many pixels the filter moved by more than 1e-3.
int check_median(const std::string& what, const std::vector<double>& unfiltered, const Image& filtered,
                 const std::vector<bool>& valid) {
  int moved = 0, wrong = 0;
  for (int y = 0; y < filtered.height; ++y) {
    for (int x = 0; x < filtered.width; ++x) {
      const size_t p = size_t(y * filtered.width + x);
      if (!valid[p]) continue;
      const double want = median_at(unfiltered, valid, filtered.width, filtered.height, x, y, 3);
      if (std::abs(double(filtered.rgb[3 * p]) - want) > 1e-5 && wrong++ < 5)
        ADD_FAILURE() << what << " pixel " << p << ": " << filtered.rgb[3 * p] << ", the median " << want;
      moved += std::abs(unfiltered[p] - want) > 1e-3;
    }
  }
  EXPECT_EQ(wrong, 0) << what;
  return moved;
}

// The dumped V and D' of ours are the 3x3 median of the clamped,
// normalized visual_raw and of (density_raw / max)^0.7 (Sections 3.1,
// 3.2), pixel by pixel; the filters move many pixels, so a missing one
// fails. (The unit tests: ImportanceMaps.MedianRemovesASaltPixelFromV,
// ImportanceMaps.MedianRemovesASaltPixelFromTheDensity.)
TEST(ConformanceEndToEnd, DumpedMapsAreTheMedianFilteredRawMaps) {
  std::string dir;
  render_conformance("maps", "eye_mirrors",
                     "--method ours --preprocess-passes 1 --iterations 2 --photons 2000 --width 32 --height 32 "
                     "--median-window 3 --delta 0.3 --k 4 --rho-mid mean --dump DIR/dump",
                     &dir);
  const std::vector<CsvHitPoint> hit_points = read_hit_points(dir + "/dump/hit_points.csv");
  const Image visual_raw = read_exr(dir + "/dump/visual_raw.exr"), visual = read_exr(dir + "/dump/visual.exr");
  const Image density_raw = read_exr(dir + "/dump/density_raw.exr"), density = read_exr(dir + "/dump/density.exr");
  ASSERT_EQ(visual.width, 32);
  std::vector<bool> valid(32 * 32, false);
  for (const CsvHitPoint& h : hit_points) valid[size_t(h.pixel)] = true;
  double v_lo = INFINITY, v_hi = -INFINITY, d_hi = 0;
  for (size_t p = 0; p < valid.size(); ++p) {
    if (!valid[p]) continue;
    v_lo = std::min(v_lo, double(visual_raw.rgb[3 * p]));
    v_hi = std::max(v_hi, double(visual_raw.rgb[3 * p]));
    d_hi = std::max(d_hi, double(density_raw.rgb[3 * p]));
  }
  ASSERT_GT(v_hi, v_lo);
  ASSERT_GT(d_hi, 0);
  std::vector<double> v(valid.size(), 0.0), d(valid.size(), 0.0);
  for (size_t p = 0; p < valid.size(); ++p) {
    v[p] = std::clamp((double(visual_raw.rgb[3 * p]) - v_lo) / (v_hi - v_lo), 0.10, 0.85);  // the clamp after Eq. (8)
    d[p] = std::pow(double(density_raw.rgb[3 * p]) / d_hi, 0.7);                           // D' = (D / D_max)^0.7
  }
  EXPECT_GE(check_median("V", v, visual, valid), 20);
  EXPECT_GE(check_median("D'", d, density, valid), 20);
}

// M(p) is the largest m of the hit points a path's photons land near, over
// all its bounces, not their sum: so f of Eq. (11), the mean of M U over
// the uniform companion paths, cannot exceed the largest m of the scalar
// map. In the albedo-1 room every path leaves 16 photons, most of them
// near hit points, so a sum would put f far above it. (The unit test:
// PathTargets.ScalarImportanceIsTheLargestMOverAllBounces.)
TEST(ConformanceEndToEnd, NormalizationIsAMeanOfMaximaNotOfSums) {
  std::string dir;
  JsonValue stats = render_conformance("max_m", "max_depth",
                                       "--method ours --preprocess-passes 1 --iterations 2 --photons 500 "
                                       "--width 32 --height 32 --normalization running --dump DIR/dump",
                                       &dir);
  const JsonValue* counters = json_member(stats, "counters");
  ASSERT_TRUE(counters);
  const double f = json_member(*counters, "image_scale")->number;
  const Image scalar = read_exr(dir + "/dump/scalar.exr");
  const std::vector<CsvHitPoint> hit_points = read_hit_points(dir + "/dump/hit_points.csv");
  double m_max = 0, m_min = INFINITY;
  for (const CsvHitPoint& h : hit_points) {
    m_max = std::max(m_max, double(scalar.rgb[3 * size_t(h.pixel)]));
    m_min = std::min(m_min, double(scalar.rgb[3 * size_t(h.pixel)]));
  }
  ASSERT_GT(m_min, 0);  // so no pixel's m is floored to 1 (floored_scalar_importance)
  EXPECT_GT(f, 0.5 * m_min);
  EXPECT_LE(f, m_max * (1 + 1e-6)) << "f above every hit point's m: M(p) summed, not the largest";
}

}  // namespace
}  // namespace ps
