// photonshoot render SCENE.gltf: read, check, build the BVH, render with
// the chosen method, write the EXR (with the run's metadata), its PNG
// preview and, if asked, the statistics and dumps.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/output_paths.h"
#include "cli/variant.h"
#include "geometry/bvh.h"
#include "image/convergence_csv.h"
#include "image/exr_io.h"
#include "image/png_preview.h"
#include "render/eyelight.h"
#include "render/pt/path_tracer.h"
#include "render/pt/path_tracing_rounds.h"
#include "scene/emitters.h"
#include "scene/gltf_reader.h"
#include "sppm/progressive_run.h"
#include "sppm/sppm_dump.h"
#include "sppm/sppm_renderer.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/exact_text.h"
#include "util/interrupt.h"
#include "util/json_writer.h"
#include "util/late_failures.h"
#include "util/memory.h"
#include "util/timer.h"

namespace ps {

namespace {

// "out/cornell.exr" -> "out/cornell": where the run's side files go.
std::string output_stem(const std::string& out_path) {
  std::filesystem::path p(out_path);
  return (p.parent_path() / p.stem()).string();
}

struct MethodResult {
  Image image;
  JsonObject counters;
  JsonObject timings;
  std::unique_ptr<SppmRenderer> sppm;  // the SPPM methods: kept for --dump
  std::string stage;                   // what made the image, for a non-finite pixel's message
};

// The files a render writes, checked before it starts (notes/formats.md,
// "Outputs"): every one the run may write, the checkpoints up to its last
// iteration and the dumps' files by name; those of --dump-every as the
// numbered directories they go in.
struct RenderFiles {
  std::string out, png, stats, dump;
};

RenderFiles check_render_files(const Args& args, const std::string& scene_path) {
  RenderFiles f;
  f.out = args.text(option::out);
  if (f.out.empty()) throw InputError("--out: needs a file name");
  if (!has_exr_extension(f.out))
    throw InputError(f.out + ": --out must name an .exr file (the PNG preview is written beside it)");
  f.png = preview_path_for(f.out);
  const bool sppm = args.method & kSppmMethods;
  // Under a time budget (--iterations 0) there is no last iteration.
  const int64_t last = sppm && args.integer(option::iterations) > 0 ? args.integer(option::iterations) : INT64_MAX;
  std::vector<NamedPath> inputs = scene_inputs(scene_path);
  std::vector<NamedPath> outputs = {{"--out", f.out}, {"the PNG preview of --out", f.png}};
  if ((args.method & kTracingMethods) && args.has(option::reference)) {
    inputs.push_back({"--reference", args.text(option::reference)});
    outputs.push_back({"the convergence CSV of --reference", output_stem(f.out) + ".convergence.csv"});
    for (int64_t i = 1; sppm && i <= last; i *= 2) {  // is_checkpoint: 1, 2, 4, ...
      outputs.push_back({"a checkpoint of --reference", checkpoint_path(output_stem(f.out), i)});
      if (i > last / 2) break;
    }
  }
  if (sppm && args.has(option::dump)) f.dump = args.text(option::dump);
  const int64_t every = sppm ? args.integer(option::dump_every) : 0;
  if (every > 0 && f.dump.empty())
    throw InputError("--dump-every " + std::to_string(every) + " needs --dump DIR (where the dumps go)");
  if (args.has(option::stats)) {
    f.stats = args.text(option::stats);
    outputs.push_back({"--stats", f.stats});
  }
  std::vector<NamedPath> directories;
  std::vector<NumberedOutputs> numbered;
  if (!f.dump.empty()) {
    const std::vector<std::string> names = sppm_dump_names(args.method & kChainMethods, args.method == kOurs);
    for (const std::string& name : names) outputs.push_back({"a file of --dump", f.dump + "/" + name});
    directories.push_back({"--dump", f.dump});
    if (every > 0)
      numbered.push_back({"a file of --dump-every " + std::to_string(every), f.dump, names, [every, last](const std::string& sub) {
                            const int64_t i = dump_dir_iteration(sub);
                            return i > 0 && i % every == 0 && i <= last;
                          }});
  }
  check_outputs(inputs, outputs, directories, numbered);
  return f;
}

// What pt and the SPPM methods share, read once.
struct PathOptions {
  uint64_t seed;
  int max_depth;
  bool quiet;
};

PathOptions path_options_from(const Args& args) {
  return {uint64_t(args.integer(option::seed)), int(args.integer(option::max_depth)), args.flag(option::quiet)};
}

// --reference: the image the convergence CSV is measured against, as large as the render.
bool read_reference(const Args& args, const RenderContext& ctx, Image* reference) {
  if (!args.has(option::reference)) return false;
  const std::string& reference_path = args.text(option::reference);
  *reference = read_exr(reference_path);
  if (reference->width != ctx.width || reference->height != ctx.height)
    throw InputError(reference_path + ": reference is " + std::to_string(reference->width) + "x" +
                     std::to_string(reference->height) + ", the render " + std::to_string(ctx.width) + "x" +
                     std::to_string(ctx.height));
  const std::string bad = first_non_finite_pixel(*reference);
  if (!bad.empty()) throw InputError(reference_path + ": --reference " + bad + "; errors against it would be NaN");
  return true;
}

// Rounds of --spp paths per pixel, one without --seconds (render/pt/path_tracing_rounds.h).
MethodResult render_pt(const RenderContext& ctx, const Args& args, const PathOptions& path, LateFailures& late) {
  PathTracerSettings pt;
  pt.spp = int(args.integer(option::spp));
  pt.max_depth = path.max_depth;
  pt.seed = path.seed;
  pt.quiet = path.quiet;
  PathTracingRounds run;
  run.seconds = args.real(option::seconds);
  Image reference;
  std::unique_ptr<ConvergenceCsv> convergence;
  if (read_reference(args, ctx, &reference))
    convergence = std::make_unique<ConvergenceCsv>(output_stem(args.text(option::out)) + ".convergence.csv", reference, late);
  run.convergence = convergence.get();
  PathTracerStats s;
  MethodResult r;
  int64_t rounds = 0;
  double seconds = 0;
  r.image = render_path_traced_rounds(ctx, pt, run, &s, &rounds, &seconds);
  r.stage = "path tracing";
  r.counters.add("iterations", uint64_t(rounds)).add("paths_per_pixel", uint64_t(rounds) * uint64_t(pt.spp));
  r.counters.add("camera_rays", s.camera_rays).add("extension_rays", s.extension_rays).add("shadow_rays", s.shadow_rays);
  r.image.metadata.insert(r.image.metadata.begin(), {{"iterations_run", std::to_string(rounds)},
                                                     {"paths_per_pixel", std::to_string(rounds * pt.spp)}});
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
                         const std::string& scene_path, LateFailures& late) {
  const SppmSettings sppm = sppm_settings_from(args, path);
  ProgressiveRunSettings run;
  run.iterations = args.integer(option::iterations);
  run.seconds = args.real(option::seconds);
  if (run.iterations == 0 && run.seconds == 0)
    throw InputError("--iterations 0 needs a time limit (--seconds T > 0), or the render never ends");
  run.quiet = path.quiet;
  run.checkpoint_prefix = output_stem(args.text(option::out));
  run.dump_every = args.integer(option::dump_every);
  if (args.has(option::dump)) run.dump_dir = args.text(option::dump);
  Image reference;
  std::unique_ptr<ConvergenceCsv> convergence;
  if (read_reference(args, ctx, &reference))
    convergence = std::make_unique<ConvergenceCsv>(run.checkpoint_prefix + ".convergence.csv", reference, late);
  run.convergence = convergence.get();

  MethodResult r;
  r.sppm = std::make_unique<SppmRenderer>(ctx, sppm);
  SppmRenderer& renderer = *r.sppm;
  catch_interrupts();  // SIGINT, SIGTERM: stop after this iteration, write what is done
  run_progressive(renderer, run, late);
  for (const std::string& w : renderer.warnings()) std::fprintf(stderr, "%s: warning: %s\n", scene_path.c_str(), w.c_str());

  r.image = renderer.image();
  r.stage = "the SPPM radiance estimate (converted to float)";
  add_counters(renderer, &r.counters);
  add_timings(renderer.stats().timings, &r.timings);
  r.image.metadata = {{"iterations_run", std::to_string(renderer.iterations())},
                      {"photon_paths", std::to_string(renderer.photon_paths())},
                      {"initial_radius", exact_text(renderer.initial_radius())}};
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
  const RenderFiles files = check_render_files(args, scene_path);
  const std::string variant = run_variant(args);
  const std::string note = bias_note(args);

  Timer total;
  Scene scene = read_gltf(scene_path, uint64_t(args.integer(option::max_triangles)));
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "%s: warning: %s\n", scene_path.c_str(), w.c_str());
  check_renderable(scene, camera_index);

