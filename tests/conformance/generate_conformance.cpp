// generate_conformance OUTDIR: writes the conformance scenes
// (notes/formats.md, "Conformance set"), each tiny and built for one
// purpose, as OUTDIR/NAME.gltf. The committed tests/data/conformance/*.gltf
// are this program's output (the ctest ConformanceRuns checks it); make
// conformance rewrites them.
// generate_conformance --roulette-edge FILE.u: writes the primary samples
// whose roulette numbers sit exactly at and just below q (the `roulette`
// scene's second run).
//
// Metres, +y up, every surface wound counter-clockwise from its front
// (scenes/mesh_builder.h). Albedos that set a roulette's q are dyadic
// (0.5, 0.75, 0.25, 1), so q and the throughputs are exact.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "gltf_writer.h"
#include "io/photon_paths.h"
#include "mesh_builder.h"
#include "scene/material.h"
#include "sppm/photon_path.h"
#include "sppm/uniform_photon_pass.h"
#include "util/error.h"

namespace ps {
namespace {

// The UPS pass whose vectors roulette_edge.u starts from: the one the
// conformance runs trace (tests/conformance/run_conformance.sh).
constexpr uint64_t kSeed = 1;
constexpr int64_t kPass = 1;
constexpr uint64_t kPaths = 2000;
constexpr int kMaxDepth = 16;

constexpr double kSquare = 1.0;  // aspect ratio of every conformance camera: 32 x 32 images

// A perfect mirror: metallic 1, roughness 0, the reflectance as baseColor.
int add_mirror_material(tinygltf::Model& model, const std::string& name, const Rgb& reflectance) {
  tinygltf::Material m = base_material(name, reflectance);
  m.pbrMetallicRoughness.metallicFactor = 1.0;
  m.pbrMetallicRoughness.roughnessFactor = 0.0;
  return push_material(model, m);
}

// An emitter of `radiance` from both sides (glTF doubleSided).
int add_double_sided_emitter_material(tinygltf::Model& model, const std::string& name, const Rgb& radiance) {
  int index = add_emitter_material(model, name, radiance);
  model.materials[size_t(index)].doubleSided = true;
  return index;
}

template <typename Build>
void add_piece(tinygltf::Model& model, const std::string& name, int material, Build build,
               const Vec3& translation = Vec3()) {
  TriangleMesh mesh;
  mesh.name = name;
  build(mesh);
  add_mesh_node(model, mesh, material, translation);
}

void add_ball(tinygltf::Model& model, const std::string& name, int material, double radius, int subdivisions,
              const Vec3& centre) {
  add_piece(model, name, material, [&](TriangleMesh& m) { add_icosphere(m, radius, subdivisions); }, centre);
}

// A square lamp facing down (-y) at height y, centred on (x, z).
void add_ceiling_lamp(tinygltf::Model& model, int material, Real y, Real x, Real z, Real half) {
  add_piece(model, "lamp", material, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegY, y, z - half, z + half, x - half, x + half);
  });
}

// A square lamp facing -x at x, centred on (y, 0).
void add_side_lamp(tinygltf::Model& model, int material, Real x, Real y, Real half) {
  add_piece(model, "lamp", material, [&](TriangleMesh& m) {
    add_rectangle(m, Facing::NegX, x, y - half, y + half, -half, half);
  });
}

// back_faces: a lamp on the floor shines up at the backs of a diffuse and a
// mirror panel (both face up): every photon that reaches them lands on a
// back face; the camera below sees their backs, and the floor in the mirror.
tinygltf::Model back_faces() {
  tinygltf::Model model = new_model();
  int floor = add_diffuse_material(model, "floor", Rgb(0.5));
  int panel = add_diffuse_material(model, "diffuse panel", Rgb(0.75));
  int mirror = add_mirror_material(model, "mirror panel", Rgb(0.75));
  int lamp = add_emitter_material(model, "lamp", Rgb(10.0));
  add_piece(model, "floor", floor, [](TriangleMesh& m) { add_rectangle(m, Facing::PosY, 0, -2, 2, -2, 2); });
  add_piece(model, "lamp", lamp, [](TriangleMesh& m) {
    add_rectangle(m, Facing::PosY, Real(0.02), Real(-0.5), Real(0.5), -1, 1);
  });
  add_piece(model, "diffuse panel", panel, [](TriangleMesh& m) {
    add_rectangle(m, Facing::PosY, 1, -1, 1, Real(-1.2), 0);
  });
  add_piece(model, "mirror panel", mirror, [](TriangleMesh& m) {
    add_rectangle(m, Facing::PosY, 1, -1, 1, 0, Real(1.2));
  });
  add_camera_node(model, "camera", {0.0, 0.4, 2.6}, yaw_pitch_rotation(0.0, 20.0), 70.0, kSquare);
  return model;
}

