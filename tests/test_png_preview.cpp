// The PNG preview: exposure, the sRGB curve and 8-bit rounding give known
// bytes, and the file decodes back to them.
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <unistd.h>

#include "image/png_preview.h"
#include "util/error.h"

namespace ps {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("photonshoot_png_" + std::to_string(getpid()) + "_" + name))
      .string();
}

// Removes its file however the test ends, failed assertions included.
struct TempFile {
  std::string path;
  explicit TempFile(const std::string& name) : path(temp_path(name)) {}
  ~TempFile() { std::filesystem::remove(path); }
};

// Expected bytes worked out by hand from IEC 61966-2-1:
//   0.5:       1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 -> 187.52 -> 188
//   0.18:      1.055 * 0.18^(1/2.4) - 0.055 = 0.461356 -> 117.65 -> 118
//   0.0031308: 12.92 * 0.0031308 = 0.040450 -> 10.31 -> 10
//   0.001:     12.92 * 0.001 = 0.01292 -> 3.29 -> 3
TEST(PngPreview, KnownLinearValuesGiveKnownBytes) {
  EXPECT_EQ(preview_byte(0.5f, 0.0), 188);
  EXPECT_EQ(preview_byte(0.18f, 0.0), 118);
  EXPECT_EQ(preview_byte(0.0031308f, 0.0), 10);
  EXPECT_EQ(preview_byte(0.001f, 0.0), 3);
  EXPECT_EQ(preview_byte(0.0f, 0.0), 0);
  EXPECT_EQ(preview_byte(1.0f, 0.0), 255);
}

TEST(PngPreview, CurvePiecesMeetAtTheBreakPoint) {
  const double below = 0.0031308;
  const double above = std::nextafter(below, 1.0);
  EXPECT_NEAR(srgb_encode(below), 0.04045, 1e-6);
  EXPECT_NEAR(srgb_encode(above), srgb_encode(below), 1e-6);
  // The toe is linear, the upper piece is not.
  EXPECT_DOUBLE_EQ(srgb_encode(0.001), 12.92 * 0.001);
  EXPECT_NEAR(srgb_encode(0.5), 0.735357, 1e-6);
}

TEST(PngPreview, OutOfRangeValuesClamp) {
  EXPECT_EQ(preview_byte(2.0f, 0.0), 255);
  EXPECT_EQ(preview_byte(std::numeric_limits<float>::infinity(), 0.0), 255);
  EXPECT_EQ(preview_byte(-0.5f, 0.0), 0);
  EXPECT_EQ(preview_byte(-std::numeric_limits<float>::infinity(), 0.0), 0);
  EXPECT_EQ(preview_byte(std::numeric_limits<float>::quiet_NaN(), 0.0), 0);
  EXPECT_EQ(preview_byte(std::numeric_limits<float>::quiet_NaN(), 3.0), 0);
}

TEST(PngPreview, ExposureScalesByPowersOfTwo) {
  EXPECT_EQ(preview_byte(0.25f, 1.0), 188);   // 0.25 * 2 = 0.5
  EXPECT_EQ(preview_byte(1.0f, -1.0), 188);   // 1 / 2 = 0.5
  EXPECT_EQ(preview_byte(0.125f, 2.0), 188);  // 0.125 * 4 = 0.5
  EXPECT_EQ(preview_byte(0.6f, 1.0), 255);    // 1.2 clamps
  EXPECT_EQ(preview_byte(0.25f, 0.0), 137);   // 1.055 * 0.25^(1/2.4) - 0.055 = 0.537098 -> 136.96
}

TEST(PngPreview, FileDecodesToTheSameBytes) {
  // 3x2, each value distinct, so rows, columns and channels cannot be mixed up.
  Image image(3, 2);
  const float linear[] = {0.0f, 0.001f, 0.18f, 0.5f,  1.0f,   2.0f, 0.25f, 0.0031308f, -1.0f,
                          0.05f, 0.75f, 0.9f,  0.01f, 0.3f, 0.6f, 0.02f, 0.1f,       0.4f};
  for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = linear[i];

  const TempFile temp("decode.png");
  const std::string& path = temp.path;
  write_png_preview(path, image, 0.0);
  int width = 0, height = 0, channels = 0;
  unsigned char* decoded = stbi_load(path.c_str(), &width, &height, &channels, 3);
  ASSERT_NE(decoded, nullptr) << stbi_failure_reason();
  EXPECT_EQ(width, 3);
  EXPECT_EQ(height, 2);
  EXPECT_EQ(channels, 3);
  for (size_t i = 0; i < image.rgb.size(); ++i)
    EXPECT_EQ(decoded[i], preview_byte(linear[i], 0.0)) << "value " << i;
  // Hand-worked bytes: (0, 0) blue, (1, 0) red, (2, 0) blue, then (0, 1) red,
  // whose 0.05 gives 1.055 * 0.05^(1/2.4) - 0.055 = 0.247800 -> 63.19 -> 63.
  EXPECT_EQ(decoded[2], 118);
  EXPECT_EQ(decoded[3], 188);
  EXPECT_EQ(decoded[8], 0);
  EXPECT_EQ(decoded[9], 63);
  stbi_image_free(decoded);
}

TEST(PngPreview, PreviewPathReplacesTrailingExr) {
  EXPECT_EQ(preview_path_for("out/cornell.exr"), "out/cornell.png");
  EXPECT_EQ(preview_path_for("OUT/CORNELL.EXR"), "OUT/CORNELL.png");
  EXPECT_EQ(preview_path_for("render"), "render.png");
  EXPECT_EQ(preview_path_for("x.exr.bak"), "x.exr.bak.png");
  EXPECT_EQ(preview_path_for("out.exr/render"), "out.exr/render.png");
  EXPECT_EQ(preview_path_for(".exr"), ".png");
  EXPECT_EQ(preview_path_for("xr"), "xr.png");
}

TEST(PngPreview, FailuresAreRunErrorsNamingTheFile) {
  // A missing directory is made (util/atomic_file.h); one below a device cannot be.
  const std::string path = "/dev/null/preview.png";
  try {
    write_png_preview(path, Image(2, 2), 0.0);
    FAIL() << "wrote below a device";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
  EXPECT_THROW(write_png_preview(temp_path("empty.png"), Image(), 0.0), RunError);
  Image short_buffer(2, 2);
  short_buffer.rgb.pop_back();
  EXPECT_THROW(write_png_preview(temp_path("short.png"), short_buffer, 0.0), RunError);
  EXPECT_THROW(write_png_preview(temp_path("nan.png"), Image(2, 2),
                                 std::numeric_limits<double>::quiet_NaN()),
               RunError);
}

}  // namespace
}  // namespace ps
