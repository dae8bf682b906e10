// make bench: SPPM at the paper's settings (Section 5, Table 1), per photon
// shooting method: seconds per iteration split by phase, photon paths per
// second, the map-building time (ours), peak memory, and the visible
// shares (which tell whether a scene sits in its intended regime). For
// ours, chain_step_ups_paths is a chain step's cost in UPS paths: a chain
// pass makes as many steps as a UPS pass shoots paths, so it is the ratio
// of their photon-pass seconds (issue 13, part 2).
//   bench_sppm SCENE.gltf WIDTH HEIGHT PHOTONS ITERATIONS [ups|rapt|ours]
// For ours, ITERATIONS counts the chain passes; the 10 UPS preprocessing
// passes run before them.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "scene/gltf_reader.h"
#include "sppm/sppm_renderer.h"
#include "util/memory.h"
#include "util/share.h"
#include "util/timer.h"

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: bench_sppm SCENE.gltf WIDTH HEIGHT PHOTONS ITERATIONS [ups|rapt|ours]\n");
    return 2;
  }
  try {
    const std::string path = argv[1];
    const int width = std::atoi(argv[2]), height = std::atoi(argv[3]);
    const long long photons = std::atoll(argv[4]);
    const int iterations = std::atoi(argv[5]);
    const std::string method = argc > 6 ? argv[6] : "ups";
    ps::Scene scene = ps::read_gltf(path);
    ps::check_renderable(scene, 0);
    ps::Bvh bvh(scene.triangles, scene.degenerate);
    ps::EmitterTable emitters = ps::build_emitter_table(scene);
    ps::RenderContext ctx{scene, bvh, emitters, scene.cameras[0], width, height};
    ps::SppmSettings settings;
    settings.photons_per_pass = photons;
    settings.shooting = method == "rapt" ? ps::PhotonShooting::rapt
                        : method == "ours" ? ps::PhotonShooting::ours
                                           : ps::PhotonShooting::ups;
    const int total = iterations + (settings.shooting == ps::PhotonShooting::ours ? settings.preprocess_passes : 0);
    ps::SppmRenderer renderer(ctx, settings);
    ps::Timer timer;
    for (int i = 0; i < total; ++i) renderer.run_iteration();
    double seconds = timer.seconds();
    const ps::SppmStats& s = renderer.stats();
    const ps::SppmTimings& t = s.timings;
    const ps::ChainPassRecord chain = ps::sum_of_chain_passes(s.chain_passes);
    const double n = double(renderer.iterations());
    const double chain_passes = double(s.chain_passes.size()), uniform_passes = n - chain_passes;
    const double uniform_photon_s = t.photon - t.chain_photon;
    std::printf(
        "scene=%s method=%s size=%dx%d photons_per_pass=%lld iterations=%lld s_per_iteration=%.3f eye_s=%.3f "
        "kdtree_s=%.3f ups_pass_photon_s=%.3f chain_pass_photon_s=%.3f map_s=%.3f photon_paths_per_s=%.0f "
        "peak_mib=%.1f ups_visible_share=%.4f ups_visible_share_rvis=%.4f chain_recorded_visible_share=%.4f chain_candidates_visible_share_rvis=%.4f "
        "R0=%.5g chain_step_ups_paths=%.2f\n",
        path.c_str(), method.c_str(), width, height, photons, (long long)renderer.iterations(), seconds / n, t.eye / n,
        t.tree / n, uniform_passes > 0 ? uniform_photon_s / uniform_passes : 0.0,
        chain_passes > 0 ? t.chain_photon / chain_passes : 0.0, t.maps,
        double(renderer.photon_paths()) / t.photon, ps::peak_memory_mib(),
        ps::share(s.uniform.visible, s.uniform.paths),
        ps::share(s.uniform.sampled_visible_rvis, s.uniform.sampled),
        ps::share(chain.recorded_visible, chain.steps),
        ps::share(chain.candidates_visible, chain.candidates), renderer.initial_radius(),
        uniform_passes > 0 && chain_passes > 0 && uniform_photon_s > 0
            ? (t.chain_photon / chain_passes) / (uniform_photon_s / uniform_passes)
            : 0.0);
    // UPS's cost per iteration outside the photon pass (issue 13, part 3).
    std::printf("overhead_per_iteration: eye_s=%.5f kdtree_s=%.5f statistics_s=%.5f total_s=%.5f\n", t.eye / n,
                t.tree / n, t.update / n, (t.eye + t.tree + t.update) / n);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sppm: %s\n", e.what());
    return 1;
  }
}
