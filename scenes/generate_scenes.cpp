// Writes the three test scenes of Table 1 (seed paper, Section 5) as glTF:
// door.gltf, darkroom.gltf, cornell.gltf. Layout, materials and the reason
// for every choice, anchors and target shares: scenes/README.md.
//
//   generate_scenes OUTDIR [--door-angle DEG] [--darkroom-hole M]
//                   [--only door|darkroom|cornell]
//
// Metres, +y up, right-handed. Each wall or solid is its own named mesh and
// node; every surface faces the room it bounds (its front side), which is
// what matters for emitters (front only). The output is deterministic.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "gltf_writer.h"
#include "mesh_builder.h"
#include "util/error.h"

namespace ps {
namespace {

constexpr double kImageAspect640x480 = 640.0 / 480.0;

// Adds a mesh built by `build` under `name` with `material` as a root node.
template <typename Build>
void add_piece(tinygltf::Model& model, const std::string& name, int material, Build build,
               const Vec3& translation = Vec3(), const Quaternion& rotation = kNoRotation) {
  TriangleMesh mesh;
  mesh.name = name;
  build(mesh);
  add_mesh_node(model, mesh, material, translation, rotation);
}

// ---------------------------------------------------------------------------
// Door: after the "door ajar" scene of Veach and Guibas, Metropolis Light
// Transport (SIGGRAPH 1997), with its sizes (scenes/README.md). The
// camera's room (z from 0 to 10) and the light's room (behind the partition
// wall, z < -0.24) share one shell 8 m wide and 3.8 m high. The door opens
// into the camera's room; the only light reaches it through the wedge
// between the door and the frame: the slit on the latch side and the
// wedge's open top above the door.
// ---------------------------------------------------------------------------
// The original's 17 degrees; it also puts the estimated UPS share (2.7 %) in
// the middle of the 0.5 - 5 % target (scenes/README.md, "Door").
constexpr double kDefaultDoorAngle = 17;
// Below atan(0.05 / 1.56) = 1.84 degrees the slab's latch edge would cut
// into the latch jamb: the frame leaves no clearance.
constexpr double kSmallestDoorAngle = 2;

tinygltf::Model door_scene(double door_angle_deg) {
  const Real half_width = 4, height = Real(3.8);
  const Real z_room_end = 10;                 // wall behind the camera
  const Real z_wall_front = 0, z_wall_back = Real(-0.24);  // partition, 0.24 m thick
  const Real light_room_depth = 3;  // with the light's place, sets how much light finds the doorway
  const Real z_far = z_wall_back - light_room_depth;  // far wall of the light's room
  // Door slab and frame: the rough opening is 1.7 x 2.9, the frame (jambs
  // 0.07, head 0.12) leaves a clear opening the size of the slab.
  const Real door_width = Real(1.56), door_height = Real(2.78), door_thickness = Real(0.05);
  const Real jamb = Real(0.07), head = Real(0.12);
  const Real x_hinge = Real(1.0), x_latch = x_hinge + door_width;
  const Real opening_top = door_height + head;
  // The light: 1.46 x 2.64, facing the partition 0.3 m in front of the far
  // wall, just left of the doorway (the hinge side): its direct light
  // crosses the opening and leaves the wedge through the latch slit. The
  // camera, also on the hinge side, cannot look into the slit.
  const Real light_width = Real(1.46), light_height = Real(2.64);
  const Real light_x0 = Real(-0.5), light_y0 = Real(0.58), light_z = z_far + Real(0.3);

  tinygltf::Model model = new_model();
  int plaster = add_diffuse_material(model, "plaster", Rgb(0.75, 0.73, 0.70));
  int ceiling = add_diffuse_material(model, "ceiling", Rgb(0.80, 0.80, 0.80));
  int floor = add_diffuse_material(model, "oak floor", Rgb(0.45, 0.33, 0.22));
  int wood = add_diffuse_material(model, "painted wood", Rgb(0.70, 0.62, 0.50));
  int lamp = add_emitter_material(model, "light panel", Rgb(1000.0));

  add_piece(model, "floor", floor, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::PosY, 0, z_far, z_room_end, -half_width, half_width);
  });
  add_piece(model, "ceiling", ceiling, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegY, height, z_far, z_room_end, -half_width, half_width);
  });
  add_piece(model, "wall left (x = -4)", plaster, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::PosX, -half_width, 0, height, z_far, z_room_end);
  });
  add_piece(model, "wall right (x = 4)", plaster, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegX, half_width, 0, height, z_far, z_room_end);
  });
  add_piece(model, "wall behind the camera", plaster, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegZ, z_room_end, -half_width, half_width, 0, height);
  });
  add_piece(model, "far wall of the light room", plaster, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::PosZ, z_far, -half_width, half_width, 0, height);
  });
  add_piece(model, "partition, camera side", plaster, [&](TriangleMesh& m) {
    add_rectangle_with_hole(m, Facing::PosZ, z_wall_front, -half_width, half_width, 0, height, x_hinge - jamb,
                            x_latch + jamb, 0, opening_top);
  });
  add_piece(model, "partition, light side", plaster, [&](TriangleMesh& m) {
    add_rectangle_with_hole(m, Facing::NegZ, z_wall_back, -half_width, half_width, 0, height, x_hinge - jamb,
                            x_latch + jamb, 0, opening_top);
  });
  // The frame: its two faces fill the rough opening's border, and three
  // faces line the clear opening (hinge jamb, latch jamb, head).
  add_piece(model, "door frame", wood, [&](TriangleMesh& m) {
    add_rectangle_with_hole(m, Facing::PosZ, z_wall_front, x_hinge - jamb, x_latch + jamb, 0, opening_top, x_hinge,
                            x_latch, 0, door_height);
    add_rectangle_with_hole(m, Facing::NegZ, z_wall_back, x_hinge - jamb, x_latch + jamb, 0, opening_top, x_hinge,
                            x_latch, 0, door_height);
    add_rectangle(m, Facing::PosX, x_hinge, 0, door_height, z_wall_back, z_wall_front);
    add_rectangle(m, Facing::NegX, x_latch, 0, door_height, z_wall_back, z_wall_front);
    add_rectangle(m, Facing::NegY, door_height, z_wall_back, z_wall_front, x_hinge, x_latch);
  });
  // The slab in its own frame: hinge axis on the local y axis, at the
  // slab's camera-side hinge edge, which stays on the frame's front edge as
  // it turns. Turning by -angle about +y swings the latch edge towards +z.
  add_piece(
      model, "door", wood,
      [&](TriangleMesh& m) { add_box(m, Vec3(0, 0, -door_thickness), Vec3(door_width, door_height, 0)); },
      Vec3(x_hinge, 0, z_wall_front), rotation_about_y(-door_angle_deg));
  add_piece(model, "light panel", lamp, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::PosZ, light_z, light_x0, light_x0 + light_width, light_y0, light_y0 + light_height);
  });

  add_camera_node(model, "camera", {-2.0, 1.6, 9.0}, yaw_pitch_rotation(-22.0, -3.0), 50.0, kImageAspect640x480);
  return model;
}

