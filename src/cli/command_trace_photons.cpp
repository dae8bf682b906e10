// photonshoot trace-photons SCENE.gltf IN.u OUT.photons: every photon path
// of IN.u's primary-sample vectors (sppm/photon_path.h) traced, its deposits
// written to OUT.photons, in the formats of notes/formats.md ("Photon
// paths"), so faster implementations can check their photon tracing
// against this one. With --write-u N, IN.u is written first, with the
// vectors of the first N paths of UPS pass --pass of --seed (the same
// generator the pass draws from, sppm/uniform_photon_pass.h). --stats
// FILE.json counts which branch every event took (notes/formats.md,
// "Photon path branches").
#include <cstdio>
#include <type_traits>

#include "cli/commands.h"
#include "cli/output_paths.h"
#include "geometry/bvh.h"
#include "io/photon_paths.h"
#include "scene/emitters.h"
#include "scene/gltf_reader.h"
#include "scene/scene_scale.h"
#include "sppm/photon_path.h"
#include "sppm/uniform_photon_pass.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_writer.h"
#include "util/timer.h"

namespace ps {

static_assert(std::is_same_v<Real, float>, "the .u file holds float32, the numbers a photon path reads");

namespace {

// The vectors of the first `paths` paths of UPS pass `pass` of `seed`.
PrimarySamples uniform_pass_samples(uint64_t seed, int64_t pass, uint64_t paths, int max_depth) {
  PrimarySamples s;
  s.dimension = uint32_t(photon_path_dimension(max_depth));
  s.paths = paths;
  s.u.reserve(size_t(paths) * s.dimension);
  Rng rng = uniform_pass_rng(seed, pass);
  std::vector<Real> u(s.dimension);
  for (uint64_t k = 0; k < paths; ++k) {
    draw_uniform_path(&rng, &u);
    s.u.insert(s.u.end(), u.begin(), u.end());
  }
  return s;
}

PhotonDepositRecord to_record(uint64_t path, const PhotonDeposit& d) {
  return PhotonDepositRecord{path, d.bounce, d.triangle, d.p, d.wi, d.flux, d.shading};
}

}  // namespace

int run_trace_photons(const Args& args) {
  const std::string& scene_path = args.positional[0];
  const std::string& u_path = args.positional[1];
  const std::string& out_path = args.positional[2];
  const int64_t write_u = args.integer(option::write_u);
  const uint64_t seed = uint64_t(args.integer(option::seed));
  const int64_t pass = args.integer(option::pass);
  const int max_depth = int(args.integer(option::max_depth));
  if (write_u == 0 && (args.given(option::seed) || args.given(option::pass)))
    throw InputError("--seed and --pass choose the UPS pass of --write-u; without it they would be ignored");

  std::vector<NamedPath> outputs = {{"the photons file", out_path}};
  if (args.has(option::stats)) outputs.push_back({"--stats", args.text(option::stats)});
  std::vector<NamedPath> inputs = scene_inputs(scene_path);
  (write_u > 0 ? outputs : inputs).push_back({"the primary-sample file", u_path});
  check_outputs(inputs, outputs);
  Scene scene = read_gltf(scene_path, uint64_t(args.integer(option::max_triangles)));
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "%s: warning: %s\n", scene_path.c_str(), w.c_str());
  check_scene_scale(scene);
  check_emitters(scene);  // a photon path starts on one
  EmitterTable emitters = build_emitter_table(scene);

  PrimarySamples samples;
  if (write_u > 0) {
    samples = uniform_pass_samples(seed, pass, uint64_t(write_u), max_depth);
    write_primary_samples(u_path, samples);
  } else {
    samples = read_primary_samples(u_path);
    if (samples.dimension != uint32_t(photon_path_dimension(max_depth)))
      throw InputError(u_path + ": holds " + std::to_string(samples.dimension) + " numbers per path, but --max-depth " +
                       std::to_string(max_depth) + " reads 5 + 4 x " + std::to_string(max_depth) + " = " +
                       std::to_string(photon_path_dimension(max_depth)));
  }

  Bvh bvh(scene.triangles, scene.degenerate, tier_of(args));
  const Camera no_camera;  // photon paths never read it
  const RenderContext ctx{scene, bvh, emitters, no_camera, 1, 1};
  PhotonDeposits out;
  out.max_depth = uint32_t(max_depth);
  out.paths = samples.paths;
  uint64_t rays = 0;
  PhotonPath path;
  // --stats: every event's branch counted (the same paths, bit for bit).
  PhotonPathCounters counters;
  PhotonPathCounters* counting = args.has(option::stats) ? &counters : nullptr;
  Timer timer;
  for (uint64_t k = 0; k < samples.paths; ++k) {
    const Real* u = samples.u.data() + k * samples.dimension;
    if (counting)
      trace_photon_path(ctx, u, max_depth, &path, counting);
    else
      trace_photon_path(ctx, u, max_depth, &path);
    rays += uint64_t(path.segments);
    for (const PhotonDeposit& d : path.deposits) out.deposits.push_back(to_record(k, d));
  }
  const double seconds = timer.seconds();
  write_photon_deposits(out_path, out);
  std::printf("paths: %llu\ndeposits: %zu\nrays: %llu\ntrace_seconds: %.6f\n", (unsigned long long)out.paths,
              out.deposits.size(), (unsigned long long)rays, seconds);
  if (counting) {
    JsonObject branches;
    for (size_t b = 0; b < kPhotonBranches; ++b) branches.add(kPhotonBranchNames[b], counters.branch[b]);
    JsonObject o;
    o.add("paths", out.paths).add("deposits", uint64_t(out.deposits.size())).add("rays", rays)
        .add("max_depth", max_depth).add("triangles", uint64_t(scene.triangles.size()))
        .add("trace_seconds", seconds).add("branches", branches);
    write_file_atomically(args.text(option::stats), o.str() + "\n");
  }
  return 0;
}

}  // namespace ps
