// render --dump DIR --dump-every K: the stage outputs after every K-th
// iteration in DIR/iter-NNNN (notes/formats.md, "SPPM dumps"), what the
// golden runs hash (tests/golden/).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cli_runner.h"
#include "image/exr_io.h"

namespace ps {
namespace {

using testing::read_file_bytes;
using testing::run_cli;
using testing::scratch_dir;
namespace fs = std::filesystem;

std::string ups_run(const std::string& dir, int iterations) {
  return "render " + testing::source_path("scenes/cornell.gltf") +
         " --method ups --width 16 --height 12 --seed 3 --photons 300 --alpha 0.7 --quiet --iterations " +
         std::to_string(iterations) + " --out " + dir + "/image.exr --dump " + dir + "/dump";
}

// Iteration 1's dump of a two-iteration run is what a one-iteration run
// dumps at its end; iteration 2's is the run's final dump; the radii shrink
// between them by Eq. (13)'s factor sqrt((2 + alpha) / 3).
TEST(IterationDumps, EachIterationsDumpIsTheStateAfterThatIteration) {
  const std::string one = scratch_dir("dump-every-one"), two = scratch_dir("dump-every-two");
  ASSERT_EQ(run_cli(ups_run(one, 1)).status, 0);
  const testing::CliResult r = run_cli(ups_run(two, 2) + " --dump-every 1");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* file : {"hit_points.csv", "radius.exr", "photon_count.exr", "flux.exr"}) {
    SCOPED_TRACE(file);
    const std::string f = std::string("/") + file;
    if (std::string(file).find(".csv") != std::string::npos) {
      EXPECT_EQ(read_file_bytes(two + "/dump/iter-0001" + f), read_file_bytes(one + "/dump" + f));
      EXPECT_EQ(read_file_bytes(two + "/dump/iter-0002" + f), read_file_bytes(two + "/dump" + f));
    } else {
      EXPECT_EQ(read_exr(two + "/dump/iter-0001" + f).rgb, read_exr(one + "/dump" + f).rgb);
      EXPECT_EQ(read_exr(two + "/dump/iter-0002" + f).rgb, read_exr(two + "/dump" + f).rgb);
    }
  }
  const Image r1 = read_exr(two + "/dump/iter-0001/radius.exr"), r2 = read_exr(two + "/dump/iter-0002/radius.exr");
  ASSERT_GT(r1.rgb[0], 0.0f);
  EXPECT_NEAR(r2.rgb[0] / r1.rgb[0], std::sqrt(2.7 / 3.0), 1e-6);
  EXPECT_FALSE(fs::exists(two + "/dump/iter-0003"));
}

TEST(IterationDumps, EveryKthIterationOnly) {
  const std::string dir = scratch_dir("dump-every-k");
  const testing::CliResult r = run_cli(ups_run(dir, 5) + " --dump-every 2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/dump/iter-0001"));
  EXPECT_TRUE(fs::exists(dir + "/dump/iter-0002/radius.exr"));
  EXPECT_FALSE(fs::exists(dir + "/dump/iter-0003"));
  EXPECT_TRUE(fs::exists(dir + "/dump/iter-0004/hit_points.csv"));
  EXPECT_FALSE(fs::exists(dir + "/dump/iter-0005"));
  EXPECT_TRUE(fs::exists(dir + "/dump/radius.exr"));  // the last iteration's, as without --dump-every
}

TEST(IterationDumps, DumpEveryWithoutDumpIsRefusedBeforeAnyWork) {
  const std::string dir = scratch_dir("dump-every-alone");
  const testing::CliResult r = run_cli("render " + testing::source_path("scenes/cornell.gltf") +
                                       " --method ups --width 8 --height 8 --iterations 1 --dump-every 1 --out " + dir +
                                       "/image.exr");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--dump-every 1 needs --dump DIR"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/image.exr"));
  // pt does not read it at all.
  EXPECT_EQ(run_cli("render " + testing::source_path("scenes/cornell.gltf") + " --method pt --dump-every 1 --out " +
                    dir + "/pt.exr")
                .status,
            2);
}

}  // namespace
}  // namespace ps
