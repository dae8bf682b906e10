// photonshoot render SCENE.gltf: read, check, build the BVH, render with
// the chosen method, write the EXR (with the run's metadata), its PNG
// preview and, if asked, the statistics and dumps.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/commands.h"
#include "cli/variant.h"
#include "geometry/bvh.h"
#include "image/exr_io.h"
#include "image/png_preview.h"
#include "maps/map_dump.h"
#include "render/eyelight.h"
#include "render/pt/path_tracer.h"
#include "scene/emitters.h"
#include "scene/gltf_reader.h"
#include "sppm/progressive_run.h"
#include "sppm/sppm_dump.h"
#include "sppm/sppm_renderer.h"
#include "util/error.h"
#include "util/json_writer.h"
#include "util/memory.h"
#include "util/timer.h"

namespace ps {

namespace {

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text << "\n";
  if (!out) throw RunError(path + ": cannot write file");
}

void make_parent_directory(const std::string& path) {
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) throw RunError(parent.string() + ": cannot create directory: " + ec.message());
}

// "out/cornell.exr" -> "out/cornell": where the run's side files go.
std::string output_stem(const std::string& out_path) {
  std::filesystem::path p(out_path);
  return (p.parent_path() / p.stem()).string();
}

struct MethodResult {
  Image image;
  JsonObject counters;
  JsonObject timings;
};

// What pt and the SPPM methods share, read once.
struct PathOptions {
  uint64_t seed;
  int max_depth;
  bool quiet;
};

PathOptions path_options_from(const Args& args) {
  return {uint64_t(args.integer(option::seed)), int(args.integer(option::max_depth)), args.flag(option::quiet)};
}

MethodResult render_pt(const RenderContext& ctx, const Args& args, const PathOptions& path) {
  PathTracerSettings pt;
  pt.spp = int(args.integer(option::spp));
  pt.max_depth = path.max_depth;
  pt.seed = path.seed;
  pt.quiet = path.quiet;
  PathTracerStats s;
  MethodResult r;
  r.image = render_path_traced(ctx, pt, &s);
  r.counters.add("camera_rays", s.camera_rays).add("extension_rays", s.extension_rays).add("shadow_rays", s.shadow_rays);
  return r;
}

// Every SPPM parameter the method reads from the command line (checked
// against the table by parse_args); the others keep the table's defaults.
SppmSettings sppm_settings_from(const Args& args, const PathOptions& path) {
  SppmSettings sppm;
  sppm.photons_per_pass = args.integer(option::photons);
  sppm.alpha = args.real(option::alpha);
  sppm.max_depth = path.max_depth;
  sppm.seed = path.seed;
  sppm.initial_radius = args.real(option::radius);
  sppm.radius_rule = args.choice<RadiusRule>(option::radius_rule);
  sppm.visibility_radius = args.real(option::visibility_radius);
  sppm.shooting = args.method == kUps ? PhotonShooting::ups : args.method == kRapt ? PhotonShooting::rapt : PhotonShooting::ours;
  if (args.method & kChainMethods) {
    sppm.metropolis.exchange = args.choice<ExchangeRule>(option::exchange);
    sppm.metropolis.initial_candidates = int(args.integer(option::initial_state));
  }
  if (args.method == kRapt) sppm.metropolis.rapt_share = args.choice<RaptShare>(option::rapt_share);
  if (args.method == kOurs) {
    sppm.metropolis.normalization = args.choice<NormalizationMode>(option::normalization);
    sppm.preprocess_passes = int(args.integer(option::preprocess_passes));
    sppm.maps.delta = args.real(option::delta);
    sppm.maps.k = args.real(option::k);
    sppm.maps.median_window = int(args.integer(option::median_window));
    sppm.maps.rho_mid = args.choice<RhoMid>(option::rho_mid);
  }
  return sppm;
}