// smooth_diffuse, smooth_glass, smooth_mirror: an icosahedron (20 facets,
// normals from the centre, up to 37 degrees off their facets) of diffuse,
// glass or mirror in a room, lit by a lamp beside it. Grazing arrivals near
// the facet edges give the diffuse ball shading ratios other than 1 and 0
// (photons below the shading horizon, absorbed there), and the glass and
// mirror balls both fallbacks about n_g; the camera sees the ball.
tinygltf::Model smooth_ball(MaterialKind kind) {
  tinygltf::Model model = new_model();
  int room = add_diffuse_material(model, "room", Rgb(0.75));
  int ball = kind == MaterialKind::Glass    ? add_glass_material(model, "glass", 1.5)
             : kind == MaterialKind::Mirror ? add_mirror_material(model, "mirror", Rgb(0.75))
                                            : add_diffuse_material(model, "ball", Rgb(0.75));
  int lamp = add_emitter_material(model, "lamp", Rgb(10.0));
  add_piece(model, "room", room, [](TriangleMesh& m) { add_box(m, Vec3(-1, 0, -1), Vec3(Real(1.5), 2, 3), false); });
  add_ball(model, "ball", ball, 0.8, 0, Vec3(0, Real(0.801), 0));
  add_side_lamp(model, lamp, Real(1.45), Real(0.8), Real(0.5));
  add_camera_node(model, "camera", {0.0, 0.9, 2.8}, yaw_pitch_rotation(0.0, -3.0), 45.0, kSquare);
  return model;
}

// double_sided_emitter: a closed grey room with a doubleSided lamp standing
// in it (photons leave both sides) and a single-sided lamp under the
// ceiling: each lamp takes the other's photons, on its front and its back.
tinygltf::Model double_sided_emitter() {
  tinygltf::Model model = new_model();
  int walls = add_diffuse_material(model, "walls", Rgb(0.5));
  int both = add_double_sided_emitter_material(model, "lamp, both sides", Rgb(10.0));
  int lamp = add_emitter_material(model, "ceiling lamp", Rgb(10.0));
  add_piece(model, "room", walls, [](TriangleMesh& m) { add_box(m, Vec3(-1, 0, -1), Vec3(1, 2, 1), false); });
  add_piece(model, "standing lamp", both, [](TriangleMesh& m) {
    add_rectangle(m, Facing::PosX, 0, Real(0.5), Real(1.5), Real(-0.5), Real(0.5));
  });
  add_ceiling_lamp(model, lamp, Real(1.9), 0, 0, Real(0.4));
  add_camera_node(model, "camera", {0.9, 1.0, 0.9}, yaw_pitch_rotation(45.0, 10.0), 70.0, kSquare);
  return model;
}

// A closed room [0,1]^3 of one albedo with a small lamp under its ceiling.
tinygltf::Model closed_room(const std::string& name, const Rgb& albedo) {
  tinygltf::Model model = new_model();
  int walls = add_diffuse_material(model, name, albedo);
  int lamp = add_emitter_material(model, "lamp", Rgb(10.0));
  add_piece(model, "room", walls, [](TriangleMesh& m) { add_box(m, Vec3(0, 0, 0), Vec3(1, 1, 1), false); });
  add_ceiling_lamp(model, lamp, Real(0.99), Real(0.5), Real(0.5), Real(0.1));
  add_camera_node(model, "camera", {0.5, 0.5, 0.95}, yaw_pitch_rotation(0.0, 0.0), 70.0, kSquare);
  return model;
}

