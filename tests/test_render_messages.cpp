// What render says when a run cannot go on (README, "Exit status"): one
// line, naming the option or file at fault and the value as given, found
// as early as it can be; and no render ever writes a non-finite pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "image/exr_io.h"
#include "image/image.h"
#include "util/json_writer.h"
#include "util/one_line.h"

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

// Defect 21 of issue 26: messages were cut at 400 characters, so behind a
// long path the problem itself was never printed. The path is shortened in
// its middle (its start and its file name kept), the problem never.
TEST(RenderMessages, ALongPathIsShortenedAndTheProblemStillPrinted) {
  const std::string dir = scratch_dir("msg-long-path");
  std::string deep = dir;
  for (int i = 0; i < 30; ++i) deep += "/" + std::string(60, 'd');
  const std::string scene = source_path("scenes/cornell.gltf");
  struct Case {
    std::string args, problem;
  };
  const std::vector<Case> cases = {
      {"render " + scene + " --out " + deep + "/o.png", "o.png: --out must name an .exr file"},
      {"render " + scene + " --out " + deep + "/o.exr --stats " + deep + "/o.exr", "o.exr: --stats is also --out"},
      {"render " + deep + "/absent.gltf --out " + dir + "/o.exr", "absent.gltf: cannot open file: No such file or directory"},
  };
  for (const Case& c : cases) {
    CliResult r = run_cli(c.args);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << r.output;
    EXPECT_NE(r.output.find(c.problem), std::string::npos) << r.output;
    EXPECT_LE(r.output.size(), 400u) << r.output;
  }
}

// A word longer than kMaxWordChars keeps its start and its end (a path's
// file name), never splitting a UTF-8 character; short words and the
// spaces between words stay as they are.
TEST(OneLine, ALongWordKeepsItsStartAndItsEnd) {
  const std::string path = "/" + std::string(100, 'a') + "/" + std::string(300, 'b') + "/name.exr:";
  const std::string line = one_line(path + " cannot write:  File too large", 400);
  EXPECT_EQ(line, path.substr(0, kWordHeadChars) + "..." + path.substr(path.size() - (kMaxWordChars - kWordHeadChars - 3)) +
                      " cannot write:  File too large");
  std::string accents;
  for (int i = 0; i < 200; ++i) accents += "\xc3\xa9";  // U+00E9, 2 bytes
  const std::string cut = one_line(accents);
  EXPECT_EQ(cut, accents.substr(0, kWordHeadChars) + "..." + accents.substr(accents.size() - 116));
  EXPECT_EQ(one_line("a b\tc"), "a b c");
}

// Whether `text` is UTF-8 (RFC 3629: no overlong form, no surrogate, at
// most U+10FFFF), as JSON must be (RFC 8259, section 8.1).
bool is_utf8(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = (unsigned char)text[i];
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (n == 0 || i + n > text.size()) return false;
    uint32_t cp = n == 1 ? c : c & (0x7f >> n);
    for (size_t k = 1; k < n; ++k) {
      const unsigned char t = (unsigned char)text[i + k];
      if ((t & 0xc0) != 0x80) return false;
      cp = cp << 6 | (t & 0x3f);
    }
    const uint32_t least[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < least[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += n;
  }
  return true;
}

// The JSON writer's strings (keys and values): escapes, UTF-8 kept, and
// every byte that starts no UTF-8 character (a lone continuation, an
// overlong form, a surrogate, beyond U+10FFFF, a cut sequence) as U+FFFD.
TEST(JsonObject, StringsAreEscapedAndAlwaysUtf8) {
  EXPECT_EQ(JsonObject::quote("a\"b\\c\n\t\x01"), "\"a\\\"b\\\\c\\n\\t\\u0001\"");
  EXPECT_EQ(JsonObject::quote("\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), "\"\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"");
  EXPECT_EQ(JsonObject::quote("\xff"), "\"\\ufffd\"");
  EXPECT_EQ(JsonObject::quote("\x80x"), "\"\\ufffdx\"");
  EXPECT_EQ(JsonObject::quote("\xc0\xaf"), "\"\\ufffd\\ufffd\"");              // overlong '/'
  EXPECT_EQ(JsonObject::quote("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");    // U+D800
  EXPECT_EQ(JsonObject::quote("\xf4\x90\x80\x80"), "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // U+110000
  EXPECT_EQ(JsonObject::quote("\xe2\x82"), "\"\\ufffd\\ufffd\"");             // cut short
  JsonObject o;
  o.add("k\xfe", "v\xfe").add("n", 1);
  EXPECT_EQ(o.str(), "{\n  \"k\\ufffd\": \"v\\ufffd\",\n  \"n\": 1\n}");
  EXPECT_TRUE(is_utf8(o.str()));
}

// Defect 15: --stats copied a scene path that is not UTF-8 byte for byte,
// and the JSON was invalid. Each byte that is not UTF-8 is U+FFFD.
TEST(RenderMessages, StatisticsOfAPathThatIsNotUtf8AreValidJson) {
  const std::string dir = scratch_dir("msg-not-utf8") + "/sc\xff\xe9ne";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(source_path("scenes/cornell.gltf"), dir + "/c\xc3\xa9.gltf");
  CliResult r = run_cli("render '" + dir + "/c\xc3\xa9.gltf' --method eyelight --width 8 --height 8 --out '" + dir +
                        "/o.exr' --stats '" + dir + "/s.json'");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string stats = read_file_bytes(dir + "/s.json");
  EXPECT_TRUE(is_utf8(stats)) << stats;
  EXPECT_NE(stats.find("/sc\\ufffd\\ufffdne/c\xc3\xa9.gltf\""), std::string::npos) << stats;
  EXPECT_NE(stats.find("/sc\\ufffd\\ufffdne/o.exr\""), std::string::npos) << stats;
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
// (a single-sided lamp facing a floor 0.55 m away), none, even at 2x2,
// where R_0 = 0.83 m reaches past the floor (farther than the lamp is
// wide: seen around the lamp, no leak); pt never.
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
  CliResult tiny = run_cli("render " + source_path("scenes/cornell.gltf") +
                           " --method ups --iterations 2 --photons 200 --width 2 --height 2 --quiet" + out);
  EXPECT_EQ(tiny.status, 0) << tiny.output;
  EXPECT_EQ(tiny.output.find("warning"), std::string::npos) << tiny.output;
}

}  // namespace
}  // namespace ps
