// Reading glTF accessors (glTF 2.0 section 3.6.2) with the checks tinygltf
// leaves to its caller: dangling buffer view and buffer indices, views
// outside their buffer, elements past the end of their view, a byteStride
// smaller than the element, offsets that are not multiples of the
// component size, sparse
// substitutions (section 3.6.2.3) with their own ranges and strictly
// increasing indices, component types,
// finite positions and index ranges. Every failure throws
// InputError("<path>: ...") naming the accessor.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "math/vec3.h"

namespace ps {

// Elements of a POSITION accessor: VEC3 of FLOAT, each finite.
std::vector<Vec3> read_positions(const tinygltf::Model& model, int accessor,
                                 const std::string& path);

// Elements of a NORMAL accessor: VEC3 of FLOAT, each finite and of nonzero
// length, returned normalized (glTF 2.0 section 3.7.2.1: unit length).
std::vector<Vec3> read_normals(const tinygltf::Model& model, int accessor, const std::string& path);

// Elements of an index accessor: SCALAR of UNSIGNED_BYTE / SHORT / INT,
// each below vertex_count.
std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor,
                                   size_t vertex_count, const std::string& path);

}  // namespace ps
