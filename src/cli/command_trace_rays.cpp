// photonshoot trace-rays SCENE.gltf IN.rays OUT.hits: the closest hit of
// every ray, in the formats of notes/formats.md ("Rays and hits"), so faster
// implementations can check their tracing against this one.
#include <cstdio>

#include "cli/commands.h"
#include "cli/output_paths.h"
#include "geometry/bvh.h"
#include "geometry/trace_batch.h"
#include "io/rays_hits.h"
#include "scene/gltf_reader.h"
#include "scene/scene_scale.h"
#include "util/atomic_file.h"
#include "util/json_writer.h"
#include "util/timer.h"

namespace ps {

int run_trace_rays(const Args& args) {
  std::vector<NamedPath> outputs = {{"the hits file", args.positional[2]}};
  if (args.has(option::stats)) outputs.push_back({"--stats", args.text(option::stats)});
  std::vector<NamedPath> inputs = scene_inputs(args.positional[0]);
  inputs.push_back({"the rays file", args.positional[1]});
  check_outputs(inputs, outputs);
  Scene scene = read_gltf(args.positional[0], uint64_t(args.integer(option::max_triangles)));
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "%s: warning: %s\n", args.positional[0].c_str(), w.c_str());
  check_scene_scale(scene);  // beyond it, a hit's t can overflow to +inf
  std::vector<Ray> rays = read_rays(args.positional[1]);
  check_ray_origins(rays, args.positional[1]);
  Timer build_timer;
  Bvh bvh(scene.triangles, scene.degenerate, tier_of(args));
  double build_seconds = build_timer.seconds();
  std::vector<Hit> hits;
  TraceStats stats = trace_batch(bvh, rays, &hits);
  std::vector<HitRecord> records;
  records.reserve(hits.size());
  for (const Hit& hit : hits) records.push_back(to_record(hit, hit.found()));
  write_hits(args.positional[2], records);
  double mrays = stats.trace_seconds > 0 ? double(stats.rays) / stats.trace_seconds * 1e-6 : 0.0;
  std::printf("rays: %zu\nhits: %zu\nbuild_seconds: %.6f\ntrace_seconds: %.6f\nmrays_per_second: %.3f\n", stats.rays,
              stats.hits, build_seconds, stats.trace_seconds, mrays);
  if (args.has(option::stats)) {
    JsonObject o;
    o.add("rays", uint64_t(stats.rays)).add("hits", uint64_t(stats.hits)).add("triangles", uint64_t(scene.triangles.size()))
        .add("build_seconds", build_seconds).add("trace_seconds", stats.trace_seconds).add("mrays_per_second", mrays);
    write_file_atomically(args.text(option::stats), o.str() + "\n");
  }
  return 0;
}

}  // namespace ps
