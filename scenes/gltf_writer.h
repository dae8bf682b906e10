// Assembles a glTF 2.0 model for the scene generator and writes it with
// tinygltf: one embedded buffer, one mesh (one primitive) per named piece,
// the material conventions of scenes/README.md, one
// perspective camera. Nothing here depends on time or addresses, so the
// same scene gives the same bytes on every run.
#pragma once

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "math/rgb.h"
#include "math/vec3.h"
#include "mesh_builder.h"
#include "util/error.h"

namespace ps {

// Unit quaternion x y z w (glTF node rotation order).
using Quaternion = std::array<double, 4>;

constexpr Quaternion kNoRotation = {0, 0, 0, 1};

// sin and cos of an angle in degrees, exact at multiples of 90 degrees so
// that a camera turned by 180 degrees gets the quaternion (0, 1, 0, 0), not
// one with a 6e-17 component.
inline double sin_degrees(double deg) {
  double quarter = deg / 90.0;
  if (quarter == std::floor(quarter)) {
    static const double exact[4] = {0, 1, 0, -1};
    return exact[((long long)quarter % 4 + 4) % 4];
  }
  return std::sin(deg * 3.14159265358979323846 / 180.0);
}
inline double cos_degrees(double deg) { return sin_degrees(deg + 90.0); }

// Rotation by `deg` about +y (counter-clockwise seen from above).
inline Quaternion rotation_about_y(double deg) { return {0, sin_degrees(deg / 2), 0, cos_degrees(deg / 2)}; }

// Camera orientation: first tilted up by `pitch_deg` about its own x axis,
// then turned left by `yaw_deg` about the world's +y. Yaw 0, pitch 0 looks
// down -z (the glTF camera's own view direction). q = q_yaw * q_pitch.
inline Quaternion yaw_pitch_rotation(double yaw_deg, double pitch_deg) {
  double sy = sin_degrees(yaw_deg / 2), cy = cos_degrees(yaw_deg / 2);
  double sp = sin_degrees(pitch_deg / 2), cp = cos_degrees(pitch_deg / 2);
  // + 0.0 turns a -0 into 0, so the file never shows "-0.0".
  return {cy * sp + 0.0, sy * cp + 0.0, -sy * sp + 0.0, cy * cp + 0.0};
}

inline void require_extension(tinygltf::Model& model, const std::string& name) {
  auto& used = model.extensionsUsed;
  if (std::find(used.begin(), used.end(), name) == used.end()) {
    used.push_back(name);
    std::sort(used.begin(), used.end());
  }
}

// An empty model: asset info and one scene, the default.
inline tinygltf::Model new_model() {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "photonshoot generate_scenes";
  model.scenes.emplace_back();
  model.defaultScene = 0;
  model.buffers.emplace_back();
  return model;
}

inline tinygltf::Material base_material(const std::string& name, const Rgb& base_color) {
  tinygltf::Material m;
  m.name = name;
  m.pbrMetallicRoughness.baseColorFactor = {base_color.r, base_color.g, base_color.b, 1.0};
  // The glTF default metallic is 1 (a metal): written out as 0 so the
  // surface reads as a dielectric.
  m.pbrMetallicRoughness.metallicFactor = 0.0;
  m.pbrMetallicRoughness.roughnessFactor = 1.0;
  return m;
}

inline int push_material(tinygltf::Model& model, tinygltf::Material m) {
  model.materials.push_back(std::move(m));
  return int(model.materials.size() - 1);
}

// Lambertian surface: albedo as baseColorFactor, metallic 0, roughness 1.
inline int add_diffuse_material(tinygltf::Model& model, const std::string& name, const Rgb& albedo) {
  return push_material(model, base_material(name, albedo));
}

// Emitter of `radiance`, front side only: black base colour (it reflects
// nothing), emissiveFactor scaled so its largest channel is 1 and the scale
// in KHR_materials_emissive_strength, as Blender writes it.
inline int add_emitter_material(tinygltf::Model& model, const std::string& name, const Rgb& radiance) {
  double peak = radiance.max();
  if (!(peak > 0)) throw std::invalid_argument(name + ": an emitter needs a positive radiance");
  tinygltf::Material m = base_material(name, Rgb(0.0));
  m.emissiveFactor = {radiance.r / peak, radiance.g / peak, radiance.b / peak};
  if (peak != 1.0) {
    tinygltf::Value::Object strength;
    strength["emissiveStrength"] = tinygltf::Value(peak);
    m.extensions["KHR_materials_emissive_strength"] = tinygltf::Value(strength);
    require_extension(model, "KHR_materials_emissive_strength");
  }
  return push_material(model, m);
}

// Smooth solid glass: full transmission, the index of refraction, and a
// volume (thickness > 0) because without KHR_materials_volume the glTF
// transmission extension means a thin-walled surface.
inline int add_glass_material(tinygltf::Model& model, const std::string& name, double ior) {
  tinygltf::Material m = base_material(name, Rgb(1.0));
  m.pbrMetallicRoughness.roughnessFactor = 0.0;
  tinygltf::Value::Object transmission, index, volume;
  transmission["transmissionFactor"] = tinygltf::Value(1.0);
  index["ior"] = tinygltf::Value(ior);
  volume["thicknessFactor"] = tinygltf::Value(1.0);
  m.extensions["KHR_materials_transmission"] = tinygltf::Value(transmission);
  m.extensions["KHR_materials_ior"] = tinygltf::Value(index);
  m.extensions["KHR_materials_volume"] = tinygltf::Value(volume);
  for (const char* ext : {"KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_volume"})
    require_extension(model, ext);
  return push_material(model, m);
}

// Appends bytes to the model's only buffer, aligned to 4 bytes (accessor
// offsets must be multiples of their component size), as a new buffer view.
inline int add_buffer_view(tinygltf::Model& model, const std::vector<unsigned char>& bytes, int target) {
  auto& data = model.buffers[0].data;
  while (data.size() % 4 != 0) data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = bytes.size();
  view.target = target;
  data.insert(data.end(), bytes.begin(), bytes.end());
  model.bufferViews.push_back(view);
  return int(model.bufferViews.size() - 1);
}

// Little-endian bytes whatever the host (glTF buffers are little-endian).
inline void append_le(std::vector<unsigned char>& out, uint32_t bits, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back((unsigned char)((bits >> (8 * i)) & 0xffu));
}

// The mesh as a glTF mesh of one triangle primitive with `material`.
inline int add_mesh(tinygltf::Model& model, const TriangleMesh& mesh, int material) {
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
    throw std::invalid_argument(mesh.name + ": a mesh needs whole triangles");
  std::vector<unsigned char> index_bytes, position_bytes;
  for (uint16_t i : mesh.indices) append_le(index_bytes, i, 2);
  std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
  for (const Vec3& p : mesh.positions) {
    for (int axis = 0; axis < 3; ++axis) {
      float f = p[axis];
      uint32_t bits;
      std::memcpy(&bits, &f, 4);
      append_le(position_bytes, bits, 4);
      lo[size_t(axis)] = std::min(lo[size_t(axis)], double(f));
      hi[size_t(axis)] = std::max(hi[size_t(axis)], double(f));
    }
  }
  tinygltf::Accessor indices;
  indices.bufferView = add_buffer_view(model, index_bytes, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  indices.type = TINYGLTF_TYPE_SCALAR;
  indices.count = mesh.indices.size();
  tinygltf::Accessor positions;
  positions.bufferView = add_buffer_view(model, position_bytes, TINYGLTF_TARGET_ARRAY_BUFFER);
  positions.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  positions.type = TINYGLTF_TYPE_VEC3;
  positions.count = mesh.positions.size();
  positions.minValues = lo;  // required for POSITION by the glTF specification
  positions.maxValues = hi;
  model.accessors.push_back(indices);
  model.accessors.push_back(positions);

  tinygltf::Primitive primitive;
  primitive.indices = int(model.accessors.size() - 2);
  primitive.attributes["POSITION"] = int(model.accessors.size() - 1);
  if (!mesh.normals.empty()) {
    if (mesh.normals.size() != mesh.positions.size())
      throw std::invalid_argument(mesh.name + ": NORMAL needs one normal per position");
    std::vector<unsigned char> normal_bytes;
    for (const Vec3& n : mesh.normals) {
      for (int axis = 0; axis < 3; ++axis) {
        float f = n[axis];
        uint32_t bits;
        std::memcpy(&bits, &f, 4);
        append_le(normal_bytes, bits, 4);
      }
    }
    tinygltf::Accessor normals;
    normals.bufferView = add_buffer_view(model, normal_bytes, TINYGLTF_TARGET_ARRAY_BUFFER);
    normals.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    normals.type = TINYGLTF_TYPE_VEC3;
    normals.count = mesh.normals.size();
    model.accessors.push_back(normals);
    primitive.attributes["NORMAL"] = int(model.accessors.size() - 1);
  }
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh m;
  m.name = mesh.name;
  m.primitives.push_back(primitive);
  model.meshes.push_back(m);
  return int(model.meshes.size() - 1);
}

inline int add_root_node(tinygltf::Model& model, tinygltf::Node node) {
  model.nodes.push_back(std::move(node));
  int index = int(model.nodes.size() - 1);
  model.scenes[0].nodes.push_back(index);
  return index;
}

// A node holding the mesh, placed by translation then rotation (T * R).
inline int add_mesh_node(tinygltf::Model& model, const TriangleMesh& mesh, int material,
                         const Vec3& translation = Vec3(), const Quaternion& rotation = kNoRotation) {
  tinygltf::Node node;
  node.name = mesh.name;
  node.mesh = add_mesh(model, mesh, material);
  if (translation != Vec3()) node.translation = {double(translation.x), double(translation.y), double(translation.z)};
  if (rotation != kNoRotation) node.rotation = {rotation[0], rotation[1], rotation[2], rotation[3]};
  return add_root_node(model, node);
}

// A perspective camera at `position` with `rotation` (it looks down its
// local -z), vertical field of view `yfov_deg`, for images of
// `aspect_ratio` = width / height.
inline int add_camera_node(tinygltf::Model& model, const std::string& name, const std::array<double, 3>& position,
                           const Quaternion& rotation, double yfov_deg, double aspect_ratio) {
  tinygltf::Camera camera;
  camera.name = name;
  camera.type = "perspective";
  camera.perspective.yfov = yfov_deg * 3.14159265358979323846 / 180.0;
  camera.perspective.aspectRatio = aspect_ratio;
  camera.perspective.znear = 0.01;
  camera.perspective.zfar = 1000.0;  // tinygltf always writes zfar; 0 would be invalid
  model.cameras.push_back(camera);
  tinygltf::Node node;
  node.name = name;
  node.camera = int(model.cameras.size() - 1);
  node.translation = {position[0], position[1], position[2]};
  if (rotation != kNoRotation) node.rotation = {rotation[0], rotation[1], rotation[2], rotation[3]};
  return add_root_node(model, node);
}

// Writes `model` as .gltf: pretty JSON, the buffer embedded as a base64 data URI.
inline void write_gltf(const tinygltf::Model& model, const std::string& path) {
  tinygltf::TinyGLTF writer;
  bool embed_images = true, embed_buffers = true, pretty = true, binary = false;
  if (!writer.WriteGltfSceneToFile(&model, path, embed_images, embed_buffers, pretty, binary))
    throw RunError(path + ": cannot write the file");
}

inline size_t triangle_count(const tinygltf::Model& model) {
  size_t n = 0;
  for (const auto& mesh : model.meshes)
    for (const auto& primitive : mesh.primitives) n += model.accessors[size_t(primitive.indices)].count / 3;
  return n;
}

}  // namespace ps