// ---------------------------------------------------------------------------
// Dark Room: a closed room lit only through a 0.3 x 0.3 m hole in one wall,
// behind which a closed light box holds an emitter facing the hole. The
// directly lit patch falls on the left wall beside the camera, mostly out of
// its view: what the camera sees is lit by the second bounce and later.
// ---------------------------------------------------------------------------
tinygltf::Model darkroom_scene(double hole) {
  const Real width = 5, height = Real(2.8), depth = 6;  // x, y, z
  // The hole in the right wall (x = width), high up near the camera's end,
  // and the light box behind it: a short tunnel with the hole's cross
  // section, its far end the emitter. Its depth sets how many photons get
  // out of the box (a shallower box lets more out): 0.15 m puts the
  // estimated UPS share at 24 %, mid-target (scenes/README.md).
  const Real half_hole = Real(hole / 2);
  const Real hole_y = Real(2.0), hole_z = Real(4.6);  // centre of the hole
  const Real box_half = half_hole, box_depth = Real(0.15);
  const Real box_x = width + box_depth;

  tinygltf::Model model = new_model();
  int plaster = add_diffuse_material(model, "plaster", Rgb(0.70, 0.70, 0.68));
  int floor = add_diffuse_material(model, "floor", Rgb(0.40, 0.38, 0.35));
  int wood = add_diffuse_material(model, "wood", Rgb(0.50, 0.35, 0.20));
  int paint = add_diffuse_material(model, "blue paint", Rgb(0.30, 0.40, 0.50));
  int lining = add_diffuse_material(model, "light box lining", Rgb(0.80, 0.80, 0.80));
  int lamp = add_emitter_material(model, "light box emitter", Rgb(2000.0));

  add_piece(model, "floor", floor, [&](TriangleMesh& m) { add_rectangle(m, Facing::PosY, 0, 0, depth, 0, width); });
  add_piece(model, "ceiling", plaster, [&](TriangleMesh& m) { add_rectangle(m, Facing::NegY, height, 0, depth, 0, width); });
  add_piece(model, "wall left (x = 0)", plaster, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::PosX, 0, 0, height, 0, depth);
  });
  add_piece(model, "wall right with the hole (x = 5)", plaster, [&](TriangleMesh& m) {
    add_rectangle_with_hole(m, Facing::NegX, width, 0, height, 0, depth, hole_y - half_hole, hole_y + half_hole,
                            hole_z - half_hole, hole_z + half_hole);
  });
  add_piece(model, "wall back (z = 0)", plaster, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::PosZ, 0, 0, width, 0, height);
  });
  add_piece(model, "wall front (z = 6)", plaster, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegZ, depth, 0, width, 0, height);
  });
  add_piece(model, "chest", wood, [&](TriangleMesh& m) {
    add_block(m, {{{Real(1.0), Real(2.0)}, {Real(2.2), Real(2.0)}, {Real(2.2), Real(2.8)}, {Real(1.0), Real(2.8)}}},
              Real(0.75));
  });
  add_piece(model, "cabinet", paint, [&](TriangleMesh& m) {
    add_block(m, {{{Real(3.4), Real(0.02)}, {Real(4.4), Real(0.02)}, {Real(4.4), Real(0.62)}, {Real(3.4), Real(0.62)}}},
              Real(2.0));
  });
  // The light box: four sides facing in; the room's wall closes it at the
  // hole side (its back face, shaded like any diffuse face), the emitter at
  // the far end.
  add_piece(model, "light box", lining, [&](TriangleMesh& m) {
    Real y0 = hole_y - box_half, y1 = hole_y + box_half, z0 = hole_z - box_half, z1 = hole_z + box_half;
    add_rectangle(m, Facing::PosY, y0, z0, z1, width, box_x);
    add_rectangle(m, Facing::NegY, y1, z0, z1, width, box_x);
    add_rectangle(m, Facing::PosZ, z0, width, box_x, y0, y1);
    add_rectangle(m, Facing::NegZ, z1, width, box_x, y0, y1);
  });
  add_piece(model, "light box emitter", lamp, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegX, box_x, hole_y - box_half, hole_y + box_half, hole_z - box_half, hole_z + box_half);
  });

  add_camera_node(model, "camera", {0.6, 1.5, 5.5}, yaw_pitch_rotation(-20.0, -5.0), 55.0, kImageAspect640x480);
  return model;
}

