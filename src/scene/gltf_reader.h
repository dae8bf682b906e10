// glTF 2.0 reader (tinygltf from Debian) following the glTF 2.0 specification:
// default scene, node hierarchy and transforms, mode-4 triangles numbered as
// in notes/formats.md, sparse accessors applied, perspective
// cameras in node order, materials mapped to diffuse / mirror / glass /
// emitter. Everything tinygltf does not check (ranges, finiteness, index
// types, dangling indices, required extensions) is checked here; what must
// be checked before tinygltf parses (nesting depth, values it would drop,
// files that are not regular) in scene/gltf_load.h.
#pragma once

#include <cstdint>
#include <string>

#include "scene/scene.h"
#include "util/option_table.h"

namespace ps {

// Reads a .gltf or .glb file. Throws InputError("<path>: <problem>"), one
// line, on anything malformed or unsupported, or when the default scene
// has more than max_triangles triangles (counted from the accessors'
// counts before any accessor is read: "the scene has N triangles, more
// than --max-triangles M"), and RunError("<path>: out of memory ...")
// naming the file's size when it does not fit in memory; geometry-only
// commands accept a scene without camera or emitter.
Scene read_gltf(const std::string& path,
                uint64_t max_triangles = option_default<uint64_t>(option::max_triangles));

// What rendering needs on top: the scene's size within the range float
// renders right (scene/scene_scale.h), the camera `camera_index` exists, is
// perspective and lies within that range, and the emitters pass
// check_emitters (scene/emitters.h). Throws InputError with the reason
// ("<path>: no camera ...", "<path>: no emitter ...").
void check_renderable(const Scene& scene, int camera_index);

}  // namespace ps
