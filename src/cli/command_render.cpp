// photonshoot render SCENE.gltf: read, check, build the BVH, render with
// the chosen method, write the EXR (with the run's metadata), its PNG
// preview and, if asked, the statistics and dumps.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/commands.h"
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

MethodResult render_pt(const RenderContext& ctx, const Args& args) {
  PathTracerSettings pt;
  pt.spp = int(args.integer("--spp", 1, 1 << 24));
  pt.max_depth = int(args.integer("--max-depth", 0, 1024));
  pt.seed = uint64_t(args.integer("--seed", 0, (1LL << 62)));
  pt.quiet = args.flag("--quiet");
  PathTracerStats s;
  MethodResult r;
  r.image = render_path_traced(ctx, pt, &s);
  r.counters.add("camera_rays", s.camera_rays).add("extension_rays", s.extension_rays).add("shadow_rays", s.shadow_rays);
  return r;
}

// Every SPPM parameter from the command line, checked.
SppmSettings sppm_settings_from(const Args& args) {
  SppmSettings sppm;
  sppm.photons_per_pass = args.integer("--photons", 1, 1LL << 32);
  sppm.alpha = args.real("--alpha", 1e-6, 1.0);
  sppm.max_depth = int(args.integer("--max-depth", 1, 1024));
  sppm.seed = uint64_t(args.integer("--seed", 0, (1LL << 62)));
  sppm.initial_radius = args.real("--radius", 0, 1e30);
  sppm.radius_rule = args.choice("--radius-rule", {"kz", "ppm"}) == "kz" ? RadiusRule::kz : RadiusRule::ppm;
  const std::string method = args.text("--method");
  sppm.shooting = method == "ups" ? PhotonShooting::ups : method == "rapt" ? PhotonShooting::rapt : PhotonShooting::ours;
  sppm.metropolis.exchange = args.choice("--exchange", {"paper", "mh"}) == "paper" ? ExchangeRule::paper : ExchangeRule::mh;
  sppm.metropolis.normalization = args.choice("--normalization", {"frozen", "running"}) == "frozen"
                                      ? NormalizationMode::frozen
                                      : NormalizationMode::running;
  sppm.metropolis.initial_candidates = int(args.integer("--initial-state", 1, 1 << 20));
  sppm.preprocess_passes = int(args.integer("--preprocess-passes", 0, 1 << 20));
  sppm.visibility_radius = args.real("--visibility-radius", 0, 1e30);
  sppm.maps.delta = args.real("--delta", 1e-9, 1.0);
  sppm.maps.k = args.real("--k", 0, 1e6);
  sppm.maps.median_window = int(args.integer("--median-window", 1, 99));
  if (sppm.maps.median_window % 2 == 0)
    throw InputError("--median-window: " + std::to_string(sppm.maps.median_window) + " is even; the window needs a centre pixel");
  const std::string rho_mid = args.choice("--rho-mid", {"mean", "median", "midrange"});
  sppm.maps.rho_mid = rho_mid == "mean" ? RhoMid::mean : rho_mid == "median" ? RhoMid::median : RhoMid::mid_range;
  return sppm;
}

MethodResult render_sppm(const RenderContext& ctx, const Args& args, const std::string& scene_path) {
  const SppmSettings sppm = sppm_settings_from(args);
  ProgressiveRunSettings run;
  run.iterations = args.integer("--iterations", 0, 1LL << 40);
  run.seconds = args.real("--seconds", 0, 1e9);
  if (run.iterations == 0 && run.seconds == 0)
    throw InputError("--iterations 0 needs a time limit (--seconds T > 0), or the render never ends");
  run.quiet = args.flag("--quiet");
  run.checkpoint_prefix = output_stem(args.text("--out"));
  Image reference;
  if (args.has("--reference")) {
    reference = read_exr(args.text("--reference"));
    if (reference.width != ctx.width || reference.height != ctx.height)
      throw InputError(args.text("--reference") + ": reference is " + std::to_string(reference.width) + "x" +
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
  if (args.has("--dump")) {
    const std::string dir = args.text("--dump");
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
  const std::string method = args.choice("--method", {"pt", "ups", "rapt", "ours", "eyelight"});
  const bool sppm = method == "ups" || method == "rapt" || method == "ours";
  const int width = int(args.integer("--width", 1, 16384));
  const int height = int(args.integer("--height", 1, 16384));
  const int camera_index = int(args.integer("--camera", 0, 1 << 20));
  const double exposure = args.real("--exposure", -64, 64);
  const std::string out_path = args.text("--out");
  if (out_path.empty()) throw InputError("--out: needs a file name");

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
  Timer render_timer;
  MethodResult result;
  if (method == "pt") result = render_pt(ctx, args);
  else if (sppm) result = render_sppm(ctx, args, scene_path);
  else result.image = render_eye_light(ctx);
  double render_seconds = render_timer.seconds();

  Image& image = result.image;
  image.metadata.insert(image.metadata.end(), {{"version", PHOTONSHOOT_VERSION}, {"scene", scene_path},
                                               {"render_seconds", std::to_string(render_seconds)}});
  for (const auto& [name, value] : args.values) image.metadata.emplace_back(name.substr(2), value);
  write_exr(out_path, image);
  std::string png_path = preview_path_for(out_path);
  write_png_preview(png_path, image, exposure);

  if (args.has("--stats")) {
    JsonObject params;
    for (const auto& [name, value] : args.values) params.add(name.substr(2), value);
    result.counters.add("triangles", uint64_t(scene.triangles.size()))
        .add("bvh_nodes", uint64_t(bvh.node_count()))
        .add("emitting_triangles", uint64_t(emitters.triangle.size()));
    result.timings.add("bvh_build_seconds", build_seconds).add("render_seconds", render_seconds)
        .add("total_seconds", total.seconds()).add("peak_memory_mib", peak_memory_mib());
    JsonObject stats;
    stats.add("version", PHOTONSHOOT_VERSION).add("scene", scene_path).add("method", method)
        .add("parameters", params).add("counters", result.counters).add("timings", result.timings);
    make_parent_directory(args.text("--stats"));
    write_text_file(args.text("--stats"), stats.str());
  }
  std::printf("wrote %s and %s (%dx%d, %s, %.2f s)\n", out_path.c_str(), png_path.c_str(), width, height, method.c_str(),
              render_seconds);
  return 0;
}

}  // namespace ps