// ---------------------------------------------------------------------------
// Cornell box, light directly visible: the measured Cornell data (Cornell
// University graphics lab) in metres, open at the front (z = 0), camera as
// measured. Red wall at x = 0.556: the camera looks +z, so its right is -x
// and the red wall appears on the left, as in the usual image.
// ---------------------------------------------------------------------------
tinygltf::Model cornell_scene() {
  const Real width = Real(0.556), height = Real(0.5488), depth = Real(0.5592);
  // The measured lamp (0.13 x 0.105 about x 0.278, z 0.2795) is inside the
  // measured view (15 degrees above its axis, half the field of view is
  // 19.7), but seen at a grazing angle: a strip 17 pixels high in 512
  // (0.6 % of the image).
  // Tilting the camera up would only move the sliver and cut off the floor
  // with the caustic; lowering the lamp would make the angle more grazing.
  // So the lamp is enlarged: doubled both ways, it covers four times the
  // solid angle (2.4 % of the image); its radiance is divided by four so the
  // power, and the lighting of the box, stay the original's.
  const Real lamp_x = Real(0.278), lamp_z = Real(0.2795);
  const Real lamp_half_x = Real(0.13), lamp_half_z = Real(0.105);
  const Rgb lamp_radiance = Rgb(17.0, 12.0, 4.0) * 0.25;
  const double sphere_radius = 0.09;

  tinygltf::Model model = new_model();
  int white = add_diffuse_material(model, "white", Rgb(0.725, 0.71, 0.68));
  int red = add_diffuse_material(model, "red", Rgb(0.63, 0.065, 0.05));
  int green = add_diffuse_material(model, "green", Rgb(0.14, 0.45, 0.091));
  int glass = add_glass_material(model, "glass", 1.5);
  int lamp = add_emitter_material(model, "lamp", lamp_radiance);

  add_piece(model, "floor", white, [&](TriangleMesh& m) { add_rectangle(m, Facing::PosY, 0, 0, depth, 0, width); });
  // The ceiling keeps a hole for the lamp, which sits flush in it: no two
  // surfaces share a plane, and the edges meet exactly.
  add_piece(model, "ceiling", white, [&](TriangleMesh& m) {
    add_rectangle_with_hole(m, Facing::NegY, height, 0, depth, 0, width, lamp_z - lamp_half_z, lamp_z + lamp_half_z,
                            lamp_x - lamp_half_x, lamp_x + lamp_half_x);
  });
  add_piece(model, "back wall", white, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegZ, depth, 0, width, 0, height);
  });
  add_piece(model, "red wall (x = 0.556)", red, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegX, width, 0, height, 0, depth);
  });
  add_piece(model, "green wall (x = 0)", green, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::PosX, 0, 0, height, 0, depth);
  });
  add_piece(model, "short block", white, [&](TriangleMesh& m) {
    add_block(m, {{{Real(0.130), Real(0.065)}, {Real(0.082), Real(0.225)}, {Real(0.240), Real(0.272)},
                   {Real(0.290), Real(0.114)}}},
              Real(0.165));
  });
  add_piece(model, "tall block", white, [&](TriangleMesh& m) {
    add_block(m, {{{Real(0.423), Real(0.247)}, {Real(0.265), Real(0.296)}, {Real(0.314), Real(0.456)},
                   {Real(0.472), Real(0.406)}}},
              Real(0.330));
  });
  // Glass ball on the floor in front of the tall block, 1 mm above it (a
  // vertex touching the floor exactly would be a degenerate contact). The
  // lamp is behind and above it, so its caustic falls on the floor towards
  // the camera, partly outside the ball's footprint.
  add_piece(
      model, "glass ball", glass, [&](TriangleMesh& m) { add_icosphere(m, sphere_radius, 2); },
      Vec3(Real(0.42), Real(sphere_radius + 0.001), Real(0.11)));
  add_piece(model, "lamp", lamp, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegY, height, lamp_z - lamp_half_z, lamp_z + lamp_half_z, lamp_x - lamp_half_x,
                  lamp_x + lamp_half_x);
  });

  add_camera_node(model, "camera", {0.278, 0.273, -0.8}, yaw_pitch_rotation(180.0, 0.0), 39.31, 1.0);
  return model;
}

