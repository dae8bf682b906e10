// The scene as every stage sees it: world-space triangles numbered as in
// notes/formats.md, one material each, the cameras and the warnings
// the reader produced. Plain data; the BVH is built beside it (geometry/bvh.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/triangle.h"
#include "scene/camera.h"
#include "scene/material.h"

namespace ps {

struct Scene {
  std::string path;                    // the file it was read from
  std::vector<Triangle> triangles;     // every triangle, degenerate ones included
  std::vector<uint32_t> material_of;   // per triangle, index into materials
  std::vector<uint8_t> degenerate;     // per triangle: 1 when zero area (not traced)
  std::vector<Material> materials;
  std::vector<Camera> cameras;         // perspective cameras of the default scene, node order
  int orthographic_cameras = 0;        // seen in the default scene (refused for rendering)
  std::vector<std::string> warnings;   // one line each, already worded for the user

  const Material& material(int32_t triangle) const { return materials[material_of[size_t(triangle)]]; }
};

}  // namespace ps
