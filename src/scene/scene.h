// The scene as every stage sees it: world-space triangles numbered as in
// notes/formats.md, one material each, the cameras and the warnings
// the reader produced. Plain data; the BVH is built beside it (geometry/bvh.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/shading_normal.h"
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
  // Per triangle when some mesh carries glTF NORMAL, else empty (all flat);
  // a flat triangle's entry is all zero (geometry/shading_normal.h).
  std::vector<VertexNormals> vertex_normals;
  std::vector<std::string> meshes_with_normals;  // "mesh M primitive K", for `info`

  const Material& material(int32_t triangle) const { return materials[material_of[size_t(triangle)]]; }
  // n_s at a hit on this scene (the geometric normal where it is flat).
  Vec3 shading_normal(const Hit& hit) const {
    if (vertex_normals.empty()) return hit.ng;
    return interpolate_shading_normal(vertex_normals[size_t(hit.triangle)], hit);
  }
};

}  // namespace ps
