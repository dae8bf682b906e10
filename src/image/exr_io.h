// The linear EXR file: the renderer's output of record, and the reference
// images that error metrics are measured against; the PNG beside it is only
// a preview (notes/formats.md).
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
// The file appears whole or not at all (util/atomic_file.h): a failed write
// leaves the previous file as it was. Throws RunError("<path>: cannot write
// EXR: <reason>") for an image it cannot encode or bytes the file system
// refuses.
void write_exr(const std::string& path, const Image& image);

// Reads channels R, G, B of any pixel type as float, the layer "sigma" into
// Image::sigma when the file has it (empty otherwise), and the
// "photonshoot/*" string attributes back into metadata (prefix stripped,
// sorted by key). A sigma layer missing one of its three channels is an
// InputError naming the file and the channel.
// Throws InputError("<path>: cannot read EXR: <reason>") for a truncated
// or corrupt file, InputError("<path>: no channel 'G'") when a colour
// channel is absent, and what util/input_file.h says for a missing file or
// one that is not a regular file (a directory, a FIFO).
Image read_exr(const std::string& path);

}  // namespace ps
