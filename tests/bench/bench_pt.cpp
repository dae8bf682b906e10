// bench_pt SCENE.gltf [WIDTH HEIGHT SPP RUNS]
//
// The path tracer's throughput (issue 13, part 4): camera paths (samples)
// per CPU second of this process, single-threaded, at the 128x72
// by default, median of RUNS renders of SPP paths per pixel with seed 1,
// and the rays per path of each kind (the same every run: the seed is fixed).
// Prints one line:
//   scene=<name> size=<w>x<h> spp=<n> samples=<n> samples_per_s_median=<x>
//   samples_per_s_runs=<a,b,...> extension_per_sample=<x> shadow_per_sample=<x>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "bench_rays.h"
#include "render/pt/path_tracer.h"
#include "scene/gltf_reader.h"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 6) {
    std::fprintf(stderr, "usage: bench_pt SCENE.gltf [WIDTH HEIGHT SPP RUNS]\n");
    return 2;
  }
  try {
    const std::string path = argv[1];
    const int width = argc == 6 ? std::atoi(argv[2]) : 128, height = argc == 6 ? std::atoi(argv[3]) : 72;
    const int spp = argc == 6 ? std::atoi(argv[4]) : 32, runs = argc == 6 ? std::atoi(argv[5]) : 5;
    if (width < 1 || height < 1 || spp < 1 || runs < 1) {
      std::fprintf(stderr, "bench_pt: WIDTH HEIGHT SPP RUNS must be integers >= 1\n");
      return 2;
    }
    ps::Scene scene = ps::read_gltf(path);
    ps::check_renderable(scene, 0);
    ps::Bvh bvh(scene.triangles, scene.degenerate);
    ps::EmitterTable emitters = ps::build_emitter_table(scene);
    ps::RenderContext ctx{scene, bvh, emitters, scene.cameras[0], width, height};
    ps::PathTracerSettings settings;
    settings.spp = spp;
    settings.seed = 1;
    settings.quiet = true;
    const double samples = double(width) * double(height) * double(spp);
    std::vector<double> rates;
    ps::PathTracerStats stats;
    for (int r = 0; r < runs; ++r) {
      stats = ps::PathTracerStats();
      const double start = ps::bench::cpu_seconds();
      ps::render_path_traced(ctx, settings, &stats);
      rates.push_back(samples / std::max(ps::bench::cpu_seconds() - start, 1e-9));
    }
    std::vector<double> sorted = rates;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    const double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    std::printf("scene=%s size=%dx%d spp=%d samples=%.0f samples_per_s_median=%.0f samples_per_s_runs=",
                ps::bench::scene_name(path).c_str(), width, height, spp, samples, median);
    for (size_t i = 0; i < rates.size(); ++i) std::printf("%s%.0f", i ? "," : "", rates[i]);
    std::printf(" extension_per_sample=%.3f shadow_per_sample=%.3f\n", double(stats.extension_rays) / samples,
                double(stats.shadow_rays) / samples);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_pt: %s\n", e.what());
    return 1;
  }
}
