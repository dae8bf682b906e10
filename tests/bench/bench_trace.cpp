// bench_trace SCENE.gltf [--rays N] [--runs K] [--subdivide-to T]
//
// Closest-hit throughput of the BVH on one scene, single-threaded. The rays
// are made deterministically (fixed seed): half are camera rays through
// random positions of a 640x480 image of the scene's first camera, half
// leave uniformly chosen points of the surfaces (triangles chosen by area)
// on their front side, cosine distributed, as diffuse bounces do. With no
// camera all rays are of the second kind. --subdivide-to splits every
// triangle into four at its edge midpoints until there are at least T,
// to bench a large scene from a small file. Prints one line:
//   scene=<name> triangles=<n> build_s=<x> rays=<N> mrays_per_s_median=<x>
//   mrays_per_s_runs=<a,b,...> hit_share=<x>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "geometry/bvh.h"
#include "geometry/spawn.h"
#include "geometry/trace_batch.h"
#include "geometry/triangle_intersect.h"
#include "geometry/triangle_sampling.h"
#include "math/rng.h"
#include "math/sampling.h"
#include "scene/camera.h"
#include "scene/gltf_reader.h"
#include "util/error.h"

namespace ps {
namespace {

constexpr uint64_t kSeed = 20240601;
constexpr int kImageWidth = 640;
constexpr int kImageHeight = 480;

struct Options {
  std::string scene;
  long rays = 1000000;
  long runs = 5;
  long subdivide_to = 0;
};

long parse_count(const std::string& flag, const char* value, long min) {
  char* end = nullptr;
  long v = std::strtol(value, &end, 10);
  if (end == value || *end != '\0' || v < min) {
    throw InputError(flag + ": expected an integer >= " + std::to_string(min) + ", got '" + value + "'");
  }
  return v;
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    bool has_value = i + 1 < argc;
    if ((a == "--rays" || a == "--runs" || a == "--subdivide-to") && !has_value) {
      throw InputError(a + ": missing value");
    }
    if (a == "--rays") {
      o.rays = parse_count(a, argv[++i], 1);
    } else if (a == "--runs") {
      o.runs = parse_count(a, argv[++i], 1);
    } else if (a == "--subdivide-to") {
      o.subdivide_to = parse_count(a, argv[++i], 0);
    } else if (!a.empty() && a[0] != '-' && o.scene.empty()) {
      o.scene = a;
    } else {
      throw InputError("unexpected argument '" + a + "'");
    }
  }
  if (o.scene.empty()) throw InputError("no scene given");
  return o;
}

bool traceable(const Scene& s, size_t t) {
  return !(t < s.degenerate.size() && s.degenerate[t]) && has_unit_normal(s.triangles[t]);
}

// One 1 -> 4 midpoint split of every triangle; children keep the material.
void subdivide(Scene* s) {
  Scene out = *s;
  out.triangles.clear();
  out.material_of.clear();
  out.degenerate.clear();
  for (size_t t = 0; t < s->triangles.size(); ++t) {
    const auto& p = s->triangles[t].p;
    Vec3 m01 = (p[0] + p[1]) * Real(0.5), m12 = (p[1] + p[2]) * Real(0.5), m20 = (p[2] + p[0]) * Real(0.5);
    const Triangle children[4] = {{{p[0], m01, m20}}, {{m01, p[1], m12}}, {{m20, m12, p[2]}}, {{m01, m12, m20}}};
    bool parent_degenerate = t < s->degenerate.size() && s->degenerate[t];
    for (const Triangle& c : children) {
      out.triangles.push_back(c);
      out.material_of.push_back(t < s->material_of.size() ? s->material_of[t] : 0);
      out.degenerate.push_back(parent_degenerate || triangle_area(c) == 0 ? 1 : 0);
    }
  }
  *s = std::move(out);
}

std::vector<Ray> make_rays(const Scene& scene, size_t count) {
  // Triangles by area: the cumulative areas, searched with a uniform number.
  std::vector<uint32_t> candidates;
  std::vector<double> cumulative;
  double total = 0;
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    if (!traceable(scene, t)) continue;
    total += double(triangle_area(scene.triangles[t]));
    candidates.push_back(uint32_t(t));
    cumulative.push_back(total);
  }
  bool has_camera = !scene.cameras.empty();
  bool has_surface = total > 0;
  if (!has_camera && !has_surface) throw InputError(scene.path + ": no camera and no surface to shoot rays from");

  Rng rng(kSeed);
  std::vector<Ray> rays;
  rays.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    bool camera_ray_now = has_camera && (!has_surface || i % 2 == 0);
    if (camera_ray_now) {
      Real px = rng.uniform() * Real(kImageWidth), py = rng.uniform() * Real(kImageHeight);
      rays.push_back(camera_ray(scene.cameras[0], kImageWidth, kImageHeight, px, py));
      continue;
    }
    double u = rng.uniform_double() * total;
    size_t k = size_t(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
    uint32_t t = candidates[std::min(k, candidates.size() - 1)];
    Real u1 = rng.uniform(), u2 = rng.uniform();
    Hit from = sample_point_on_triangle(scene.triangles[t], int32_t(t), u1, u2);
    Vec3 local = sample_cosine_hemisphere(rng.uniform(), rng.uniform());
    rays.push_back(spawn_ray(from, Frame(from.ng).to_world(local)));
  }
  return rays;
}

std::string scene_name(const std::string& path) {
  size_t slash = path.find_last_of('/');
  std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = file.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? file : file.substr(0, dot);
}

int run(int argc, char** argv) {
  Options opt = parse_options(argc, argv);
  Scene scene = read_gltf(opt.scene);
  while (!scene.triangles.empty() && scene.triangles.size() < size_t(opt.subdivide_to)) subdivide(&scene);

  auto build_start = std::chrono::steady_clock::now();
  Bvh bvh(scene.triangles, scene.degenerate);
  double build_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();

  std::vector<Ray> rays = make_rays(scene, size_t(opt.rays));
  std::vector<Hit> hits;
  std::vector<double> mrays;
  size_t hit_count = 0;
  for (long r = 0; r < opt.runs; ++r) {
    TraceStats stats = trace_batch(bvh, rays, &hits);
    // A run too short for the clock to see counts as one nanosecond.
    mrays.push_back(double(stats.rays) / std::max(stats.trace_seconds, 1e-9) * 1e-6);
    hit_count = stats.hits;
  }
  std::vector<double> sorted = mrays;
  std::sort(sorted.begin(), sorted.end());
  size_t n = sorted.size();
  double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  std::string runs;
  for (size_t i = 0; i < mrays.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.3f", i ? "," : "", mrays[i]);
    runs += buf;
  }
  std::printf("scene=%s triangles=%zu build_s=%.4f rays=%zu mrays_per_s_median=%.3f mrays_per_s_runs=%s hit_share=%.4f\n",
              scene_name(opt.scene).c_str(), scene.triangles.size(), build_s, rays.size(), median, runs.c_str(),
              double(hit_count) / double(rays.size()));
  return 0;
}

}  // namespace
}  // namespace ps

int main(int argc, char** argv) {
  try {
    return ps::run(argc, argv);
  } catch (const ps::InputError& e) {
    std::fprintf(stderr, "bench_trace: %s\nusage: bench_trace SCENE.gltf [--rays N] [--runs K] [--subdivide-to T]\n",
                 e.what());
    return 2;
  } catch (const ps::RunError& e) {
    std::fprintf(stderr, "bench_trace: %s\n", e.what());
    return 1;
  }
}
