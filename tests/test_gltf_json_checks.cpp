// What the reader checks in a glTF file's own JSON before tinygltf reads it
// (scene/gltf_load.h, scene/gltf_json_checks.h): the nesting depth, in a
// .gltf and in a .glb's JSON chunk; values tinygltf would drop or clamp;
// a camera's yfov as the float it becomes; and messages of one bounded line
// whatever the file quotes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.h"
#include "gltf_test_files.h"
#include "scene/gltf_load.h"
#include "scene/gltf_reader.h"
#include "util/error.h"
#include "util/one_line.h"

namespace ps {
namespace {

using testing::make_glb;
using testing::replaced;
using testing::scratch_dir;
using testing::triangle_gltf;
using testing::write_file_bytes;

// The InputError read_gltf throws for `bytes` written to `name`, or "" when
// it reads the file.
std::string read_error(const std::string& dir, const std::string& name, const std::string& bytes) {
  std::string path = dir + "/" + name;
  write_file_bytes(path, bytes);
  try {
    read_gltf(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The triangle file with asset.extras nesting `levels` arrays: the whole
// text is then nested levels + 2 deep (root object, asset object).
std::string with_nested_extras(int levels) {
  std::string arrays = std::string(size_t(levels), '[') + std::string(size_t(levels), ']');
  return replaced(triangle_gltf(), "\"asset\":{", "\"asset\":{\"extras\":" + arrays + ",");
}

TEST(GltfJsonDepth, TwentyThousandNestedArraysAreRefusedNotACrash) {
  std::string dir = scratch_dir("gltf-depth");
  std::string text = with_nested_extras(20000);
  for (std::string name : {"deep.gltf", "deep.glb"}) {
    std::string message = read_error(dir, name, name == "deep.glb" ? make_glb(text, "") : text);
    EXPECT_NE(message.find(name + ": JSON parse error: arrays and objects nested deeper than 64 levels at line 2"),
              std::string::npos)
        << message;
  }
}

TEST(GltfJsonDepth, SixtyFourLevelsAreReadSixtyFiveAreNot) {
  static_assert(kMaxJsonDepth == 64, "the boundary below is written for 64");
  std::string dir = scratch_dir("gltf-depth-boundary");
  for (bool binary : {false, true}) {
    std::string name = binary ? "t.glb" : "t.gltf";
    auto bytes = [&](int levels) { return binary ? make_glb(with_nested_extras(levels), "") : with_nested_extras(levels); };
    EXPECT_EQ(read_error(dir, name, bytes(62)), "") << name;
    EXPECT_NE(read_error(dir, name, bytes(63)).find("nested deeper than 64 levels"), std::string::npos) << name;
  }
}

struct WrongValue {
  const char* from;     // a part of triangle_gltf()
  const char* to;       // what replaces it
  const char* message;  // a part of what read_gltf must say
};

void PrintTo(const WrongValue& w, std::ostream* os) { *os << w.to; }

class GltfWrongValue : public ::testing::TestWithParam<WrongValue> {};

// Each of these reads without a word before the check (tinygltf keeps the
// default: offset 0, no mesh, no material, an index wrapped to 1, ...).
TEST_P(GltfWrongValue, IsRefusedNamingItsObject) {
  const WrongValue& w = GetParam();
  // ctest runs the cases in parallel: one directory each.
  std::string case_name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::string dir = scratch_dir("gltf-wrong-value-" + case_name.substr(case_name.find('/') + 1));
  std::string message = read_error(dir, "t.gltf", replaced(triangle_gltf(), w.from, w.to));
  EXPECT_NE(message.find(std::string("t.gltf: ") + w.message), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Values, GltfWrongValue,
    ::testing::Values(
        WrongValue{"\"byteOffset\":0}]", "\"byteOffset\":4.0}]", "accessor 0's byteOffset (4.0) must be a non-negative integer"},
        WrongValue{"\"byteOffset\":0}]", "\"byteOffset\":\"4\"}]",
                   "accessor 0's byteOffset (a string) must be a non-negative integer"},
        WrongValue{"{\"mesh\":0}", "{\"mesh\":\"0\"}", "node 0's mesh (a string) must be an integer from 0 to 2147483647"},
        WrongValue{"{\"mesh\":0}", "{\"mesh\":4294967296}", "node 0's mesh (4294967296) must be an integer from 0"},
        WrongValue{"\"material\":0", "\"material\":-1", "mesh 0 primitive 0's material (-1) must be an integer from 0"},
        WrongValue{"\"POSITION\":0", "\"POSITION\":null", "mesh 0 primitive 0's attributes.POSITION (null) must be"},
        WrongValue{"\"nodes\":[0,1]", "\"nodes\":[0,1.5]", "scene 0's nodes[1] (1.5) must be an integer from 0"},
        WrongValue{"\"translation\":[0.25,0.25,2]", "\"translation\":[0.25,\"0.25\",2]",
                   "node 1's translation[1] (a string) must be a number"},
        WrongValue{"\"emissiveFactor\":[1,1,1]", "\"emissiveFactor\":\"white\"",
                   "material 0's emissiveFactor (a string) must be an array of numbers"},
        WrongValue{"\"metallicFactor\":0", "\"metallicFactor\":false",
                   "material 0's pbrMetallicRoughness.metallicFactor (false) must be a number"},
        WrongValue{"\"yfov\":0.8", "\"yfov\":[0.8]", "camera 0's perspective.yfov (an array) must be a number"},
        WrongValue{"\"scene\":0,", "\"scene\":0,\"extensionsRequired\":\"KHR_texture_transform\",",
                   "the file's extensionsRequired (a string) must be an array of strings"},
        WrongValue{"\"materials\":[{", "\"materials\":[{\"extensions\":[],",
                   "material 0's extensions (an array) must be an object"},
        WrongValue{"\"scene\":0,", "\"scene\":0,\"extensions\":{\"KHR_lights_punctual\":true},",
                   "the file's extensions.KHR_lights_punctual (true) must be an object"},
        WrongValue{"\"yfov\":0.8", "\"yfov\":1e400", "camera 0's perspective.yfov (1e400) must be a number within"},
        WrongValue{"\"scenes\":[{\"nodes\":[0,1]}]", "\"scenes\":{\"nodes\":[0,1]}",
                   "the file's scenes (an object) must be an array of objects"},
        // glTF's MUST rules tinygltf does not enforce (issue 26, defect 20).
        // Duplicate names: these checks and tinygltf could read different
        // values ("count": 6, "count": 3 gave 2 triangles).
        WrongValue{"\"count\":3,", "\"count\":6,\"count\":3,",
                   "accessor 0 has the member \"count\" twice; glTF requires the names in an object to be unique"},
        WrongValue{"\"scene\":0,", "\"scene\":0,\"scene\":0,", "the file has the member \"scene\" twice"},
        WrongValue{"\"asset\":{", "\"asset\":{\"extras\":{\"a\":1,\"b\":[],\"a\":2},",
                   "the file's asset.extras has the member \"a\" twice"},
        // A node has a matrix or TRS properties, not both (section 3.5.3).
        WrongValue{"\"translation\":[0.25,0.25,2]",
                   "\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,0.25,0.25,2,1],\"translation\":[0.25,0.25,2]",
                   "node 1 has both a matrix and a translation; glTF allows one or the other"},
        WrongValue{"{\"mesh\":0}", "{\"mesh\":0,\"scale\":[1,1,1],\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]}",
                   "node 0 has both a matrix and a scale"},
        // A skin that does not exist (tinygltf keeps the dangling index).
        WrongValue{"{\"mesh\":0}", "{\"mesh\":0,\"skin\":3}",
                   "node 0 refers to skin 3, which does not exist (the file has 0 skins)"},
        WrongValue{"{\"mesh\":0}", "{\"mesh\":0,\"skin\":\"0\"}",
                   "node 0's skin (a string) must be an integer from 0 to 2147483647"}),
    [](const ::testing::TestParamInfo<WrongValue>& info) { return "case" + std::to_string(info.index); });

TEST(GltfJsonChecks, ExtrasAreApplicationDataAndNotChecked) {
  std::string dir = scratch_dir("gltf-extras");
  std::string text = replaced(triangle_gltf(), "\"materials\":[{",
                              "\"materials\":[{\"extras\":{\"extensions\":5,\"byteOffset\":-1},");
  EXPECT_EQ(read_error(dir, "t.gltf", text), "");
}

TEST(GltfJsonChecks, TheSceneAsGlbReadsAsTheGltfDoes) {
  std::string dir = scratch_dir("gltf-glb");
  write_file_bytes(dir + "/t.gltf", triangle_gltf());
  write_file_bytes(dir + "/t.glb", testing::glb_from_gltf(triangle_gltf()));
  Scene a = read_gltf(dir + "/t.gltf"), b = read_gltf(dir + "/t.glb");
  ASSERT_EQ(a.triangles.size(), 1u);
  ASSERT_EQ(b.triangles.size(), 1u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.triangles[0].p[size_t(k)], b.triangles[0].p[size_t(k)]);
  EXPECT_NO_THROW(check_renderable(b, 0));
}

// Cameras as float sees them --------------------------------------------------

// yfov is checked as the float the camera uses (issue 26, defect 19):
// 3.14159263 lies below pi as a double but rounds to the float above pi,
// whose half has a negative tangent (the image came out upside down); 1e-46
// rounds to 0 (accepted, a camera seeing one point). Both are refused; the
// largest float below pi is read, and its camera looks the right way up.
TEST(GltfCamera, YfovIsCheckedAsTheFloatTheCameraUses) {
  std::string dir = scratch_dir("gltf-yfov-float");
  for (std::string yfov : {"3.14159263", "3.14159265", "1e-46", "1e-50"}) {
    std::string message = read_error(dir, "t.gltf", replaced(triangle_gltf(), "\"yfov\":0.8", "\"yfov\":" + yfov));
    EXPECT_NE(message.find("t.gltf: camera 0 has yfov " + yfov + ", which the renderer's float makes "),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("; it must lie in (0, pi)"), std::string::npos) << message;
  }
  write_file_bytes(dir + "/wide.gltf", replaced(triangle_gltf(), "\"yfov\":0.8", "\"yfov\":3.1415925"));
  Scene scene = read_gltf(dir + "/wide.gltf");
  ASSERT_EQ(scene.cameras.size(), 1u);
  CameraRaster raster = camera_raster(scene.cameras[0], 8, 8);
  EXPECT_GT(raster.tan_half, 0);
  EXPECT_GT(dot(camera_ray(raster, 4, 0).d, scene.cameras[0].up), 0) << "the top row must look up";
}

// Messages --------------------------------------------------------------------

// What follows "<path>: " is one line of at most kMaxMessageChars plus "...".
void expect_one_bounded_line(const std::string& message, const std::string& path) {
  ASSERT_EQ(message.rfind(path + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_LE(message.size() - path.size() - 2, kMaxMessageChars + 3) << message;
}

TEST(GltfMessages, AWrongByteLengthOfAMegabyteDataUriIsOneShortLine) {
  std::string dir = scratch_dir("gltf-long-uri");
  std::string base64(1400000, 'A');  // 1,050,000 zero bytes
  std::string text = replaced(triangle_gltf(), "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA", base64);
  std::string message = read_error(dir, "t.gltf", text);
  expect_one_bounded_line(message, dir + "/t.gltf");
  EXPECT_NE(message.find("buffer 0's byteLength 36 differs from the 1050000 bytes of its data URI"), std::string::npos)
      << message;
}

// The uri is quoted shortened, so the problem after it is still seen.
TEST(GltfMessages, AMessageQuotingAHugeUriIsOneShortLineEndingInTheProblem) {
  std::string dir = scratch_dir("gltf-long-missing");
  std::string name(5000, 'x');
  std::string text = replaced(triangle_gltf(), "\"data:application/octet-stream;base64,", "\"" + name + ".bin#");
  std::string message = read_error(dir, "t.gltf", text);
  expect_one_bounded_line(message, dir + "/t.gltf");
  EXPECT_NE(message.find("buffer 0's file " + name.substr(0, 60) + "...: cannot open file: File name too long"),
            std::string::npos)
      << message;
}

TEST(GltfMessages, ANameHoldingNewlinesStaysOnOneLine) {
  std::string dir = scratch_dir("gltf-newline-name");
  std::string long_name = "line one\\nline two\\r\\n" + std::string(3000, 'n');
  std::string bad = replaced(replaced(triangle_gltf(), "\"name\":\"lamp\"", "\"name\":\"" + long_name + "\""),
                             "\"emissiveFactor\":[1,1,1]", "\"emissiveFactor\":[-1,1,1]");
  std::string message = read_error(dir, "t.gltf", bad);
  expect_one_bounded_line(message, dir + "/t.gltf");
  EXPECT_NE(message.find("material 0 \"line one line two"), std::string::npos) << message;

  // A warning quoting the name (a rough metal) is one line too.
  std::string warned = replaced(replaced(triangle_gltf(), "\"name\":\"lamp\"", "\"name\":\"" + long_name + "\""),
                                "\"metallicFactor\":0", "\"metallicFactor\":1");
  write_file_bytes(dir + "/w.gltf", warned);
  Scene scene = read_gltf(dir + "/w.gltf");
  ASSERT_FALSE(scene.warnings.empty());
  for (const std::string& w : scene.warnings) {
    EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    EXPECT_LE(w.size(), kMaxMessageChars + 3) << w;
  }
}

TEST(GltfMessages, OneLineCutsLongTextAndNeverInsideAUtf8Character) {
  EXPECT_EQ(one_line("a\nb\tc\r\n"), "a b c");
  EXPECT_EQ(one_line(std::string(300, 'z'), 10), "zzzzzzzzzz...");
  // "e" then 3 x U+00E9 (2 bytes each): a cut at byte 4 would split the second.
  EXPECT_EQ(one_line("e\xc3\xa9\xc3\xa9\xc3\xa9", 4), "e\xc3\xa9...");
}

// A buffer file that is a directory --------------------------------------------

TEST(GltfInputs, ABufferUriNamingADirectoryIsRefused) {
  std::string dir = scratch_dir("gltf-buffer-dir");
  std::filesystem::create_directory(dir + "/data.bin");
  std::string text = replaced(triangle_gltf(),
                              "\"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"",
                              "\"data.bin\"");
  std::string message = read_error(dir, "t.gltf", text);
  EXPECT_NE(message.find("buffer 0's file data.bin: is a directory, not a regular file"), std::string::npos) << message;
}

}  // namespace
}  // namespace ps
