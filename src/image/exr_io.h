// The linear EXR file: the renderer's output of record, and the reference
// images that error metrics are measured against (style.md: "Linear EXR is
// the truth; PNG is only a preview").
#pragma once

#include <string>

#include "image/image.h"

namespace ps {

// Header attribute names that carry Image::metadata are this prefix plus the key.
inline constexpr const char* kExrMetadataPrefix = "photonshoot/";

// Writes R, G, B as 32-bit FLOAT (not HALF: ground-truth comparisons must see
// every bit the renderer produced), scanlines, ZIP compression; each metadata
// pair becomes a string attribute "photonshoot/<key>". A non-empty
// Image::sigma is written as the layer "sigma" (channels sigma.R, sigma.G,
// sigma.B, FLOAT). Writing the same Image twice gives byte-identical files.
// Throws RunError("<path>: cannot write EXR: <reason>").
void write_exr(const std::string& path, const Image& image);

// Reads channels R, G, B of any pixel type as float, the layer "sigma" into
// Image::sigma when the file has it (empty otherwise), and the
// "photonshoot/*" string attributes back into metadata (prefix stripped,
// sorted by key). A sigma layer missing one of its three channels is an
// InputError naming the file and the channel.
// Throws InputError("<path>: cannot read EXR: <reason>") for a missing,
// truncated or corrupt file and InputError("<path>: no channel 'G'") when a
// colour channel is absent.
Image read_exr(const std::string& path);

}  // namespace ps
