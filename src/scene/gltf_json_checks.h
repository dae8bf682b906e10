// Checks on a glTF file's own JSON, made before tinygltf reads it, of what
// tinygltf 2.7.0 would otherwise take as something else without a word:
//   - a property photonshoot relies on with the wrong JSON type, sign or
//     range is dropped and its default kept: a negative byteOffset reads
//     as 0 (a lamp moves into the floor), `"material": "2"` as no material,
//     a non-array `extensionsRequired` as none required, an index beyond
//     int wraps around. Each must have its glTF 2.0 schema type.
//   - an extension whose value is not an object vanishes
//     (`"KHR_materials_emissive_strength": 5` renders the lamp at strength
//     1); `extensions` must be an object of objects (section 3.12).
//   - a number beyond a double.
//   - a data-URI buffer whose byteLength differs from its data would be
//     reported as a failed decode quoting the whole base64 text.
//   - a perspective camera without yfov would be reported as an
//     "OrthographicCamera".
//   - glTF's MUST rules tinygltf does not enforce: the names in an object
//     are unique (tinygltf keeps the last of two, a check could read the
//     other: `"count": 6, "count": 3`), extras included; a node has a
//     matrix or translation / rotation / scale, not both; a node's skin
//     exists. (Sparse indices strictly increasing: gltf_accessors.h.)
// `extras` (application data, section 3.12) is not looked into. Throws
// InputError("<path>: ...") naming the object ("accessor 3's byteOffset
// (-12) must be a non-negative integer").
#pragma once

#include <string>

#include "util/json_reader.h"

namespace ps {

void check_gltf_json(const JsonValue& root, const std::string& path);

}  // namespace ps
