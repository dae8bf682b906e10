// An 8-bit sRGB PNG beside each EXR, for looking at a render; never used for
// measurement (the EXR is the truth).
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"

namespace ps {

// The sRGB opto-electronic transfer function of IEC 61966-2-1 (the piecewise
// curve: linear toe below 0.0031308, 1.055 v^(1/2.4) - 0.055 above), for
// linear values in [0, 1].
double srgb_encode(double linear);

// One linear channel value to its PNG byte: scale by 2^exposure_stops, send
// negatives and NaN to 0, encode with srgb_encode, clamp to [0, 1], round.
uint8_t preview_byte(float linear, double exposure_stops);

// Writes the image as an RGB PNG through preview_byte, whole or not at all
// (util/atomic_file.h). Throws RunError("<path>: cannot write PNG preview:
// <reason>") for an image it cannot encode or bytes the file system refuses.
void write_png_preview(const std::string& path, const Image& image, double exposure_stops);

// The name ends in ".exr", in any letter case.
bool has_exr_extension(const std::string& path);

// "out/cornell.exr" -> "out/cornell.png"; a path not ending in ".exr" (in any
// letter case) gets ".png" appended.
std::string preview_path_for(const std::string& exr_path);

}  // namespace ps
