// What a glTF node contributes besides its mesh: its local transform
// (glTF 2.0 section 3.5.3) and the pinhole camera it places (section 3.10).
#pragma once

#include <string>

#include <tiny_gltf.h>

#include "scene/affine.h"
#include "scene/camera.h"

namespace ps {

// `matrix` (column-major, affine) or T * R * S. Throws InputError on wrong
// array lengths, non-finite numbers, a zero quaternion or a projective matrix.
Affine node_local_transform(const tinygltf::Node& node, int node_index, const std::string& path);

// The perspective camera `camera` placed by a node whose world transform is
// `world`: it looks down the node's -Z with +Y up; the node's scale is
// ignored (directions normalized, up made orthogonal to forward). Throws
// InputError for a yfov outside (0, pi) as a double or as the float the
// camera uses (3.14159263 rounds to the float above pi, 1e-46 to 0), a
// negative aspect ratio, or a transform that collapses the view directions.
Camera place_camera(const tinygltf::Camera& camera, int camera_index, const Affine& world,
                    int node_index, const std::string& path);

}  // namespace ps
