// thin_gap_scene OUT.gltf: the thin-gap case of notes/sppm_bias.md (issue
// 12). A closed room 3 m wide, 2.5 m high and 4 m deep, grey walls; under
// its ceiling, a square lamp 0.6 m wide hangs 2 cm below the plaster and
// emits from both sides (doubleSided, with Blender's default base colour
// 0.8: the way Blender exports an emissive plane). Half of its power lights
// the ceiling in the gap. The camera, near the floor, looks up at the lamp:
// the hit points on the lamp's underside face down, as the ceiling does, and
// lie 2 cm from the brightly lit ceiling above them, well within a gather
// radius, so SPPM counts the gap's photons there; the path tracer does not.
// Used by tests/experiments/sppm_bias.sh.
#include <cstdio>
#include <exception>
#include <string>

#include "gltf_writer.h"

namespace ps {
namespace {

constexpr Real kWidth = 3, kHeight = Real(2.5), kDepth = 4;
constexpr Real kLampHalf = Real(0.3), kGap = Real(0.02);

tinygltf::Model thin_gap_scene() {
  tinygltf::Model model = new_model();
  const int plaster = add_diffuse_material(model, "plaster", Rgb(0.7));
  tinygltf::Material lamp_material = base_material("lamp, both sides", Rgb(0.8));
  lamp_material.emissiveFactor = {1.0, 1.0, 1.0};
  tinygltf::Value::Object strength;
  strength["emissiveStrength"] = tinygltf::Value(10.0);
  lamp_material.extensions["KHR_materials_emissive_strength"] = tinygltf::Value(strength);
  require_extension(model, "KHR_materials_emissive_strength");
  lamp_material.doubleSided = true;
  const int lamp = push_material(model, lamp_material);

  TriangleMesh room;
  room.name = "room";
  add_box(room, Vec3(-kWidth / 2, 0, -kDepth), Vec3(kWidth / 2, kHeight, 0), false);
  add_mesh_node(model, room, plaster);

  TriangleMesh panel;
  panel.name = "lamp";
  add_rectangle(panel, Facing::NegY, kHeight - kGap, -kDepth / 2 - kLampHalf, -kDepth / 2 + kLampHalf, -kLampHalf,
                kLampHalf);
  add_mesh_node(model, panel, lamp);

  // Near the floor at the room's front, looking up 45 degrees at the lamp.
  add_camera_node(model, "camera", {0.0, 0.4, -0.3}, yaw_pitch_rotation(0.0, 45.0), 60.0, 1.0);
  return model;
}

}  // namespace
}  // namespace ps

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: thin_gap_scene OUT.gltf\n");
    return 2;
  }
  try {
    ps::write_gltf(ps::thin_gap_scene(), argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thin_gap_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
