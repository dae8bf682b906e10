// EXR files: bit-exact round trips, metadata, determinism, and every way a
// file can be unreadable turning into an InputError rather than a crash.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <Imath/half.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "image/exr_io.h"
#include "math/rng.h"
#include "util/error.h"

namespace ps {
namespace {

// A file per test and process: ctest may run the Release and ASan suites at once.
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("photonshoot_exr_" + std::to_string(getpid()) + "_" + name))
      .string();
}

// Removes its file however the test ends, failed assertions included.
struct TempFile {
  std::string path;
  explicit TempFile(const std::string& name) : path(temp_path(name)) {}
  ~TempFile() { std::filesystem::remove(path); }
};

std::vector<char> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

uint32_t bits_of(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

float float_of_bits(uint32_t b) {
  float v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// Non-square so that a transposed or mirrored read cannot pass.
Image awkward_image() {
  Image image(7, 5);
  const float specials[] = {0.0f,   -0.0f,  1e-45f /* smallest subnormal */,
                            1e-40f, 1.17549435e-38f /* FLT_MIN */,
                            3.40282347e38f /* FLT_MAX */,
                            1e30f,  -1e-30f, 1.0f, 0.1f, -7.5f};
  Rng rng(12345);
  for (size_t i = 0; i < image.rgb.size(); ++i) {
    if (i < std::size(specials)) {
      image.rgb[i] = specials[i];
      continue;
    }
    // Random bit patterns cover every exponent; NaN and inf are not image data.
    float v;
    do {
      v = float_of_bits(rng.next_u32());
    } while (!std::isfinite(v));
    image.rgb[i] = v;
  }
  return image;
}

void expect_input_error_starting(const std::string& path, const std::string& start) {
  try {
    read_exr(path);
    FAIL() << "read_exr(" << path << ") did not throw";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(start, 0), 0u) << e.what();
  } catch (const std::exception& e) {
    FAIL() << "wrong exception type: " << e.what();
  }
}

TEST(ExrIo, RoundTripIsBitExact) {
  const TempFile temp("roundtrip.exr");
  const std::string& path = temp.path;
  const Image written = awkward_image();
  write_exr(path, written);
  const Image read = read_exr(path);

  ASSERT_EQ(read.width, 7);
  ASSERT_EQ(read.height, 5);
  ASSERT_EQ(read.rgb.size(), written.rgb.size());
  for (size_t i = 0; i < written.rgb.size(); ++i)
    ASSERT_EQ(bits_of(read.rgb[i]), bits_of(written.rgb[i])) << "value " << i;
}

TEST(ExrIo, FileIsFloatZipScanlines) {
  const TempFile temp("format.exr");
  const std::string& path = temp.path;
  write_exr(path, awkward_image());
  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  EXPECT_EQ(header.compression(), Imf::ZIP_COMPRESSION);
  EXPECT_FALSE(header.hasTileDescription());
  int channels = 0;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
    ++channels;
  }
  EXPECT_EQ(channels, 3);
}

TEST(ExrIo, MetadataRoundTripsSortedByKey) {
  const TempFile temp("metadata.exr");
  const std::string& path = temp.path;
  Image image(2, 2);
  image.metadata = {{"seed", "42"}, {"iterations", "1000"}, {"empty", ""},
                    {"parameters", "alpha=0.7; radius=0.01 (scene units)"}};
  write_exr(path, image);

  const Image read = read_exr(path);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"empty", ""},
      {"iterations", "1000"},
      {"parameters", "alpha=0.7; radius=0.01 (scene units)"},
      {"seed", "42"}};
  EXPECT_EQ(read.metadata, expected);

  // The attributes are really stored under the prefix.
  Imf::InputFile file(path.c_str());
  EXPECT_NE(file.header().findTypedAttribute<Imf::StringAttribute>("photonshoot/seed"), nullptr);
}