struct Options {
  std::string out_dir;
  double door_angle_deg = kDefaultDoorAngle;
  double hole_size = 0.3;
  std::string only;  // empty: all three
};

const std::string kUsage =
    "usage: generate_scenes OUTDIR [--door-angle DEG] [--darkroom-hole M] [--only door|darkroom|cornell]";

Options parse_options(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError("generate_scenes: " + arg + " needs a value; " + kUsage);
      return argv[++i];
    };
    if (arg == "--door-angle") {
      std::string text = value();
      char* end = nullptr;
      double deg = std::strtod(text.c_str(), &end);
      // Beyond 90 degrees the slab swings back towards the partition wall.
      if (end == text.c_str() || *end != '\0' || !(deg >= kSmallestDoorAngle && deg <= 90))
        throw InputError("generate_scenes: --door-angle must be a number of degrees in [2, 90], got '" + text + "'");
      options.door_angle_deg = deg;
    } else if (arg == "--darkroom-hole") {
      std::string text = value();
      char* end = nullptr;
      double size = std::strtod(text.c_str(), &end);
      // The hole must fit inside the light box's 0.6 m cross-section.
      if (end == text.c_str() || *end != '\0' || !(size > 0 && size <= 0.6))
        throw InputError("generate_scenes: --darkroom-hole must be a size in metres in (0, 0.6], got '" + text + "'");
      options.hole_size = size;
    } else if (arg == "--only") {
      options.only = value();
      if (options.only != "door" && options.only != "darkroom" && options.only != "cornell")
        throw InputError("generate_scenes: --only takes door, darkroom or cornell, got '" + options.only + "'");
    } else if (!arg.empty() && arg[0] == '-') {
      throw InputError("generate_scenes: unknown option '" + arg + "'; " + kUsage);
    } else if (options.out_dir.empty()) {
      options.out_dir = arg;
    } else {
      throw InputError("generate_scenes: more than one output folder given; " + kUsage);
    }
  }
  if (options.out_dir.empty()) throw InputError(kUsage);
  return options;
}

void write_scene(const tinygltf::Model& model, const std::string& path) {
  write_gltf(model, path);
  std::printf("%s: %zu triangles\n", path.c_str(), triangle_count(model));
}

}  // namespace
}  // namespace ps

int main(int argc, char** argv) {
  try {
    ps::Options options = ps::parse_options(argc, argv);
    std::string dir = options.out_dir + "/";
    if (options.only.empty() || options.only == "door") ps::write_scene(ps::door_scene(options.door_angle_deg), dir + "door.gltf");
    if (options.only.empty() || options.only == "darkroom") ps::write_scene(ps::darkroom_scene(options.hole_size), dir + "darkroom.gltf");
    if (options.only.empty() || options.only == "cornell") ps::write_scene(ps::cornell_scene(), dir + "cornell.gltf");
  } catch (const ps::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const ps::RunError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "generate_scenes: %s\n", e.what());
    return 1;
  }
  return 0;
}
