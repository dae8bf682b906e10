// make bench: SPPM with uniform photon shooting at the paper's settings
// (Section 5, Table 1): seconds per iteration split by phase, photon paths
// per second, peak memory, and the measured UPS share of visible paths,
// which tells whether a scene sits in its intended regime.
//   bench_sppm SCENE.gltf WIDTH HEIGHT PHOTONS [ITERATIONS]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "scene/gltf_reader.h"
#include "sppm/sppm_renderer.h"
#include "util/memory.h"
#include "util/timer.h"

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: bench_sppm SCENE.gltf WIDTH HEIGHT PHOTONS [ITERATIONS]\n");
    return 2;
  }
  try {
    const std::string path = argv[1];
    const int width = std::atoi(argv[2]), height = std::atoi(argv[3]);
    const long long photons = std::atoll(argv[4]);
    const int iterations = argc > 5 ? std::atoi(argv[5]) : 4;
    ps::Scene scene = ps::read_gltf(path);
    ps::check_renderable(scene, 0);
    ps::Bvh bvh(scene);
    ps::EmitterTable emitters = ps::build_emitter_table(scene);
    ps::RenderContext ctx{scene, bvh, emitters, scene.cameras[0], width, height};
    ps::SppmSettings settings;
    settings.photons_per_pass = photons;
    ps::SppmRenderer renderer(ctx, settings);
    ps::Timer timer;
    for (int i = 0; i < iterations; ++i) renderer.run_iteration();
    double seconds = timer.seconds();
    const ps::SppmStats& s = renderer.stats();
    const double n = double(s.iterations);
    std::printf(
        "scene=%s size=%dx%d photons_per_pass=%lld iterations=%d s_per_iteration=%.3f eye_s=%.3f kdtree_s=%.3f "
        "photon_s=%.3f update_s=%.3f photon_paths_per_s=%.0f peak_mib=%.1f ups_visible_share=%.4f R0=%.5g\n",
        path.c_str(), width, height, photons, iterations, seconds / n, s.eye_seconds / n, s.tree_seconds / n,
        s.photon_seconds / n, s.update_seconds / n, double(s.photon_paths) / s.photon_seconds, ps::peak_memory_mib(),
        s.visible_share(), renderer.initial_radius());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sppm: %s\n", e.what());
    return 1;
  }
}
