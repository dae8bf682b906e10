// Every malformed or unsupported hand-made file in tests/data (README.md
// there) is refused with its own message, starting with the file's path,
// and without a crash (this suite also runs under ASan and UBSan).
#include <gtest/gtest.h>

#include <string>

#include "scene/gltf_reader.h"
#include "util/error.h"

namespace ps {
namespace {

std::string data_path(const std::string& name) {
  return std::string(PHOTONSHOOT_SOURCE_DIR) + "/tests/data/" + name;
}

struct ErrorCase {
  const char* file;
  const char* message;  // a part of what read_gltf must say
};

// gtest names the case by this instead of dumping its bytes.
void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.file; }

class GltfError : public testing::TestWithParam<ErrorCase> {};

TEST_P(GltfError, IsRefusedWithItsOwnMessage) {
  const ErrorCase& c = GetParam();
  std::string path = data_path(c.file);
  std::string message;
  try {
    read_gltf(path);
  } catch (const InputError& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << c.file << " was read without error";
  EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
  EXPECT_NE(message.find(c.message), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
}

INSTANTIATE_TEST_SUITE_P(
    HandMade, GltfError,
    testing::Values(
        ErrorCase{"no_such_file.gltf", "cannot open file: No such file or directory"},
        ErrorCase{"malformed_json.gltf", "JSON parse error: unexpected end of the text: expected ',' or ']' in an array at line 2, column 1"},
        ErrorCase{"missing_buffer_file.gltf",
                  "buffer 0's file missing_buffer_file.bin: cannot open file: No such file or directory"},
        ErrorCase{"accessor_past_view.gltf", "accessor 0 reads past the end of buffer view 0"},
        ErrorCase{"view_past_buffer.gltf", "buffer view 0 (bytes 0 to 0 + 48) lies outside buffer 0 (36 bytes)"},
        ErrorCase{"index_beyond_vertices.gltf", "accessor 1, element 2: index 3 is not below the vertex count 3"},
        ErrorCase{"nan_position.gltf", "accessor 0, element 1: position (nan, 0, 0) is not finite"},
        ErrorCase{"inf_position.gltf", "accessor 0, element 2: position (0, inf, 0) is not finite"},
        ErrorCase{"float_indices.gltf", "accessor 1 (indices) has component type FLOAT; indices must be"},
        ErrorCase{"position_not_vec3.gltf", "accessor 0 (POSITION) is VEC2 of FLOAT; positions must be VEC3 of FLOAT"},
        ErrorCase{"indices_not_multiple_of_3.gltf", "mesh 0 primitive 0 has 4 indices, not a multiple of 3"},
        ErrorCase{"sparse_index_out_of_range.gltf", "accessor 0's sparse index 5 (entry 0) is not below its count 3"},
        // glTF 2.0 section 3.6.2.3: the indices MUST strictly increase (issue 26, defect 20).
        ErrorCase{"sparse_indices_unsorted.gltf",
                  "accessor 0's sparse indices must strictly increase: entry 1 is 1, after 2"},
        ErrorCase{"sparse_indices_repeated.gltf",
                  "accessor 0's sparse indices must strictly increase: entry 1 is 1, after 1"},
        ErrorCase{"dangling_node.gltf", "node 0 lists node 7, which does not exist"},
        ErrorCase{"dangling_camera.gltf", "node 1 refers to camera 3, which does not exist"},
        ErrorCase{"dangling_mesh.gltf", "node 0 refers to mesh 2, which does not exist"},
        ErrorCase{"dangling_material.gltf", "mesh 0 primitive 0 refers to material 4, which does not exist"},
        ErrorCase{"dangling_accessor.gltf", "mesh 0 primitive 0's POSITION refers to accessor 9, which does not exist"},
        ErrorCase{"dangling_buffer_view.gltf", "accessor 0 refers to buffer view 9, which does not exist"},
        ErrorCase{"dangling_buffer.gltf", "buffer view 0 refers to buffer 3, which does not exist"},
        ErrorCase{"node_cycle.gltf", "node 0 is its own ancestor: the children lists form a cycle"},
        ErrorCase{"node_two_parents.gltf", "node 0 is reached twice in scene 0"},
        ErrorCase{"scene_out_of_range.gltf", "scene 2 does not exist (the file has 1 scene)"},
        ErrorCase{"projective_matrix.gltf", "node 0's matrix is not affine"},
        ErrorCase{"zero_quaternion.gltf", "node 0's rotation is not a nonzero, finite quaternion"},
        ErrorCase{"unknown_mode.gltf", "mesh 0 primitive 0 has mode 9, which glTF does not define"},
        ErrorCase{"unsupported_extension.gltf",
                  "requires extension KHR_texture_transform, which photonshoot does not implement"},
        ErrorCase{"lights_punctual.gltf", "KHR_lights_punctual lights have no area; model lights as emissive meshes"},
        ErrorCase{"bad_ior.gltf", "material 0 \"bad glass\": ior 0.8 must be finite and at least 1"},
        ErrorCase{"negative_emission.gltf", "emissiveFactor (-1, 0, 0) must be finite and non-negative"},
        ErrorCase{"bad_yfov.gltf", "camera 0 has yfov 3.5; it must lie in (0, pi)"},
        ErrorCase{"camera_zero_scale.gltf", "node 1's transform collapses the view directions of camera 0"},
        ErrorCase{"camera_parallel_up.gltf", "node 1's transform collapses the view directions of camera 0"},
        ErrorCase{"stride_below_element.gltf",
                  "accessor 0's elements of 12 bytes do not fit in buffer view 0's byteStride 4"},
        ErrorCase{"negative_accessor_offset.gltf", "accessor 0's byteOffset (-4) must be a non-negative integer"},
        ErrorCase{"negative_view_offset.gltf", "buffer view 0's byteOffset (-12) must be a non-negative integer"},
        ErrorCase{"misaligned_accessor_offset.gltf",
                  "accessor 0's byteOffset 2 is not a multiple of its component size 4"},
        ErrorCase{"misaligned_view_offset.gltf",
                  "accessor 0: buffer view 0's byteOffset 2 is not a multiple of the accessor's component size 4"},
        ErrorCase{"sparse_values_misaligned.gltf",
                  "accessor 0's sparse values start at byte 2 of their buffer, not a multiple of their component size 4"},
        ErrorCase{"extension_not_object.gltf",
                  "material 0's extensions.KHR_materials_emissive_strength (5) must be an object"},
        ErrorCase{"emission_overflows_float.gltf",
                  "material 0 \"lamp\": emissiveFactor (1, 1, 1) x emissiveStrength 1e+39 = (1e+39, 1e+39, 1e+39) "
                  "overflows a float"},
        ErrorCase{"material_index_string.gltf",
                  "mesh 0 primitive 0's material (a string) must be an integer from 0 to 2147483647"},
        ErrorCase{"data_uri_wrong_length.gltf", "buffer 0's byteLength 40 differs from the 36 bytes of its data URI"},
        ErrorCase{"perspective_without_yfov.gltf", "camera 0 is perspective but has no perspective.yfov"},
        ErrorCase{"unsupported_extensions.gltf",
                  "requires extensions KHR_texture_transform and EXT_meshopt_compression, which photonshoot does "
                  "not implement"}),
    [](const testing::TestParamInfo<ErrorCase>& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      for (char& ch : name)
        if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

}  // namespace
}  // namespace ps
