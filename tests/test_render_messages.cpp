// What render says when a run cannot go on (README, "Exit status"): one
// line, naming the option or file at fault and the value as given, found
// as early as it can be; and no render ever writes a non-finite pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "cli_runner.h"
#include "image/exr_io.h"
#include "image/image.h"

namespace ps {
namespace {

using testing::CliResult;
using testing::count_lines;
using testing::read_file_bytes;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;

const std::string kSppm16 = " --width 16 --height 16 --quiet";

TEST(RenderMessages, ATooSmallVisibilityRadiusIsNamedAsGivenAndNotBlamedOnTheScene) {
  const std::string dir = scratch_dir("msg-rvis");
  const std::string scene = source_path("scenes/cornell.gltf");
  CliResult r = run_cli("render " + scene + " --method ups --iterations 1 --photons 100 --visibility-radius 0.001" + kSppm16 +
                        " --out " + dir + "/o.exr");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("photonshoot render: --visibility-radius 0.001 is below the initial radius R_0 = ", 0), 0u)
      << r.output;
  EXPECT_EQ(r.output.find(scene), std::string::npos) << r.output;
}

// Found when the reference is read, before any iteration: the photon count
// would make a first iteration last for hours.
TEST(RenderMessages, ANonFiniteReferenceIsRefusedBeforeTheRenderAndNamed) {
  const std::string dir = scratch_dir("msg-reference");
  const std::string scene = source_path("scenes/cornell.gltf");
  Image reference(16, 16);
  reference.pixel(3, 5)[1] = std::numeric_limits<float>::quiet_NaN();
  write_exr(dir + "/ref.exr", reference);
  CliResult r = run_cli("render " + scene + " --method ups --iterations 1 --photons 4294967296" + kSppm16 + " --reference " +
                        dir + "/ref.exr --out " + dir + "/o.exr");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("photonshoot render: " + dir + "/ref.exr: --reference pixel (3, 5) is (0, nan, 0)", 0), 0u)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/o.iter0001.exr"));
}

TEST(RenderMessages, NoPreprocessPassesIsNotReportedAsUpsPassesThatFoundNothing) {
  const std::string dir = scratch_dir("msg-preprocess");
  const std::string scene = source_path("scenes/cornell.gltf");
  CliResult r = run_cli("render " + scene + " --method ours --preprocess-passes 0 --iterations 1 --photons 200" + kSppm16 +
                        " --out " + dir + "/o.exr");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("in the UPS passes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: --preprocess-passes 0: no UPS pass ran"), std::string::npos) << r.output;
}

TEST(NonFinitePixels, TheFirstIsNamedRowMajor) {
  Image image(4, 3);
  EXPECT_EQ(first_non_finite_pixel(image), "");
  image.pixel(2, 1)[2] = std::numeric_limits<float>::infinity();
  image.pixel(1, 2)[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(first_non_finite_pixel(image), "pixel (2, 1) is (0, 0, inf)");
}

// A lamp at the largest float radiance that also reflects light: the
// pixel that sees it overflows float. The run exits 1 naming the pixel
// and the stage, and writes no image.
TEST(NonFinitePixels, ARenderThatOverflowsWritesNothingAndNamesPixelAndStage) {
  const std::string dir = scratch_dir("msg-overflow");
  std::string gltf = read_file_bytes(source_path("scenes/cornell.gltf"));
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = gltf.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    gltf.replace(at, from.size(), to);
  };
  replace("\"emissiveStrength\": 4.25", "\"emissiveStrength\": 3.4028e38");
  replace("\"emissiveFactor\": [\n        1.0,\n        0.7058823529411765,\n        0.23529411764705882\n      ]",
          "\"emissiveFactor\": [1, 1, 1]");
  replace("\"name\": \"lamp\",\n      \"pbrMetallicRoughness\": {\n        \"baseColorFactor\": [\n          0.0,\n          0.0,\n          0.0,",
          "\"name\": \"lamp\",\n      \"pbrMetallicRoughness\": {\n        \"baseColorFactor\": [\n          0.8,\n          0.8,\n          0.8,");
  std::ofstream(dir + "/hot.gltf") << gltf;
  CliResult r = run_cli("render " + dir + "/hot.gltf --method ups --iterations 2 --photons 2000" + kSppm16 + " --out " + dir +
                        "/o.exr");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("hot.gltf: pixel ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("inf"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("after the SPPM radiance estimate"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/o.exr"));
}

// When SPPM will be visibly wrong, the render says so (issue 26, "say when
// SPPM will be visibly wrong"): tests/data/thin_gap.gltf, a double-sided
// lamp 2 cm under its ceiling (the Blender case: 56 % too bright there,
// notes/sppm_bias.md), gets one warning naming the emitter, the gap and
// R_0, for every SPPM method; with --radius below the gap, none; Cornell
// (a single-sided lamp facing a floor 0.55 m away), none; pt never.
TEST(RenderMessages, AnEmitterCloserThanR0ToASurfaceItFacesIsWarnedAbout) {
  const std::string dir = scratch_dir("msg-thin-gap");
  const std::string scene = source_path("tests/data/thin_gap.gltf");
  const std::string out = " --out " + dir + "/o.exr";
  for (const char* method : {"ups", "rapt", "ours --preprocess-passes 1"}) {
    CliResult r = run_cli("render " + scene + " --method " + method + " --iterations 2 --photons 200" + kSppm16 + out);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(scene + ": warning: emitter \"lamp, both sides\" (triangle 1"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(") faces a surface 0.02 m away on its back side, closer than R_0 = "), std::string::npos)
        << r.output;
    EXPECT_EQ(count_lines(r.output), 2) << r.output;  // the warning, "wrote ..."
  }
  CliResult small = run_cli("render " + scene + " --method ups --iterations 2 --photons 200 --radius 0.01" + kSppm16 + out);
  EXPECT_EQ(small.status, 0) << small.output;
  EXPECT_EQ(small.output.find("warning"), std::string::npos) << small.output;
  CliResult big = run_cli("render " + scene + " --method ups --iterations 2 --photons 200 --radius 0.03" + kSppm16 + out);
  EXPECT_NE(big.output.find("R_0 = 0.03 m"), std::string::npos) << big.output;
  for (const std::string& other : {"render " + source_path("scenes/cornell.gltf") + " --method ups --iterations 2 --photons 200",
                                   "render " + scene + " --method pt --spp 1"}) {
    CliResult r = run_cli(other + kSppm16 + out);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace ps
