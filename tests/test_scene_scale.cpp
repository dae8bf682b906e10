// The sizes photonshoot renders right (notes/formats.md, "Scene scale";
// issue 26, defects 1, 16 and 17). Scaled by a power of two, a scene's
// float coordinates, R_0 and every relative error bound scale exactly, so
// every method's pixels must stay the same bits: they do from 1e-8 m
// across to 1e9 m from the origin, and beyond that the scene is refused
// (exit 2, one line) instead of rendering wrong, black or non-finite
// pixels. An emitter whose area float cannot compute, or a scene whose
// emitters all emit nothing, is refused by every command alike.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "cli_runner.h"
#include "cli_stderr.h"
#include "gltf_test_files.h"
#include "image/exr_io.h"
#include "io/rays_hits.h"
#include "scene/emitters.h"
#include "scene/gltf_reader.h"
#include "scene/scene_scale.h"
#include "util/error.h"

namespace ps {
namespace {

using testing::line_count;
using testing::run_for_stderr;
using testing::scratch_dir;
using testing::source_path;
using testing::StderrRun;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// `scene` (a file of scenes/) rewritten with `edit` applied to its model,
// embedded buffers, into dir/name.
template <class Edit>
std::string edited_scene(const std::string& scene, const std::string& dir, const std::string& name, Edit edit) {
  tinygltf::TinyGLTF gltf;
  tinygltf::Model model;
  std::string err, warn;
  if (!gltf.LoadASCIIFromFile(&model, &err, &warn, source_path("scenes/" + scene + ".gltf")))
    throw std::runtime_error(err);
  edit(model);
  const std::string path = dir + "/" + name + ".gltf";
  if (!gltf.WriteGltfSceneToFile(&model, path, true, true, false, false)) throw std::runtime_error("cannot write " + path);
  return path;
}

// The whole scene, camera included, under one node of uniform scale s.
std::string scaled_scene(const std::string& scene, double s, const std::string& dir, const std::string& name) {
  return edited_scene(scene, dir, name, [&](tinygltf::Model& model) {
    tinygltf::Node root;
    root.name = "scale";
    root.scale = {s, s, s};
    root.children = model.scenes[0].nodes;
    model.nodes.push_back(root);
    model.scenes[0].nodes = {int(model.nodes.size()) - 1};
  });
}

const char* const kMethods[] = {"pt --spp 2", "ups --iterations 3 --photons 400", "rapt --iterations 3 --photons 400",
                                "ours --iterations 3 --preprocess-passes 1 --photons 400", "eyelight"};

std::string render(const std::string& scene, const std::string& method, const std::string& out) {
  return "render " + scene + " --method " + method + " --width 12 --height 9 --out " + out +
         (method == "eyelight" ? "" : " --seed 3 --quiet");
}

// Defect 16, both ends. Cornell's triangles span 0.5592 m and reach 0.5592 m
// from the origin: at 2^-25 they span 1.7e-8 m, at 2^30 they reach 6.0e8 m,
// each inside the range, and every method's pixels are those of 2^0 bit for
// bit. At 2^-26 (8.3e-9 m across) and 2^31 (1.2e9 m away) the scene is
// refused; the old reader rendered them (and from about 2^35, 2e10 m, pt
// went NaN or black and ups stopped on a non-finite pixel).
TEST(SceneScale, EveryMethodRendersTheSameBitsAtBothEndsAndRefusesBeyond) {
  const std::string dir = scratch_dir("scene-scale-ends");
  const std::string one = scaled_scene("cornell", 1, dir, "one");
  const std::string small = scaled_scene("cornell", std::ldexp(1.0, -25), dir, "small");
  const std::string large = scaled_scene("cornell", std::ldexp(1.0, 30), dir, "large");
  for (const char* method : kMethods) {
    SCOPED_TRACE(method);
    ASSERT_EQ(run_for_stderr(render(one, method, dir + "/one.exr")).status, 0);
    const Image reference = read_exr(dir + "/one.exr");
    for (const std::string& scene : {small, large}) {
      StderrRun r = run_for_stderr(render(scene, method, dir + "/scaled.exr"));
      ASSERT_EQ(r.status, 0) << scene << "\n" << r.err;
      EXPECT_TRUE(read_exr(dir + "/scaled.exr").rgb == reference.rgb) << scene << ": other pixels";
    }
  }
  struct Beyond {
    double scale;
    std::string says;
  };
  for (const Beyond& b : {Beyond{std::ldexp(1.0, -26), "the scene's triangles span only 8.33e-09 m, less than the 1e-08 m"},
                          Beyond{std::ldexp(1.0, 31), "the scene's coordinates reach 1.2e+09 m, more than the 1e+09 m"},
                          Beyond{1e-12, "the scene's triangles span only 5.59e-13 m"},
                          Beyond{1e13, "the scene's coordinates reach 5.59e+12 m"}}) {
    const std::string scene = scaled_scene("cornell", b.scale, dir, "beyond");
    for (const char* method : kMethods) {
      StderrRun r = run_for_stderr(render(scene, method, dir + "/beyond.exr"));
      EXPECT_EQ(r.status, 2) << b.scale << " " << method << "\n" << r.err;
      EXPECT_TRUE(contains(r.err, scene + ": " + b.says)) << r.err;
      EXPECT_EQ(line_count(r.err), 1) << r.err;
    }
  }
}

// The camera is checked too: the triangles at 1 m, the camera 1e12 m away.
TEST(SceneScale, ACameraBeyondTheRangeIsRefused) {
  const std::string dir = scratch_dir("scene-scale-camera");
  const std::string scene = edited_scene("cornell", dir, "far", [](tinygltf::Model& model) {
    for (tinygltf::Node& node : model.nodes)
      if (node.camera >= 0) node.translation = {0.278, 0.273, -1e12};
  });
  StderrRun r = run_for_stderr(render(scene, "pt --spp 1", dir + "/far.exr"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, scene + ": camera 0's position has a coordinate of -1e+12 m, more than the 1e+09 m")) << r.err;
}

// Defect 17: at 1e13 the ray-triangle test's t overflows float (about
// L^3), and trace-rays wrote hits with t = +inf and a real triangle, which
// the format forbids. The scene is refused now, as is a ray whose origin
// lies beyond the range in a scene inside it; inside, every hit is finite.
TEST(SceneScale, TraceRaysRefusesWhatItCannotTraceAndWritesFiniteHits) {
  const std::string dir = scratch_dir("scene-scale-rays");
  const double s = std::ldexp(1.0, 30);
  std::vector<Ray> rays;
  for (int i = 0; i < 64; ++i) {
    Ray r;
    r.o = Vec3(Real(0.278 * s), Real(0.273 * s), Real(-0.8 * s));
    r.d = normalize(Vec3(Real((i % 8 - 3.5) * 0.05), Real((i / 8 - 3.5) * 0.05), 1));
    rays.push_back(r);
  }
  write_rays(dir + "/in.rays", rays);
  const std::string large = scaled_scene("cornell", s, dir, "large");
  StderrRun in_range = run_for_stderr("trace-rays " + large + " " + dir + "/in.rays " + dir + "/out.hits");
  ASSERT_EQ(in_range.status, 0) << in_range.err;
  size_t hits = 0;
  for (const HitRecord& h : read_hits(dir + "/out.hits")) {
    EXPECT_EQ(h.triangle >= 0, std::isfinite(h.t)) << h.t << " " << h.triangle;
    hits += h.triangle >= 0;
  }
  EXPECT_EQ(hits, rays.size());

  const std::string huge = scaled_scene("cornell", 1e13, dir, "huge");
  for (Ray& r : rays) r.o = r.o * Real(1e13 / s);
  write_rays(dir + "/huge.rays", rays);
  StderrRun beyond = run_for_stderr("trace-rays " + huge + " " + dir + "/huge.rays " + dir + "/huge.hits");
  EXPECT_EQ(beyond.status, 2) << beyond.err;
  EXPECT_TRUE(contains(beyond.err, huge + ": the scene's coordinates reach 5.59e+12 m")) << beyond.err;

  rays.resize(2);
  rays[0].o = Vec3(0.3f, 0.3f, -1);
  rays[1].o = Vec3(0.3f, 0.3f, -2e9f);
  write_rays(dir + "/far.rays", rays);
  const std::string one = source_path("scenes/cornell.gltf");
  StderrRun far = run_for_stderr("trace-rays " + one + " " + dir + "/far.rays " + dir + "/far.hits");
  EXPECT_EQ(far.status, 2) << far.err;
  EXPECT_TRUE(contains(far.err, dir + "/far.rays: ray 1's origin has a coordinate of -2e+09 m, more than the 1e+09 m"))
      << far.err;
}

// info reads such a scene (it is for looking at scenes) and says why it
// cannot be rendered, in a warning line.
TEST(SceneScale, InfoSaysWhenTheScaleIsBeyondTheRange) {
  const std::string dir = scratch_dir("scene-scale-info");
  testing::CliResult r = testing::run_cli("info " + scaled_scene("cornell", 1e-12, dir, "tiny"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "warning: the scene's triangles span only 5.59e-13 m")) << r.output;
  testing::CliResult fine = testing::run_cli("info " + source_path("scenes/cornell.gltf"));
  EXPECT_FALSE(contains(fine.output, "span only")) << fine.output;
}

// Cornell with the lamp's emission the smallest double, 5e-324 (tinygltf
// would not write it: the factor is put into the written text).
std::string faint_lamp(const std::string& dir) {
  const std::string path = edited_scene("cornell", dir, "faint", [](tinygltf::Model& m) {
    for (tinygltf::Material& mat : m.materials)
      if (mat.name == "lamp") mat.emissiveFactor = {0.5, 0.5, 0.5};
  });
  testing::write_file_bytes(path, testing::replaced(testing::read_file_bytes(path), "\"emissiveFactor\":[0.5,0.5,0.5]",
                                                    "\"emissiveFactor\":[5e-324,0,0]"));
  return path;
}

// Defect 1: every command says "no emitter" (or why the emitter cannot
// be one) with exit 2 before any work. The old check asked only whether a
// material emits, while the emitter table also drops triangles whose power
// is 0: with the lamp's emission 5e-324 (power underflows) or the lamp
// node scaled by 1e-19 (its float area underflows to 0) the table was
// empty, and pt crashed (exit 139), ups and ours wrote a black image
// (exit 0), rapt gave up after 100 x --photons paths (exit 1).
TEST(SceneScale, NoEmitterLeftIsRefusedByEveryCommand) {
  const std::string dir = scratch_dir("scene-scale-no-emitter");
  struct Case {
    std::string scene, says;
  };
  const std::vector<Case> cases = {
      {faint_lamp(dir), "no emitter: the emitting triangles' power (emission x pi x area) is 0 in double"},
      {edited_scene("cornell", dir, "tiny_lamp",
                    [](tinygltf::Model& m) {
                      for (tinygltf::Node& node : m.nodes)
                        if (node.name == "lamp") node.scale = {1e-19, 1e-19, 1e-19};
                    }),
       "triangle 356 (material \"lamp\") emits, but its area "},
  };
  for (const Case& c : cases) {
    for (const char* method : kMethods) {
      if (std::string(method) == "eyelight") continue;  // reads no emitter
      StderrRun r = run_for_stderr(render(c.scene, method, dir + "/x.exr"));
      EXPECT_EQ(r.status, 2) << c.scene << " " << method << "\n" << r.err;
      EXPECT_TRUE(contains(r.err, c.scene + ": " + c.says)) << r.err;
      EXPECT_EQ(line_count(r.err), 1) << r.err;
    }
    StderrRun t = run_for_stderr("trace-photons " + c.scene + " " + dir + "/x.u " + dir + "/x.photons --write-u 10");
    EXPECT_EQ(t.status, 2) << t.err;
    EXPECT_TRUE(contains(t.err, c.scene + ": " + c.says)) << t.err;
  }
}

// The table never holds an area float cannot compute: a lamp of 1e19 m
// edges (|n|^2 overflows float: area inf, pdf NaN) or 1e-21 m edges (|n|^2
// underflows) is no entry, and check_emitters names it.
TEST(SceneScale, TheEmitterTableHoldsOnlyAreasFloatComputes) {
  for (float edge : {1e19f, 1e-21f}) {
    Scene scene;
    scene.path = "s.gltf";
    Material lamp;
    lamp.name = "lamp";
    lamp.emission = Rgb(1.0);
    scene.materials = {lamp};
    scene.triangles = {Triangle{{Vec3(0, 0, 0), Vec3(edge, 0, 0), Vec3(0, edge, 0)}}};
    scene.material_of = {0};
    scene.degenerate = {0};
    const EmitterTable table = build_emitter_table(scene);
    EXPECT_TRUE(table.empty()) << edge << ": area " << (table.empty() ? 0.0 : table.area[0]);
    try {
      check_emitters(scene);
      ADD_FAILURE() << edge << ": accepted";
    } catch (const InputError& e) {
      EXPECT_TRUE(contains(e.what(), "s.gltf: triangle 0 (material \"lamp\") emits, but its area ")) << e.what();
    }
  }
}

}  // namespace
}  // namespace ps
