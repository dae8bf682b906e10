// A .gltf or .glb file into tinygltf's model, guarded where tinygltf is not:
//   - the file is read only when it is a regular file (util/input_file.h),
//     its size checked first; tinygltf reads no buffer or image file: the
//     buffer files accessors use are read here, size first, the others and
//     images never (scene/gltf_buffers.h);
//   - its JSON (the whole .gltf, the JSON chunk of a .glb) is parsed first,
//     refusing nesting deeper than kMaxJsonDepth, which real files never
//     come near (tinygltf's recursion overflows the stack at about 20,000),
//     and checked for what tinygltf would drop silently (gltf_json_checks.h);
//   - tinygltf's messages are cut to one line of bounded length.
// Throws InputError("<path>: ...") for a file that cannot be read or is
// refused, RunError("<path>: out of memory ...") when its bytes do not fit.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace ps {

// Arrays and objects inside one another, the root object counted: glTF
// itself needs 6 (root, meshes, a mesh, primitives, a primitive,
// attributes); extras and extensions may add some.
constexpr int kMaxJsonDepth = 64;

// Appends tinygltf's warnings, one line each.
tinygltf::Model load_gltf_model(const std::string& path, std::vector<std::string>& warnings);

// The other files the glTF file `path` names, which no output may replace:
// each buffer's and each image's URI that is not a data URI, as the file
// beside it (gltf_buffers.h, file_beside) when it exists. Buffers are read
// when an accessor uses them; images are never opened, but they are the
// scene's files too. So a command checks its outputs against them before
// the scene is read. Best effort: empty when the file or its JSON cannot
// be read, which load_gltf_model then reports.
std::vector<std::string> gltf_external_files(const std::string& path);

}  // namespace ps
