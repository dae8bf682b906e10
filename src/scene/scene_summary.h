// A readable description of a loaded scene for the `info` command: plain
// "key: value" lines (triangles, bounds, materials, emitters, cameras,
// the reader's warnings), so a user can check a scene before rendering it.
#pragma once

#include <string>

#include "scene/scene.h"

namespace ps {

std::string describe_scene(const Scene& scene);

}  // namespace ps