  Timer build_timer;
  Bvh bvh(scene.triangles, scene.degenerate, tier_of(args));
  double build_seconds = build_timer.seconds();
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, scene.cameras[size_t(camera_index)], width, height};

  // A warning, not progress: --quiet keeps it.
  if (!note.empty()) std::fprintf(stderr, "photonshoot: %s\n", note.c_str());
  Timer render_timer;
  LateFailures late;  // what fails once the render started: reported after its image
  MethodResult result;
  if (args.method == kEyelight) {
    result.image = render_eye_light(ctx);
    result.stage = "the eye-light preview";
  } else {
    const PathOptions path = path_options_from(args);
    result = args.method == kPt ? render_pt(ctx, args, path, late) : render_sppm(ctx, args, path, scene_path, late);
  }
  double render_seconds = render_timer.seconds();

  Image& image = result.image;
  const std::string bad = first_non_finite_pixel(image);
  if (!bad.empty()) throw RunError(scene_path + ": " + bad + " after " + result.stage + "; nothing written");
  const int signal = interrupt_signal();
  if (signal) image.metadata.emplace_back("interrupted", interrupt_name(signal));
  image.metadata.insert(image.metadata.end(), {{"version", PHOTONSHOOT_VERSION}, {"scene", scene_path},
                                               {"render_seconds", std::to_string(render_seconds)}});
  if (!variant.empty()) image.metadata.emplace_back("variant", variant);
  for (const auto& [name, value] : args.values) image.metadata.emplace_back(name.substr(2), value);
  // The image first: what fails after it (its preview, the statistics, the
  // dumps) costs only itself, and is reported once everything else is
  // written (notes/formats.md, "Outputs").
  write_exr(files.out, image);
  late.attempt([&] { write_png_preview(files.png, image, exposure); });