TEST(ExrIo, RepeatedWritesAreByteIdentical) {
  const TempFile first_file("first.exr"), second_file("second.exr");
  const std::string &first = first_file.path, &second = second_file.path;
  Image image = awkward_image();
  image.metadata = {{"seed", "7"}, {"time_seconds", "1.5"}};
  write_exr(first, image);
  write_exr(second, image);
  const std::vector<char> a = file_bytes(first), b = file_bytes(second);
  ASSERT_GT(a.size(), 7u * 5u * 3u);  // holds the pixels, not just a header
  EXPECT_TRUE(a == b);
}

TEST(ExrIo, HalfChannelsReadAsFloat) {
  const TempFile temp("half.exr");
  const std::string& path = temp.path;
  {
    Imf::Header header(2, 1);
    for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
    std::vector<half> pixels = {half(0.5f), half(1.0f), half(2.0f),
                                half(-0.25f), half(65504.0f), half(0.0f)};
    Imf::FrameBuffer frame_buffer;
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c)
      frame_buffer.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(&pixels[c]),
                                               3 * sizeof(half), 6 * sizeof(half)));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame_buffer);
    file.writePixels(1);
  }
  const Image read = read_exr(path);
  const std::vector<float> expected = {0.5f, 1.0f, 2.0f, -0.25f, 65504.0f, 0.0f};
  EXPECT_EQ(read.rgb, expected);
}

TEST(ExrIo, OffsetDataWindowIsReadAlone) {
  const TempFile temp("window.exr");
  const std::string& path = temp.path;
  const Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(9, 9));
  const Imath::Box2i data(Imath::V2i(2, 3), Imath::V2i(4, 6));  // 3 wide, 4 high
  std::vector<float> pixels(3 * 3 * 4);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = float(i);
  {
    Imf::Header header(display, data);
    for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    Imf::FrameBuffer frame_buffer;
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c)
      frame_buffer.insert(names[c], Imf::Slice::Make(Imf::FLOAT, &pixels[c], data,
                                                     3 * sizeof(float), 9 * sizeof(float)));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame_buffer);
    file.writePixels(4);
  }
  const Image read = read_exr(path);
  EXPECT_EQ(read.width, 3);
  EXPECT_EQ(read.height, 4);
  EXPECT_EQ(read.rgb, pixels);
}

// A 2 x 2 FLOAT file holding only the named channels, all 0.5, written
// with the OpenEXR API directly (files our writer would never make).
void write_float_channels(const std::string& path, std::initializer_list<const char*> names) {
  Imf::Header header(2, 2);
  for (const char* name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  std::vector<float> values(4, 0.5f);
  Imf::FrameBuffer frame_buffer;
  for (const char* name : names)
    frame_buffer.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data()), sizeof(float),
                                         2 * sizeof(float)));
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame_buffer);
  file.writePixels(2);
}

TEST(ExrIo, MissingColourChannelIsInputError) {
  const TempFile temp("luminance.exr");
  const std::string& path = temp.path;
  write_float_channels(path, {"R", "B", "Y"});
  try {
    read_exr(path);
    ADD_FAILURE() << "a file without G was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": no channel 'G'");
  }
}

TEST(ExrIo, LuminanceOnlyFileIsInputError) {
  const TempFile temp("y_only.exr");
  const std::string& path = temp.path;
  write_float_channels(path, {"Y"});
  try {
    read_exr(path);
    ADD_FAILURE() << "a Y-only file was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": no channel 'R'");
  }
}

// The standard error travels as the layer "sigma", bit for bit; a file
// without it reads with no sigma; a layer missing a channel is refused.
TEST(ExrIo, SigmaLayerRoundTripsBitExact) {
  const TempFile temp("sigma.exr");
  Image image(3, 2);
  image.sigma.assign(image.rgb.size(), 0.0f);
  for (size_t i = 0; i < image.rgb.size(); ++i) {
    image.rgb[i] = 0.25f * float(i);
    image.sigma[i] = float_of_bits(0x3c000001u + uint32_t(i) * 977u);
  }
  write_exr(temp.path, image);
  const Image read = read_exr(temp.path);
  EXPECT_EQ(read.rgb, image.rgb);
  ASSERT_EQ(read.sigma.size(), image.sigma.size());
  for (size_t i = 0; i < image.sigma.size(); ++i) EXPECT_EQ(bits_of(read.sigma[i]), bits_of(image.sigma[i])) << i;
  Imf::InputFile file(temp.path.c_str());
  for (const char* name : {"sigma.R", "sigma.G", "sigma.B"})
    EXPECT_NE(file.header().channels().findChannel(name), nullptr) << name;

  image.sigma.clear();
  write_exr(temp.path, image);
  EXPECT_TRUE(read_exr(temp.path).sigma.empty());

  image.sigma.assign(5, 0.1f);
  EXPECT_THROW(write_exr(temp.path, image), RunError);
}