// behind_hit_point: a panel whose front the camera sees, lit from behind by
// a lamp as large: the photons on its back lie at its front's hit points,
// on the other side of their normal. A floor lights the front a little.
tinygltf::Model behind_hit_point() {
  tinygltf::Model model = new_model();
  int floor = add_diffuse_material(model, "floor", Rgb(0.5));
  int panel = add_diffuse_material(model, "panel", Rgb(0.75));
  int lamp = add_emitter_material(model, "lamp", Rgb(10.0));
  add_piece(model, "floor", floor, [](TriangleMesh& m) { add_rectangle(m, Facing::PosY, 0, -3, 3, -3, 3); });
  add_piece(model, "panel", panel, [](TriangleMesh& m) {
    add_rectangle(m, Facing::PosZ, 0, -1, 1, Real(0.01), Real(2.01));
  });
  add_piece(model, "lamp", lamp, [](TriangleMesh& m) {
    add_rectangle(m, Facing::PosZ, Real(-0.5), Real(-0.8), Real(0.8), Real(0.2), Real(1.8));
  });
  add_camera_node(model, "camera", {0.0, 1.0, 3.0}, kNoRotation, 45.0, kSquare);
  return model;
}

// background: a small cube in empty space, lit from above; nearly every
// pixel sees nothing, and most photons leave the scene.
tinygltf::Model background() {
  tinygltf::Model model = new_model();
  int cube = add_diffuse_material(model, "cube", Rgb(0.75));
  int lamp = add_emitter_material(model, "lamp", Rgb(10.0));
  add_piece(model, "cube", cube, [](TriangleMesh& m) {
    add_box(m, Vec3(Real(-0.2), Real(-0.2), Real(-0.2)), Vec3(Real(0.2), Real(0.2), Real(0.2)));
  });
  add_ceiling_lamp(model, lamp, 1, 0, 0, Real(0.2));
  add_camera_node(model, "camera", {0.0, 0.0, 3.0}, kNoRotation, 40.0, kSquare);
  return model;
}

// eye_mirrors: a corridor 1 x 1 x 4 of tinted mirrors (0.75, 0.5, 0.25)
// closed by a diffuse wall behind the camera and, at the far end, a diffuse
// lower half and a lamp as its upper half. The wide camera at the near end
// sees the far end directly in its centre and after one to many
// reflections further out: three or more start the eye roulette, whose
// survivors carry beta = (1, ...) exactly (each q is beta's red channel).
tinygltf::Model eye_mirrors() {
  tinygltf::Model model = new_model();
  int ends = add_diffuse_material(model, "end walls", Rgb(0.5));
  int mirror = add_mirror_material(model, "tinted mirror", Rgb(0.75, 0.5, 0.25));
  int lamp = add_emitter_material(model, "lamp", Rgb(10.0));
  add_piece(model, "mirrors", mirror, [](TriangleMesh& m) {
    add_rectangle(m, Facing::PosX, 0, 0, 1, 0, 4);
    add_rectangle(m, Facing::NegX, 1, 0, 1, 0, 4);
    add_rectangle(m, Facing::PosY, 0, 0, 4, 0, 1);
    add_rectangle(m, Facing::NegY, 1, 0, 4, 0, 1);
  });
  add_piece(model, "end walls", ends, [](TriangleMesh& m) {
    add_rectangle(m, Facing::PosZ, 0, 0, 1, 0, 1);
    add_rectangle(m, Facing::NegZ, 4, 0, 1, 0, Real(0.5));
  });
  add_piece(model, "lamp", lamp, [](TriangleMesh& m) {
    add_rectangle(m, Facing::NegZ, 4, 0, 1, Real(0.5), 1);
  });
  add_camera_node(model, "camera", {0.5, 0.5, 0.2}, yaw_pitch_rotation(180.0, 0.0), 100.0, kSquare);
  return model;
}

