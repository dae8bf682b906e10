#include "scene/gltf_reader.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <new>
#include <utility>
#include <vector>

#include <tiny_gltf.h>

#include "scene/affine.h"
#include "scene/emitters.h"
#include "scene/gltf_accessors.h"
#include "scene/gltf_error.h"
#include "scene/gltf_load.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_nodes.h"
#include "scene/scene_scale.h"
#include "util/one_line.h"

namespace ps {
namespace {

// What `extensionsRequired` may list: the material extensions
// gltf_materials reads or safely ignores (glTF section 3.12: a reader must
// refuse a file requiring anything else).
const char* const kImplementedExtensions[] = {
    "KHR_materials_emissive_strength", "KHR_materials_transmission", "KHR_materials_ior",
    "KHR_materials_volume", "KHR_materials_specular"};
const char* const kPunctualLights = "KHR_lights_punctual";

// Everything the walk over the default scene builds up.
struct SceneBuilder {
  SceneBuilder(const tinygltf::Model& m, Scene& s)
      : model(m), scene(s), path(s.path), material_slot(m.materials.size(), -1) {}

  const tinygltf::Model& model;
  Scene& scene;
  const std::string& path;
  MaterialNotes material_notes;
  std::vector<int> material_slot;       // glTF material -> index in scene.materials, -1 until used
  int default_material_slot = -1;       // for primitives without a material
  std::map<int, int> skipped_by_mode;   // primitive mode -> primitives skipped
  size_t degenerate_triangles = 0;
};

std::string node_name(int index) { return "node " + std::to_string(index); }

std::string plural(size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Extensions ---------------------------------------------------------------

bool contains(const std::vector<std::string>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

void check_no_punctual_lights(const tinygltf::Model& model, const std::string& path) {
  bool present = contains(model.extensionsUsed, kPunctualLights) ||
                 contains(model.extensionsRequired, kPunctualLights) ||
                 model.extensions.count(kPunctualLights) > 0 || !model.lights.empty();
  for (const tinygltf::Node& node : model.nodes) present = present || node.extensions.count(kPunctualLights) > 0;
  if (present) throw gltf_error(path, "KHR_lights_punctual lights have no area; model lights as emissive meshes");
}

// Every unimplemented one named in the one message.
void check_required_extensions(const tinygltf::Model& model, const std::string& path) {
  std::vector<std::string> missing;
  for (const std::string& name : model.extensionsRequired) {
    bool implemented = std::any_of(std::begin(kImplementedExtensions), std::end(kImplementedExtensions),
                                   [&](const char* known) { return name == known; });
    if (!implemented && !contains(missing, name)) missing.push_back(name);
  }
  if (missing.empty()) return;
  std::string names = missing[0];
  for (size_t k = 1; k < missing.size(); ++k) names += (k + 1 == missing.size() ? " and " : ", ") + missing[k];
  throw gltf_error(path, "requires " + std::string(missing.size() == 1 ? "extension " : "extensions ") + names +
                             ", which photonshoot does not implement");
}

// The default scene: `scene`, or scene 0 when absent; -1 when the file has
// no scene at all (allowed: it then describes no geometry to render).
int default_scene_index(const tinygltf::Model& model, const std::string& path,
                        std::vector<std::string>& warnings) {
  // tinygltf stores -1 when `scene` is absent.
  if (model.defaultScene == -1 && model.scenes.empty()) {
    warnings.push_back("the file has no scene: there is no geometry to render");
    return -1;
  }
  int index = model.defaultScene == -1 ? 0 : model.defaultScene;
  if (index < 0 || size_t(index) >= model.scenes.size())
    throw gltf_error(path, "scene " + std::to_string(index) + " does not exist (the file has " +
                               plural(model.scenes.size(), "scene", "scenes") + ")");
  return index;
}

// Materials ----------------------------------------------------------------

// Index in scene.materials of glTF material `material` (-1: none), mapping
// it on first use so that warnings only concern what is rendered.
uint32_t material_slot(SceneBuilder& b, int material, const std::string& referrer) {
  if (material == -1) {
    if (b.default_material_slot < 0) {
      b.default_material_slot = int(b.scene.materials.size());
      b.scene.materials.push_back(default_material());
      b.scene.warnings.push_back(
          "primitives without a material are rendered diffuse with albedo 0.8 "
          "(glTF's default material would be a rough white metal)");
    }
    return uint32_t(b.default_material_slot);
  }
  if (material < 0 || size_t(material) >= b.model.materials.size())
    throw gltf_error(b.path, referrer + " refers to material " + std::to_string(material) +
                                 ", which does not exist");
  int& slot = b.material_slot[size_t(material)];
  if (slot < 0) {
    Material m = map_material(b.model, material, b.path, b.material_notes, b.scene.warnings);
    slot = int(b.scene.materials.size());
    b.scene.materials.push_back(std::move(m));
  }
  return uint32_t(slot);
}

// Triangles ----------------------------------------------------------------

int checked_accessor(const SceneBuilder& b, int accessor, const std::string& referrer) {
  if (accessor < 0 || size_t(accessor) >= b.model.accessors.size())
    throw gltf_error(b.path, referrer + " refers to accessor " + std::to_string(accessor) +
                                 ", which does not exist");
  return accessor;
}

// Vertex numbers of the primitive's corners, three per triangle: its
// indices, or 0, 1, 2, ... when it has none.
std::vector<uint32_t> primitive_corners(const SceneBuilder& b, const tinygltf::Primitive& primitive,
                                        size_t vertex_count, const std::string& name) {
  std::vector<uint32_t> corners;
  if (primitive.indices != -1) {
    corners = read_indices(b.model, checked_accessor(b, primitive.indices, name + "'s indices"),
                           vertex_count, b.path);
  } else {
    corners.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i) corners[i] = uint32_t(i);
  }
  if (corners.size() % 3 != 0)
    throw gltf_error(b.path, name + " has " +
                                 plural(corners.size(), primitive.indices != -1 ? "index" : "vertex",
                                        primitive.indices != -1 ? "indices" : "vertices") +
                                 ", not a multiple of 3");
  return corners;
}

// Zero area in world space, or an area float cannot represent: such a
// triangle keeps its number but is not traced (notes/formats.md).
bool is_degenerate(const Triangle& t) {
  Vec3 n = triangle_normal(t);
  return !is_finite(n) || (n.x == 0 && n.y == 0 && n.z == 0);
}

// The primitive's NORMAL, one per vertex and unit length, or nothing (flat).
std::vector<Vec3> primitive_normals(const SceneBuilder& b, const tinygltf::Primitive& primitive,
                                    size_t vertex_count, const std::string& name) {
  auto normal = primitive.attributes.find("NORMAL");
  if (normal == primitive.attributes.end()) return {};
  std::vector<Vec3> normals =
      read_normals(b.model, checked_accessor(b, normal->second, name + "'s NORMAL"), b.path);
  if (normals.size() != vertex_count)
    throw gltf_error(b.path, name + "'s NORMAL has " + std::to_string(normals.size()) + " elements, its POSITION " +
                                 std::to_string(vertex_count));
  return normals;
}

// A corner normal this close to the face normal (|cos| >= 1 - 1e-6, about
// 0.08 degrees) is the face normal written in float: a triangle whose three
// corners all are is shaded flat, bit for bit as without NORMAL.
constexpr double kFlatNormalCosine = 1 - 1e-6;

// World-space unit corner normals of triangle t (already in world space
// and, when mirrored, with corners 1 and 2 swapped), or all zero (flat).
VertexNormals world_vertex_normals(const Triangle& t, const std::vector<Vec3>& normals, const uint32_t* corner,
                                   const Affine& world, bool mirrored) {
  Vec3 g = triangle_normal(t);
  double g_len = std::sqrt(double(g.x) * g.x + double(g.y) * g.y + double(g.z) * g.z);
  if (!(g_len > 0)) return VertexNormals{};
  VertexNormals vn;
  bool all_flat = true;
  for (int k = 0; k < 3; ++k) {
    const Vec3& n = normals[corner[k]];
    Vec3d w = apply_to_normal(world, Vec3d{n.x, n.y, n.z});
    double len = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (!(len > 0) || !std::isfinite(len)) return VertexNormals{};  // singular transform: flat
    size_t slot = size_t(k);
    if (mirrored && k > 0) slot = size_t(3 - k);  // follows the swap of p[1] and p[2]
    vn.n[slot] = Vec3(Real(w[0] / len), Real(w[1] / len), Real(w[2] / len));
    double cos_g = (w[0] * g.x + w[1] * g.y + w[2] * g.z) / (len * g_len);
    all_flat = all_flat && std::abs(cos_g) >= kFlatNormalCosine;
  }
  return all_flat ? VertexNormals{} : vn;
}

void add_primitive(SceneBuilder& b, const tinygltf::Primitive& primitive, const std::string& name,
                   const Affine& world, int node_index) {
  if (primitive.mode != TINYGLTF_MODE_TRIANGLES) {
    // tinygltf stores 4 when `mode` is absent (ParsePrimitive, 2.7.0).
    if (primitive.mode < TINYGLTF_MODE_POINTS || primitive.mode > TINYGLTF_MODE_TRIANGLE_FAN)
      throw gltf_error(b.path, name + " has mode " + std::to_string(primitive.mode) +
                                   ", which glTF does not define");
    ++b.skipped_by_mode[primitive.mode];
    return;
  }
  auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end())
    throw gltf_error(b.path, name + " has no POSITION attribute");
  std::vector<Vec3> positions =
      read_positions(b.model, checked_accessor(b, position->second, name + "'s POSITION"), b.path);
  std::vector<uint32_t> corners = primitive_corners(b, primitive, positions.size(), name);
  std::vector<Vec3> normals = primitive_normals(b, primitive, positions.size(), name);
  // Hits name a triangle by an int32 number (notes/formats.md); the BVH needs them all to fit.
  if (corners.size() / 3 > size_t(std::numeric_limits<int32_t>::max()) - b.scene.triangles.size())
    throw gltf_error(b.path, "more triangles than 32-bit triangle numbers can hold");
  uint32_t material = material_slot(b, primitive.material, name);

  // glTF section 3.7.2.1: a negative determinant of the world transform makes
  // clockwise the front winding. Swapping two vertices keeps Triangle::p
  // counter-clockwise on the front side in world space (geometry/triangle.h).
  bool mirrored = determinant(world) < 0;
  for (size_t c = 0; c < corners.size(); c += 3) {
    Triangle t;
    for (int k = 0; k < 3; ++k) t.p[size_t(k)] = apply_to_point(world, positions[corners[c + size_t(k)]]);
    if (mirrored) std::swap(t.p[1], t.p[2]);
    if (!is_finite(t.p[0]) || !is_finite(t.p[1]) || !is_finite(t.p[2]))
      throw gltf_error(b.path, node_name(node_index) + "'s transform takes " + name +
                                   " to non-finite world positions");
    bool degenerate = is_degenerate(t);
    b.degenerate_triangles += degenerate ? 1 : 0;
    b.scene.triangles.push_back(t);
    b.scene.material_of.push_back(material);
    b.scene.degenerate.push_back(degenerate ? 1 : 0);
    if (!normals.empty() || !b.scene.vertex_normals.empty()) {
      VertexNormals vn;
      if (!normals.empty() && !degenerate) vn = world_vertex_normals(t, normals, &corners[c], world, mirrored);
      b.scene.vertex_normals.resize(b.scene.triangles.size() - 1);  // earlier triangles: flat
      b.scene.vertex_normals.push_back(vn);
    }
  }
  if (!normals.empty())
    b.scene.meshes_with_normals.push_back(name + ", " + plural(corners.size() / 3, "triangle", "triangles"));
}

void add_mesh(SceneBuilder& b, int node_index, const Affine& world) {
  int mesh_index = b.model.nodes[size_t(node_index)].mesh;
  if (mesh_index < 0 || size_t(mesh_index) >= b.model.meshes.size())
    throw gltf_error(b.path, node_name(node_index) + " refers to mesh " + std::to_string(mesh_index) +
                                 ", which does not exist");
  const tinygltf::Mesh& mesh = b.model.meshes[size_t(mesh_index)];
  for (size_t k = 0; k < mesh.primitives.size(); ++k) {
    std::string name = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(k);
    add_primitive(b, mesh.primitives[k], name, world, node_index);
  }
}

// Cameras ------------------------------------------------------------------

void add_camera(SceneBuilder& b, int node_index, const Affine& world) {
  int camera_index = b.model.nodes[size_t(node_index)].camera;
  if (camera_index < 0 || size_t(camera_index) >= b.model.cameras.size())
    throw gltf_error(b.path, node_name(node_index) + " refers to camera " + std::to_string(camera_index) +
                                 ", which does not exist");
  const tinygltf::Camera& camera = b.model.cameras[size_t(camera_index)];
  if (camera.type == "orthographic") {
    ++b.scene.orthographic_cameras;
    return;
  }
  if (camera.type != "perspective")
    throw gltf_error(b.path, "camera " + std::to_string(camera_index) + " has type \"" + camera.type +
                                 "\", neither perspective nor orthographic");
  b.scene.cameras.push_back(place_camera(camera, camera_index, world, node_index, b.path));
}

// The walk -----------------------------------------------------------------

std::string reached_twice(const std::vector<int>& parent_of, int node, int via, int scene_index) {
  // Climbing from the node that leads here again: meeting the node itself
  // means it is its own ancestor.
  for (int q = via; q >= 0; q = parent_of[size_t(q)])
    if (q == node) return node_name(node) + " is its own ancestor: the children lists form a cycle";
  return node_name(node) + " is reached twice in scene " + std::to_string(scene_index) +
         " (a node may have only one parent and be listed once)";
}

// Depth first, pre-order, roots and children in the order listed
// (notes/formats.md, "Rays and hits"), visit(node, world) at each node. An
// explicit stack, so a deep hierarchy cannot overflow the call stack; each
// node is visited at most once, so a cycle ends in an error rather than a hang.
template <class Visit>
void walk_scene(const SceneBuilder& b, int scene_index, Visit&& visit) {
  struct Pending {
    int node;
    int parent;  // -1 for a root
    Affine parent_world;
  };
  const std::vector<tinygltf::Node>& nodes = b.model.nodes;
  constexpr int kNotReached = -2;
  std::vector<int> parent_of(nodes.size(), kNotReached);
  std::vector<Pending> stack;
  const std::vector<int>& roots = b.model.scenes[size_t(scene_index)].nodes;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, -1, Affine{}});