TEST(ExrIo, SigmaLayerMissingAChannelIsInputError) {
  const TempFile temp("sigma_partial.exr");
  write_float_channels(temp.path, {"R", "G", "B", "sigma.R", "sigma.B"});
  try {
    read_exr(temp.path);
    ADD_FAILURE() << "a sigma layer without sigma.G was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              temp.path + ": layer 'sigma' has no channel 'sigma.G' (it needs sigma.R, sigma.G and sigma.B)");
  }
}

TEST(ExrIo, TruncatedFileIsInputError) {
  const TempFile whole_file("whole.exr");
  const std::string& whole = whole_file.path;
  Image image(64, 64);
  Rng rng(99);
  for (float& v : image.rgb) v = float(rng.uniform());  // incompressible enough to span chunks
  write_exr(whole, image);
  const std::vector<char> bytes = file_bytes(whole);
  ASSERT_GT(bytes.size(), 1000u);

  // Cut inside the header, inside the offset table, and inside the pixels.
  for (size_t keep : {size_t(20), size_t(400), bytes.size() / 2, bytes.size() - 1}) {
    const TempFile temp("truncated_" + std::to_string(keep) + ".exr");
    const std::string& path = temp.path;
    write_bytes(path, std::vector<char>(bytes.begin(), bytes.begin() + std::ptrdiff_t(keep)));
    expect_input_error_starting(path, path + ": cannot read EXR: ");
  }
}

TEST(ExrIo, RandomBytesAreInputError) {
  Rng rng(2024);
  std::vector<char> bytes(4096);
  for (char& b : bytes) b = char(rng.next_u32() & 0xff);
  const TempFile temp("random.exr");
  const std::string& path = temp.path;
  write_bytes(path, bytes);
  expect_input_error_starting(path, path + ": cannot read EXR: ");

  // The magic number and version of a real file, then garbage: the parser
  // gets past the first check.
  const unsigned char magic[8] = {0x76, 0x2f, 0x31, 0x01, 0x02, 0, 0, 0};
  std::memcpy(bytes.data(), magic, sizeof magic);
  write_bytes(path, bytes);
  expect_input_error_starting(path, path + ": cannot read EXR: ");
}

TEST(ExrIo, MissingFileIsInputError) {
  const TempFile temp("does_not_exist.exr");
  const std::string& path = temp.path;
  expect_input_error_starting(path, path + ": cannot open file: No such file or directory");
  try {
    read_exr(path);
  } catch (const InputError& e) {
    // The message names the path once.
    const std::string message = e.what();
    EXPECT_EQ(message.find(path, 1), std::string::npos) << message;
  }
}

TEST(ExrIo, UnwritablePathIsRunError) {
  // A missing directory is made (util/atomic_file.h); one below a device cannot be.
  const std::string path = "/dev/null/image.exr";
  try {
    write_exr(path, Image(2, 2));
    FAIL() << "wrote below a device";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write EXR: ", 0), 0u) << e.what();
  }
}

TEST(ExrIo, UnwritableImagesAreRunErrors) {
  const TempFile temp("bad_image.exr");
  const std::string& path = temp.path;
  EXPECT_THROW(write_exr(path, Image()), RunError);

  Image short_buffer(2, 2);
  short_buffer.rgb.pop_back();
  EXPECT_THROW(write_exr(path, short_buffer), RunError);

  Image twice(2, 2);
  twice.metadata = {{"seed", "1"}, {"seed", "2"}};
  EXPECT_THROW(write_exr(path, twice), RunError);
}

}  // namespace
}  // namespace ps
