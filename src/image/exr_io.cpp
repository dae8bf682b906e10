#include "image/exr_io.h"

#include <algorithm>
#include <exception>
#include <set>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/input_file.h"

namespace ps {

namespace {

const char* const kChannelNames[3] = {"R", "G", "B"};
// The standard error of each value (Image::sigma): the layer "sigma".
const char* const kSigmaChannelNames[3] = {"sigma.R", "sigma.G", "sigma.B"};

// A corrupt header can claim any data window; refusing absurd sizes keeps a
// bad file from becoming a multi-gigabyte allocation (2^28 pixels is 16384^2).
constexpr long long kMaxPixels = 1LL << 28;

// Reading and writing run on the calling thread: the renderer is
// single-threaded, and a thread pool would add nothing to a few megabytes.
constexpr int kExrThreads = 0;

// OpenEXR's messages quote the file name, which ours already start with.
std::string without_quoted_path(std::string message, const std::string& path) {
  const std::string quoted = " \"" + path + "\"";
  for (size_t at; (at = message.find(quoted)) != std::string::npos;) message.erase(at, quoted.size());
  return message;
}

std::string image_size(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

void check_writable(const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    throw std::runtime_error("image is empty (" + image_size(image) + ")");
  const size_t expected = size_t(3) * size_t(image.width) * size_t(image.height);
  if (image.rgb.size() != expected)
    throw std::runtime_error("pixel buffer holds " + std::to_string(image.rgb.size()) +
                             " floats, a " + image_size(image) + " image needs " +
                             std::to_string(expected));
  if (!image.sigma.empty() && image.sigma.size() != expected)
    throw std::runtime_error("sigma buffer holds " + std::to_string(image.sigma.size()) + " floats, a " +
                             image_size(image) + " image needs " + std::to_string(expected));
  std::set<std::string> keys;
  for (const auto& [key, value] : image.metadata)
    if (!keys.insert(key).second)
      throw std::runtime_error("metadata key '" + key + "' appears twice");
}

// OpenEXR's output stream over an AtomicFile: every write is checked. The
// library writes its offset table from OutputFile's destructor and swallows
// errors there; the AtomicFile remembers them and commit() reports them.
// That destructor asks for the position outside its try: tellp() must not
// throw, or a write that failed in writePixels (a file past stdio's 4 KB
// buffer on a full disk) ends the program in std::terminate. Its failure, too, is the AtomicFile's to report.
class AtomicExrStream : public Imf::OStream {
 public:
  explicit AtomicExrStream(AtomicFile& file) : Imf::OStream(file.target().c_str()), file_(file) {}
  void write(const char c[], int n) override { file_.write(c, size_t(n)); }
  uint64_t tellp() override {
    try {
      return file_.tell();
    } catch (const RunError&) {
      return 0;
    }
  }
  void seekp(uint64_t pos) override { file_.seek(pos); }

 private:
  AtomicFile& file_;
};

}  // namespace

void write_exr(const std::string& path, const Image& image) {
  try {
    check_writable(image);

    // Determinism: OpenEXR writes only the header's attributes (no time stamp
    // unless one is added, e.g. capDate, which we never do) and zlib's output
    // is a function of its input, so equal images give equal files
    // (ExrIo.RepeatedWritesAreByteIdentical).
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* name : kChannelNames) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    if (!image.sigma.empty())
      for (const char* name : kSigmaChannelNames) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    for (const auto& [key, value] : image.metadata)
      header.insert(kExrMetadataPrefix + key, Imf::StringAttribute(value));

    // The file library only reads through these pointers while writing.
    char* base = reinterpret_cast<char*>(const_cast<float*>(image.rgb.data()));
    const size_t x_stride = 3 * sizeof(float);
    const size_t y_stride = x_stride * size_t(image.width);
    Imf::FrameBuffer frame_buffer;
    for (int c = 0; c < 3; ++c)
      frame_buffer.insert(kChannelNames[c],
                          Imf::Slice(Imf::FLOAT, base + c * sizeof(float), x_stride, y_stride));
    char* sigma_base = reinterpret_cast<char*>(const_cast<float*>(image.sigma.data()));
    if (!image.sigma.empty())
      for (int c = 0; c < 3; ++c)
        frame_buffer.insert(kSigmaChannelNames[c],
                            Imf::Slice(Imf::FLOAT, sigma_base + c * sizeof(float), x_stride, y_stride));

    AtomicFile target(path, "EXR");
    {
      AtomicExrStream stream(target);
      Imf::OutputFile file(stream, header, kExrThreads);
      file.setFrameBuffer(frame_buffer);
      file.writePixels(image.height);
    }
    target.commit();
  } catch (const RunError&) {
    throw;
  } catch (const std::exception& e) {
    throw RunError(path + ": cannot write EXR: " + without_quoted_path(e.what(), path));
  }
}

Image read_exr(const std::string& path) {
  require_regular_file(path);
  Image image;
  try {
    Imf::InputFile file(path.c_str(), kExrThreads);
    const Imf::Header& header = file.header();

    for (const char* name : kChannelNames)
      if (header.channels().findChannel(name) == nullptr)
        throw InputError(path + ": no channel '" + name + "'");
    // The sigma layer is all three channels or none.
    int sigma_channels = 0;
    for (const char* name : kSigmaChannelNames) sigma_channels += header.channels().findChannel(name) != nullptr;
    if (sigma_channels != 0 && sigma_channels != 3)
      for (const char* name : kSigmaChannelNames)
        if (header.channels().findChannel(name) == nullptr)
          throw InputError(path + ": layer 'sigma' has no channel '" + name + "' (it needs sigma.R, sigma.G and sigma.B)");

    // Our files have display window = data window. For a file whose data
    // window is smaller or offset, the image is the data window alone: the
    // pixels outside it were never stored, and inventing them would hide that.
    const Imath::Box2i data_window = header.dataWindow();
    const long long width = (long long)data_window.max.x - data_window.min.x + 1;
    const long long height = (long long)data_window.max.y - data_window.min.y + 1;
    // Each side is checked first so that the product cannot overflow.
    if (width <= 0 || height <= 0 || width > kMaxPixels || height > kMaxPixels ||
        width * height > kMaxPixels)
      throw std::runtime_error("unsupported data window of " + std::to_string(width) + "x" +
                               std::to_string(height) + " pixels");
    image = Image(int(width), int(height));

    // Slice::Make offsets the base pointer by the data window's origin, so
    // pixel (min.x, min.y) lands at rgb[0]; OpenEXR converts HALF and UINT
    // samples to FLOAT as it fills the slices.
    const size_t x_stride = 3 * sizeof(float);
    const size_t y_stride = x_stride * size_t(width);
    Imf::FrameBuffer frame_buffer;
    for (int c = 0; c < 3; ++c)
      frame_buffer.insert(kChannelNames[c],
                          Imf::Slice::Make(Imf::FLOAT, image.rgb.data() + c, data_window,
                                           x_stride, y_stride));
    if (sigma_channels == 3) {
      image.sigma.assign(image.rgb.size(), 0.0f);
      for (int c = 0; c < 3; ++c)
        frame_buffer.insert(kSigmaChannelNames[c],
                            Imf::Slice::Make(Imf::FLOAT, image.sigma.data() + c, data_window, x_stride, y_stride));
    }
    file.setFrameBuffer(frame_buffer);
    file.readPixels(data_window.min.y, data_window.max.y);

    const std::string prefix = kExrMetadataPrefix;
    for (auto it = header.begin(); it != header.end(); ++it) {
      const std::string name = it.name();
      if (name.compare(0, prefix.size(), prefix) != 0) continue;
      const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute());
      if (text == nullptr) continue;
      image.metadata.emplace_back(name.substr(prefix.size()), text->value());
    }
    std::sort(image.metadata.begin(), image.metadata.end());
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot read EXR: " + without_quoted_path(e.what(), path));
  }
  return image;
}

}  // namespace ps