  if (!files.stats.empty()) {
    JsonObject params;
    for (const auto& [name, value] : args.values) params.add(name.substr(2), value);
    result.counters.add("triangles", uint64_t(scene.triangles.size()))
        .add("bvh_nodes", uint64_t(bvh.node_count()))
        .add("emitting_triangles", uint64_t(emitters.triangle.size()));
    result.timings.add("bvh_build_seconds", build_seconds).add("render_seconds", render_seconds)
        .add("total_seconds", total.seconds()).add("peak_memory_mib", peak_memory_mib());
    JsonObject stats;
    stats.add("version", PHOTONSHOOT_VERSION).add("scene", scene_path).add("method", method);
    if (signal) stats.add("interrupted", interrupt_name(signal));
    if (!variant.empty()) stats.add("variant", variant);
    stats.add("parameters", params).add("counters", result.counters).add("timings", result.timings);
    late.attempt([&] { write_file_atomically(files.stats, stats.str() + "\n"); });
  }
  if (result.sppm && !files.dump.empty()) late.attempt([&] { dump_sppm_run(*result.sppm, files.dump); });
  late.throw_first("the render went on to its end and --out " + files.out + " was written");
  std::printf("wrote %s and %s (%dx%d, %s, %.2f s)\n", files.out.c_str(), files.png.c_str(), width, height,
              method.c_str(), render_seconds);
  if (signal) {
    std::fprintf(stderr, "photonshoot render: interrupted by %s: wrote the %lld iterations done\n",
                 interrupt_name(signal), (long long)result.sppm->iterations());
    return 128 + signal;
  }
  return 0;
}

}  // namespace ps