  while (!stack.empty()) {
    Pending p = stack.back();
    stack.pop_back();
    if (p.node < 0 || size_t(p.node) >= nodes.size()) {
      std::string referrer = p.parent < 0 ? "scene " + std::to_string(scene_index) : node_name(p.parent);
      throw gltf_error(b.path, referrer + " lists " + node_name(p.node) + ", which does not exist");
    }
    if (parent_of[size_t(p.node)] != kNotReached)
      throw gltf_error(b.path, reached_twice(parent_of, p.node, p.parent, scene_index));
    parent_of[size_t(p.node)] = p.parent;

    const tinygltf::Node& node = nodes[size_t(p.node)];
    Affine world = compose(p.parent_world, node_local_transform(node, p.node, b.path));
    if (!is_finite(world)) throw gltf_error(b.path, node_name(p.node) + "'s world transform is not finite");
    visit(p.node, world);
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
      stack.push_back({*it, p.node, world});
  }
}

// The triangles the walk would make, from the accessors' counts alone (no
// accessor read): what a primitive does not say, or says wrong, counts 0
// here and is refused by the walk that reads it.
uint64_t count_triangles(const SceneBuilder& b, int scene_index) {
  const tinygltf::Model& m = b.model;
  auto count_of = [&](int accessor) {
    return accessor >= 0 && size_t(accessor) < m.accessors.size() ? uint64_t(m.accessors[size_t(accessor)].count) : 0;
  };
  uint64_t total = 0;
  walk_scene(b, scene_index, [&](int node, const Affine&) {
    const int mesh = m.nodes[size_t(node)].mesh;
    if (mesh < 0 || size_t(mesh) >= m.meshes.size()) return;
    for (const tinygltf::Primitive& primitive : m.meshes[size_t(mesh)].primitives) {
      if (primitive.mode != TINYGLTF_MODE_TRIANGLES) continue;
      auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) continue;
      total += (primitive.indices != -1 ? count_of(primitive.indices) : count_of(position->second)) / 3;
    }
  });
  return total;
}

