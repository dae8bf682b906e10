// The Cornell scene at 32 x 32 and its long path-traced reference, shared
// by the tests that compare photon mapping with the path tracer.
#pragma once

#include <filesystem>
#include <string>

#include "cli_runner.h"
#include "image/exr_io.h"
#include "render/pt/path_tracer.h"
#include "scene/gltf_reader.h"

namespace ps::testing {

constexpr int kCornellSize = 32;

struct Cornell {
  Scene scene = read_gltf(source_path("scenes/cornell.gltf"));
  Bvh bvh{scene.triangles, scene.degenerate};
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, scene.cameras[0], kCornellSize, kCornellSize};
};

inline const Cornell& cornell() {
  static const Cornell c;
  return c;
}

// 2048 paths per pixel, max depth 16, seed 99: rendered once per ctest run
// by the fixture CornellReference32 (CMakeLists.txt) with these settings;
// a test binary run alone renders it itself.
inline const Image& cornell_reference() {
  static const Image image = [] {
    const std::string path = std::string(PHOTONSHOOT_TEST_DATA_DIR) + "/cornell_pt_32.exr";
    if (std::filesystem::exists(path)) return read_exr(path);
    PathTracerSettings s;
    s.spp = 2048;
    s.max_depth = 16;
    s.seed = 99;
    s.quiet = true;
    PathTracerStats stats;
    return render_path_traced(cornell().ctx, s, &stats);
  }();
  return image;
}

}  // namespace ps::testing
