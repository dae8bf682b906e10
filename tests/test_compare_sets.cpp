// compare A1 ... -- B1 ... as a user runs it (cli/command_compare.cpp): one
// image a side is the pair form, byte for byte; sets of a chain method get
// a verdict with the set block's lines; too few runs, a seed twice, a
// misplaced -- and a run of another size are refused, each naming what is
// wrong; --diff writes the difference of the two mean images.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "image/exr_io.h"

namespace ps {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;

// The value of "name: value" in compare's output ("" when absent).
std::string field(const std::string& output, const std::string& name) {
  const size_t at = output.find("\n" + name + ": ");
  if (at == std::string::npos) return "";
  const size_t start = at + name.size() + 3;
  return output.substr(start, output.find('\n', start) - start);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Tiny runs of Cornell: DIR/TAG<seed>.exr for seeds first..first+k-1.
std::string render_runs(const std::string& dir, const std::string& tag, const std::string& flags, int first, int k) {
  std::string files;
  for (int s = first; s < first + k; ++s) {
    const std::string out = dir + "/" + tag + std::to_string(s) + ".exr";
    const CliResult r = run_cli("render " + source_path("scenes/cornell.gltf") + " " + flags + " --seed " +
                                std::to_string(s) + " --quiet --out " + out);
    EXPECT_EQ(r.status, 0) << r.output;
    files += " " + out;
  }
  return files;
}

const char* const kOurs = "--method ours --width 8 --height 8 --iterations 2 --photons 500";

TEST(CompareSets, OneImageASideIsThePairFormByteForByte) {
  const std::string dir = scratch_dir("compare-sets-pair");
  const std::string ups = render_runs(dir, "ups", "--method ups --width 24 --height 24 --iterations 2 --photons 500", 1, 2);
  const std::string pt = render_runs(dir, "pt", "--method pt --spp 16 --width 8 --height 8", 1, 2);
  const std::string ours = render_runs(dir, "ours", kOurs, 1, 2);
  for (const std::string& pair : {ups, pt, ours}) {
    const std::string a = pair.substr(1, pair.find(' ', 1) - 1), b = pair.substr(pair.find(' ', 1) + 1);
    const CliResult plain = run_cli("compare " + a + " " + b), split = run_cli("compare " + a + " -- " + b);
    EXPECT_EQ(plain.status, 0) << plain.output;
    EXPECT_EQ(split.status, 0);
    EXPECT_EQ(split.output, plain.output);
    EXPECT_FALSE(field(plain.output, "consistent").empty()) << plain.output;
  }
}

TEST(CompareSets, SetsOfAChainMethodGetAVerdict) {
  const std::string dir = scratch_dir("compare-sets-ours");
  const std::string a = render_runs(dir, "ours", kOurs, 1, 5), b = render_runs(dir, "ours", kOurs, 6, 5);
  const CliResult r = run_cli("compare" + a + " --" + b + " --diff " + dir + "/diff.exr");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(field(r.output, "noise").rfind("sets: 5 runs of ours against 5 of ours (camera 0, iterations_run 2, ", 0),
            0u)
      << r.output;
  EXPECT_TRUE(contains(field(r.output, "noise"), "one procedure on both sides")) << r.output;
  EXPECT_EQ(field(r.output, "runs"), "5 against 5");
  EXPECT_TRUE(contains(field(r.output, "entries"), "the whole image and 4x4 regions, each channel")) << r.output;
  EXPECT_EQ(field(r.output, "label_splits"), "252 (all)");
  for (const char* name : {"mean_a", "mean_b", "mean_shift", "z_max", "z_max_at", "p_value", "test"})
    EXPECT_FALSE(field(r.output, name).empty()) << name << "\n" << r.output;
  EXPECT_EQ(field(r.output, "false_alarm_rate"), "0.01");
  const std::string verdict = field(r.output, "consistent");
  EXPECT_TRUE(verdict == "yes" || verdict == "no") << r.output;
  // The metrics and --diff are of B's mean image against A's.
  std::vector<Image> runs;
  for (int s = 1; s <= 10; ++s) runs.push_back(read_exr(dir + "/ours" + std::to_string(s) + ".exr"));
  double mean_a = 0, mean_b = 0;
  for (int s = 0; s < 5; ++s) {
    mean_a += runs[size_t(s)].pixel(3, 5)[1] / 5.0;
    mean_b += runs[size_t(s) + 5].pixel(3, 5)[1] / 5.0;
  }
  const Image diff = read_exr(dir + "/diff.exr");
  EXPECT_NEAR(diff.pixel(3, 5)[1], std::abs(float(mean_b) - float(mean_a)), 1e-6 + 1e-6 * std::abs(mean_a));
}

TEST(CompareSets, TooFewRunsOrASeedTwiceGetNoVerdict) {
  const std::string dir = scratch_dir("compare-sets-refused");
  const std::string a = render_runs(dir, "ours", kOurs, 1, 5), b = render_runs(dir, "ours", kOurs, 6, 5);
  CliResult r = run_cli("compare" + render_runs(dir, "ours", kOurs, 11, 3) + " --" + render_runs(dir, "ours", kOurs, 14, 3));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(field(r.output, "consistent"), "none") << r.output;
  EXPECT_TRUE(contains(field(r.output, "reason"), "3 runs on each side: the permutation test needs at least 5"))
      << r.output;
  // The first file of A again at the end of B: its seed twice.
  r = run_cli("compare" + a + " --" + b.substr(b.find(' ', 1)) + " " + dir + "/ours1.exr");
  EXPECT_EQ(field(r.output, "consistent"), "none") << r.output;
  EXPECT_TRUE(contains(field(r.output, "reason"), dir + "/ours1.exr and " + dir + "/ours1.exr both used seed 1"))
      << r.output;
  // Another method's runs on one side of ours: two procedures, still a verdict.
  const std::string rapt = render_runs(dir, "rapt", "--method rapt --width 8 --height 8 --iterations 2 --photons 500", 21, 5);
  r = run_cli("compare" + a + " --" + rapt);
  EXPECT_TRUE(contains(field(r.output, "noise"), "two procedures (method ours against rapt)")) << r.output;
  EXPECT_FALSE(field(r.output, "p_value").empty()) << r.output;
}

TEST(CompareSets, AMisplacedSeparatorOrAnotherSizeIsAnError) {
  const std::string dir = scratch_dir("compare-sets-errors");
  const std::string a = render_runs(dir, "ours", kOurs, 1, 5), b = render_runs(dir, "ours", kOurs, 6, 5);
  for (const std::string& words : {a + " --", " --" + b, a + " --" + b + " --" + b, a}) {
    const CliResult r = run_cli("compare" + words);
    EXPECT_EQ(r.status, 2) << words << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "usage: photonshoot compare")) << r.output;
  }
  const std::string wide = render_runs(dir, "wide", "--method ours --width 9 --height 8 --iterations 2 --photons 500", 20, 1);
  const CliResult r = run_cli("compare" + a + " --" + b + wide);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "image sizes differ: " + dir + "/ours1.exr is 8x8, " + dir + "/wide20.exr is 9x8"))
      << r.output;
}

}  // namespace
}  // namespace ps