// Warnings that count ------------------------------------------------------

const char* mode_name(int mode) {
  static const char* const names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP",
                                      "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return names[mode];
}

void add_summary_warnings(SceneBuilder& b) {
  std::vector<std::string>& warnings = b.scene.warnings;
  for (const auto& [mode, count] : b.skipped_by_mode)
    warnings.push_back(plural(size_t(count), "primitive", "primitives") + " of mode " + std::to_string(mode) +
                       " (" + mode_name(mode) + ") skipped: only mode 4 (TRIANGLES) is read");
  if (b.degenerate_triangles > 0)
    warnings.push_back(plural(b.degenerate_triangles, "degenerate triangle", "degenerate triangles") +
                       " skipped for tracing");
  if (!b.model.animations.empty()) warnings.push_back("animations are ignored: the rest pose is rendered");
  if (!b.model.skins.empty()) warnings.push_back("skins are ignored: skinned meshes are rendered unposed");
}

}  // namespace

Scene read_gltf(const std::string& path, uint64_t max_triangles) {
  Scene scene;
  scene.path = path;
  try {
    tinygltf::Model model = load_gltf_model(path, scene.warnings);
    check_no_punctual_lights(model, path);
    check_required_extensions(model, path);

    SceneBuilder builder(model, scene);
    int scene_index = default_scene_index(model, path, scene.warnings);
    if (scene_index >= 0) {
      // Counted first: a small file can place a large accessor many times.
      const uint64_t triangles = count_triangles(builder, scene_index);
      if (triangles > max_triangles)
        throw gltf_error(path, "the scene has " + std::to_string(triangles) + " triangles, more than --max-triangles " +
                                   std::to_string(max_triangles) + " (about 220 bytes each to read and trace; raise "
                                   "the limit if the memory is there)");
      walk_scene(builder, scene_index, [&](int node, const Affine& world) {
        if (model.nodes[size_t(node)].mesh != -1) add_mesh(builder, node, world);
        if (model.nodes[size_t(node)].camera != -1) add_camera(builder, node, world);
      });
    }
    add_summary_warnings(builder);
  } catch (const std::bad_alloc&) {
    struct stat st {};
    std::string size = stat(path.c_str(), &st) == 0 ? " (a file of " + std::to_string(st.st_size) + " bytes)" : "";
    throw RunError(path + ": out of memory reading the scene" + size);
  }
  // Names from the file (a material's) may hold a newline.
  for (std::string& w : scene.warnings) w = one_line(w);
  return scene;
}

void check_renderable(const Scene& scene, int camera_index) {
  check_scene_scale(scene);
  if (scene.cameras.empty()) {
    std::string reason = "no camera: the default scene has no perspective camera";
    if (scene.orthographic_cameras > 0)
      reason += " (" + plural(size_t(scene.orthographic_cameras), "orthographic camera is", "orthographic cameras are") +
                " not supported)";
    throw gltf_error(scene.path, reason);
  }
  if (camera_index < 0 || size_t(camera_index) >= scene.cameras.size())
    throw gltf_error(scene.path, "camera " + std::to_string(camera_index) + " does not exist (the scene has " +
                                     plural(scene.cameras.size(), "perspective camera", "perspective cameras") + ")");
  const std::string far = coordinate_problem("camera " + std::to_string(camera_index) + "'s position",
                                             scene.cameras[size_t(camera_index)].position);
  if (!far.empty()) throw gltf_error(scene.path, far);
  check_emitters(scene);
}

}  // namespace ps
