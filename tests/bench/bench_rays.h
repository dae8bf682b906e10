// What bench_trace and bench_embree share: the options, the scene (split
// into more triangles on request), the deterministic rays, CPU seconds and
// the median of the runs. Both programs trace the very same rays.
#pragma once

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "geometry/spawn.h"
#include "geometry/triangle_intersect.h"
#include "geometry/triangle_sampling.h"
#include "math/rng.h"
#include "math/sampling.h"
#include "scene/camera.h"
#include "scene/gltf_reader.h"
#include "util/error.h"

namespace ps::bench {

constexpr uint64_t kSeed = 20240601;
constexpr int kImageWidth = 640;
constexpr int kImageHeight = 480;

struct Options {
  std::string scene;
  long rays = 1000000;
  long runs = 5;
  long split = 1;
};

inline long parse_count(const std::string& flag, const char* value, long min) {
  char* end = nullptr;
  long v = std::strtol(value, &end, 10);
  if (end == value || *end != '\0' || v < min) {
    throw InputError(flag + ": expected an integer >= " + std::to_string(min) + ", got '" + value + "'");
  }
  return v;
}

inline Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    bool has_value = i + 1 < argc;
    if ((a == "--rays" || a == "--runs" || a == "--split") && !has_value) {
      throw InputError(a + ": missing value");
    }
    if (a == "--rays") {
      o.rays = parse_count(a, argv[++i], 1);
    } else if (a == "--runs") {
      o.runs = parse_count(a, argv[++i], 1);
    } else if (a == "--split") {
      o.split = parse_count(a, argv[++i], 1);
    } else if (!a.empty() && a[0] != '-' && o.scene.empty()) {
      o.scene = a;
    } else {
      throw InputError("unexpected argument '" + a + "'");
    }
  }
  if (o.scene.empty()) throw InputError("no scene given");
  return o;
}

inline bool traceable(const Scene& s, size_t t) {
  return !(t < s.degenerate.size() && s.degenerate[t]) && has_unit_normal(s.triangles[t]);
}

// Every triangle split into k x k: the points p0 + (i e1 + j e2) / k with
// e1 = p1 - p0, e2 = p2 - p0 span k^2 children (k (k + 1) / 2 upright,
// k (k - 1) / 2 inverted); children keep the material.
inline void split(Scene* s, long k) {
  if (k <= 1) return;
  Scene out = *s;
  out.triangles.clear();
  out.material_of.clear();
  out.degenerate.clear();
  for (size_t t = 0; t < s->triangles.size(); ++t) {
    const auto& p = s->triangles[t].p;
    auto at = [&](long i, long j) {
      Real a = Real(i) / Real(k), b = Real(j) / Real(k);
      return p[0] + (p[1] - p[0]) * a + (p[2] - p[0]) * b;
    };
    bool parent_degenerate = t < s->degenerate.size() && s->degenerate[t];
    auto add = [&](const Triangle& c) {
      out.triangles.push_back(c);
      out.material_of.push_back(t < s->material_of.size() ? s->material_of[t] : 0);
      out.degenerate.push_back(parent_degenerate || triangle_area(c) == 0 ? 1 : 0);
    };
    for (long i = 0; i < k; ++i) {
      for (long j = 0; i + j < k; ++j) {
        add({{at(i, j), at(i + 1, j), at(i, j + 1)}});
        if (i + j + 1 < k) add({{at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}});
      }
    }
  }
  *s = std::move(out);
}

inline Scene load_scene(const Options& opt) {
  Scene scene = read_gltf(opt.scene);
  split(&scene, opt.split);
  return scene;
}

inline std::vector<Ray> make_rays(const Scene& scene, size_t count) {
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

inline std::string scene_name(const std::string& path) {
  size_t slash = path.find_last_of('/');
  std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = file.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? file : file.substr(0, dot);
}

// CPU seconds of this process (single-threaded: of the tracing thread).
inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Runs trace() `runs` times and prints the figures of one line's tail:
//   mrays_per_s_median=<x> mrays_per_s_runs=<a,b,...>
template <class Trace>
void time_runs(size_t rays, long runs, Trace trace) {
  std::vector<double> mrays;
  for (long r = 0; r < runs; ++r) {
    double start = cpu_seconds();
    trace();
    // A run too short for the clock to see counts as one nanosecond.
    mrays.push_back(double(rays) / std::max(cpu_seconds() - start, 1e-9) * 1e-6);
  }
  std::vector<double> sorted = mrays;
  std::sort(sorted.begin(), sorted.end());
  size_t n = sorted.size();
  double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  std::printf(" mrays_per_s_median=%.3f mrays_per_s_runs=", median);
  for (size_t i = 0; i < mrays.size(); ++i) std::printf("%s%.3f", i ? "," : "", mrays[i]);
}

}  // namespace ps::bench
