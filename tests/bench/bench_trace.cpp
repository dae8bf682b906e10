// bench_trace SCENE.gltf [--rays N] [--runs K] [--split K]
//
// Closest-hit throughput of the BVH on one scene, single-threaded, in rays
// per second of this process's CPU time (the machine may be shared: wall
// time would count the other processes' share). The rays are made
// deterministically (fixed seed, bench_rays.h): half are camera rays through
// random positions of a 640x480 image of the scene's first camera, half
// leave uniformly chosen points of the surfaces (triangles chosen by area)
// on their front side, cosine distributed, as diffuse bounces do. With no
// camera all rays are of the second kind. --split K splits every triangle
// into K x K (the Cornell's 358 triangles at K = 19 give 129,238, the size
// of a Cornell whose walls and boxes are split into 62 x 62 quads).
// Prints one line:
//   scene=<name> triangles=<n> build_s=<x> rays=<N> mrays_per_s_median=<x>
//   mrays_per_s_runs=<a,b,...> hit_share=<x> nodes=<n>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench_rays.h"
#include "geometry/bvh.h"
#include "geometry/trace_batch.h"

namespace ps {
namespace {

int run(int argc, char** argv) {
  bench::Options opt = bench::parse_options(argc, argv);
  Scene scene = bench::load_scene(opt);

  auto build_start = std::chrono::steady_clock::now();
  Bvh bvh(scene.triangles, scene.degenerate);
  double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();

  std::vector<Ray> rays = bench::make_rays(scene, size_t(opt.rays));
  std::vector<Hit> hits;
  size_t hit_count = 0;
  std::printf("scene=%s triangles=%zu build_s=%.4f rays=%zu", bench::scene_name(opt.scene).c_str(),
              scene.triangles.size(), build_s, rays.size());
  bench::time_runs(rays.size(), opt.runs, [&] { hit_count = trace_batch(bvh, rays, &hits).hits; });
  std::printf(" hit_share=%.4f nodes=%zu\n", double(hit_count) / double(rays.size()), bvh.node_count());
  return 0;
}

}  // namespace
}  // namespace ps

int main(int argc, char** argv) {
  try {
    return ps::run(argc, argv);
  } catch (const ps::InputError& e) {
    std::fprintf(stderr,
                 "bench_trace: %s\nusage: bench_trace SCENE.gltf [--rays N] [--runs K] [--split K]\n",
                 e.what());
    return 2;
  } catch (const ps::RunError& e) {
    std::fprintf(stderr, "bench_trace: %s\n", e.what());
    return 1;
  }
}
