// A readable description of a loaded scene for the `info` command: plain
// "key: value" lines (triangles, bounds, materials, emitters, cameras,
// the reader's warnings), so a user can check a scene before rendering it.
// Names and warnings from the file are printed escaped (control characters
// and C1 controls C style: "\x1b", "\r\n", "\u009b"), so that a name cannot
// drive the terminal or forge a line.
#pragma once

#include <string>

#include "scene/scene.h"

namespace ps {

std::string describe_scene(const Scene& scene);

}  // namespace ps