MethodResult render_sppm(const RenderContext& ctx, const Args& args, const PathOptions& path,
                         const std::string& scene_path) {
  const SppmSettings sppm = sppm_settings_from(args, path);
  ProgressiveRunSettings run;
  run.iterations = args.integer(option::iterations);
  run.seconds = args.real(option::seconds);
  if (run.iterations == 0 && run.seconds == 0)
    throw InputError("--iterations 0 needs a time limit (--seconds T > 0), or the render never ends");
  run.quiet = path.quiet;
  run.checkpoint_prefix = output_stem(args.text(option::out));
  Image reference;
  if (args.has(option::reference)) {
    reference = read_exr(args.text(option::reference));
    if (reference.width != ctx.width || reference.height != ctx.height)
      throw InputError(args.text(option::reference) + ": reference is " + std::to_string(reference.width) + "x" +
                       std::to_string(reference.height) + ", the render " + std::to_string(ctx.width) + "x" +
                       std::to_string(ctx.height));
    run.reference = &reference;
  }

  SppmRenderer renderer(ctx, sppm);
  try {
    run_progressive(renderer, run);
  } catch (const InputError& e) {  // the first iteration's R_0 needs visible surfaces
    throw InputError(scene_path + ": " + e.what());
  }
  for (const std::string& w : renderer.warnings()) std::fprintf(stderr, "%s: warning: %s\n", scene_path.c_str(), w.c_str());
  if (args.has(option::dump)) {
    const std::string dir = args.text(option::dump);
    dump_sppm_state(renderer, ctx.width, ctx.height, dir);
    if (renderer.maps()) dump_importance_maps(*renderer.maps(), dir);
    dump_photon_distribution(renderer.photons_per_pixel(), ctx.width, ctx.height, dir + "/photon_distribution");
  }

  MethodResult r;
  r.image = renderer.image();
  add_counters(renderer, &r.counters);
  add_timings(renderer.stats().timings, &r.timings);
  r.image.metadata = {{"iterations_run", std::to_string(renderer.iterations())},
                      {"photon_paths", std::to_string(renderer.photon_paths())},
                      {"initial_radius", std::to_string(renderer.initial_radius())}};
  return r;
}

}  // namespace

int run_render(const Args& args) {
  const std::string& scene_path = args.positional[0];
  const std::string method = args.text(option::method);
  const int width = int(args.integer(option::width));
  const int height = int(args.integer(option::height));
  const int camera_index = int(args.integer(option::camera));
  const double exposure = args.real(option::exposure);
  const std::string out_path = args.text(option::out);
  if (out_path.empty()) throw InputError("--out: needs a file name");
  const std::string variant = run_variant(args);
  const std::string note = bias_note(args);

  Timer total;
  Scene scene = read_gltf(scene_path);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "%s: warning: %s\n", scene_path.c_str(), w.c_str());
  check_renderable(scene, camera_index);

  Timer build_timer;
  Bvh bvh(scene.triangles, scene.degenerate);
  double build_seconds = build_timer.seconds();
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, scene.cameras[size_t(camera_index)], width, height};

  make_parent_directory(out_path);
  // A warning, not progress: --quiet keeps it.
  if (!note.empty()) std::fprintf(stderr, "photonshoot: %s\n", note.c_str());
  Timer render_timer;
  MethodResult result;
  if (args.method == kEyelight) {
    result.image = render_eye_light(ctx);
  } else {
    const PathOptions path = path_options_from(args);
    result = args.method == kPt ? render_pt(ctx, args, path) : render_sppm(ctx, args, path, scene_path);
  }
  double render_seconds = render_timer.seconds();

  Image& image = result.image;
  image.metadata.insert(image.metadata.end(), {{"version", PHOTONSHOOT_VERSION}, {"scene", scene_path},
                                               {"render_seconds", std::to_string(render_seconds)}});
  if (!variant.empty()) image.metadata.emplace_back("variant", variant);
  for (const auto& [name, value] : args.values) image.metadata.emplace_back(name.substr(2), value);
  write_exr(out_path, image);
  std::string png_path = preview_path_for(out_path);
  write_png_preview(png_path, image, exposure);

  if (args.has(option::stats)) {
    JsonObject params;
    for (const auto& [name, value] : args.values) params.add(name.substr(2), value);
    result.counters.add("triangles", uint64_t(scene.triangles.size()))
        .add("bvh_nodes", uint64_t(bvh.node_count()))
        .add("emitting_triangles", uint64_t(emitters.triangle.size()));
    result.timings.add("bvh_build_seconds", build_seconds).add("render_seconds", render_seconds)
        .add("total_seconds", total.seconds()).add("peak_memory_mib", peak_memory_mib());
    JsonObject stats;
    stats.add("version", PHOTONSHOOT_VERSION).add("scene", scene_path).add("method", method);
    if (!variant.empty()) stats.add("variant", variant);
    stats.add("parameters", params).add("counters", result.counters).add("timings", result.timings);
    make_parent_directory(args.text(option::stats));
    write_text_file(args.text(option::stats), stats.str());
  }
  std::printf("wrote %s and %s (%dx%d, %s, %.2f s)\n", out_path.c_str(), png_path.c_str(), width, height, method.c_str(),
              render_seconds);
  return 0;
}

}  // namespace ps
