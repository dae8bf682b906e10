#include "image/png_preview.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include <stb/stb_image_write.h>

#include "util/atomic_file.h"
#include "util/error.h"

namespace ps {

double srgb_encode(double linear) {
  // IEC 61966-2-1 linear-to-R'G'B' encoding; at the break point 0.0031308
  // the linear toe (slope 12.92) and the power curve meet.
  if (linear <= 0.0031308) return 12.92 * linear;
  return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

uint8_t preview_byte(float linear, double exposure_stops) {
  double v = double(linear) * std::exp2(exposure_stops);
  if (!(v > 0.0)) v = 0.0;  // negatives and NaN
  // Clamp before encoding too: +inf would otherwise reach pow() and stay inf.
  v = std::min(v, 1.0);
  const double encoded = std::clamp(srgb_encode(v), 0.0, 1.0);
  return uint8_t(std::lround(encoded * 255.0));
}

void write_png_preview(const std::string& path, const Image& image, double exposure_stops) {
  const std::string failure = path + ": cannot write PNG preview: ";
  if (image.width <= 0 || image.height <= 0)
    throw RunError(failure + "image is empty (" + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + ")");
  const size_t values = size_t(3) * size_t(image.width) * size_t(image.height);
  if (image.rgb.size() != values)
    throw RunError(failure + "pixel buffer holds " + std::to_string(image.rgb.size()) +
                   " floats, expected " + std::to_string(values));
  if (!std::isfinite(exposure_stops))
    throw RunError(failure + "exposure " + std::to_string(exposure_stops) + " is not finite");

  std::vector<uint8_t> bytes(values);
  for (size_t i = 0; i < values; ++i) bytes[i] = preview_byte(image.rgb[i], exposure_stops);

  // stb's own file writer does not check fwrite: it hands us the bytes, we
  // write them through the AtomicFile, which checks every write.
  AtomicFile file(path, "PNG preview");
  auto write_bytes = [](void* context, void* data, int size) {
    AtomicFile& out = *static_cast<AtomicFile*>(context);
    if (!out.failed()) {
      try {
        out.write(data, size_t(size));
      } catch (const RunError&) {  // remembered by the file, reported by commit()
      }
    }
  };
  const int row_bytes = 3 * image.width;
  if (stbi_write_png_to_func(write_bytes, &file, image.width, image.height, 3, bytes.data(), row_bytes) == 0 &&
      !file.failed())
    throw RunError(failure + "stb_image_write could not encode the image");
  file.commit();
}

bool has_exr_extension(const std::string& path) {
  const std::string extension = ".exr";
  if (path.size() < extension.size()) return false;
  std::string tail = path.substr(path.size() - extension.size());
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return tail == extension;
}

std::string preview_path_for(const std::string& exr_path) {
  if (has_exr_extension(exr_path)) return exr_path.substr(0, exr_path.size() - 4) + ".png";
  return exr_path + ".png";
}

}  // namespace ps