// eye_glass: a glass cube holding a diffuse cube and a lamp, in a grey
// room; the camera looks through the glass: hit points inside glass carry
// (1/1.5)^2, and so does the lamp seen through it.
tinygltf::Model eye_glass() {
  tinygltf::Model model = new_model();
  int walls = add_diffuse_material(model, "walls", Rgb(0.5));
  int glass = add_glass_material(model, "glass", 1.5);
  int inner = add_diffuse_material(model, "inner cube", Rgb(0.75));
  int lamp = add_emitter_material(model, "lamp", Rgb(10.0));
  add_piece(model, "room", walls, [](TriangleMesh& m) { add_box(m, Vec3(-2, 0, -2), Vec3(2, 2, 3), false); });
  add_piece(model, "glass cube", glass, [](TriangleMesh& m) {
    add_box(m, Vec3(Real(-0.5), Real(0.1), Real(-0.5)), Vec3(Real(0.5), Real(1.1), Real(0.5)));
  });
  add_piece(model, "inner cube", inner, [](TriangleMesh& m) {
    add_box(m, Vec3(Real(-0.3), Real(0.3), Real(-0.2)), Vec3(Real(0.1), Real(0.7), Real(0.2)));
  });
  add_piece(model, "lamp", lamp, [](TriangleMesh& m) {
    add_rectangle(m, Facing::PosZ, Real(0.3), Real(0.15), Real(0.45), Real(0.2), Real(1.0));
  });
  add_camera_node(model, "camera", {0.0, 0.6, 2.5}, kNoRotation, 40.0, kSquare);
  return model;
}

// The UPS vectors of the roulette runs with every roulette number set to
// exactly 0.5 (even paths: the room's q, so u < q fails and the path ends
// at its first bounce) or to the float just below it (odd paths: it
// survives every bounce).
PrimarySamples roulette_edge_samples() {
  PrimarySamples s;
  s.dimension = uint32_t(photon_path_dimension(kMaxDepth));
  s.paths = kPaths;
  Rng rng = uniform_pass_rng(kSeed, kPass);
  std::vector<Real> u(s.dimension);
  for (uint64_t k = 0; k < kPaths; ++k) {
    draw_uniform_path(&rng, &u);
    for (size_t j = 8; j < u.size(); j += 4) u[j] = k % 2 == 0 ? Real(0.5) : std::nextafter(Real(0.5), Real(0));
    s.u.insert(s.u.end(), u.begin(), u.end());
  }
  return s;
}

void write_scene(const tinygltf::Model& model, const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name + ".gltf";
  write_gltf(model, path);
  std::printf("%s: %zu triangles\n", path.c_str(), triangle_count(model));
}

}  // namespace
}  // namespace ps

int main(int argc, char** argv) {
  const bool vectors = argc == 3 && std::string(argv[1]) == "--roulette-edge";
  if (argc != 2 && !vectors) {
    std::fprintf(stderr, "usage: generate_conformance OUTDIR | generate_conformance --roulette-edge FILE.u\n");
    return 2;
  }
  try {
    if (vectors) {
      ps::write_primary_samples(argv[2], ps::roulette_edge_samples());
      std::printf("%s: %llu paths\n", argv[2], (unsigned long long)ps::kPaths);
      return 0;
    }
    const std::string dir = argv[1];
    ps::write_scene(ps::back_faces(), dir, "back_faces");
    ps::write_scene(ps::smooth_ball(ps::MaterialKind::Diffuse), dir, "smooth_diffuse");
    ps::write_scene(ps::smooth_ball(ps::MaterialKind::Glass), dir, "smooth_glass");
    ps::write_scene(ps::smooth_ball(ps::MaterialKind::Mirror), dir, "smooth_mirror");
    ps::write_scene(ps::double_sided_emitter(), dir, "double_sided_emitter");
    ps::write_scene(ps::closed_room("white, albedo 1", ps::Rgb(1.0)), dir, "max_depth");
    ps::write_scene(ps::closed_room("grey, albedo 0.5", ps::Rgb(0.5)), dir, "roulette");
    ps::write_scene(ps::behind_hit_point(), dir, "behind_hit_point");
    ps::write_scene(ps::background(), dir, "background");
    ps::write_scene(ps::eye_mirrors(), dir, "eye_mirrors");
    ps::write_scene(ps::eye_glass(), dir, "eye_glass");
  } catch (const ps::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "generate_conformance: %s\n", e.what());
    return 1;
  }
  return 0;
}
