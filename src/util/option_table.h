// The one table of the command line's options, the one source of every
// default (printed with --help and dumped into every run's statistics):
// per option its default, the values it allows (a range, per method where
// the methods differ, or a list of choices), the methods of `render` that
// read it and the commands that take it. The settings structs take their
// defaults from these rows (option_default), cli/options.cpp parses and
// checks argv against them and prints them for --help, so each default and
// each range is written here and nowhere else.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

namespace ps {

// A set of render methods (--method), one bit per method, bit i naming
// kMethodNames[i].
using MethodSet = unsigned;
inline constexpr std::array<const char*, 5> kMethodNames = {"pt", "ups", "rapt", "ours", "eyelight"};
inline constexpr MethodSet kPt = 1u << 0, kUps = 1u << 1, kRapt = 1u << 2, kOurs = 1u << 3, kEyelight = 1u << 4;
inline constexpr MethodSet kChainMethods = kRapt | kOurs;          // the Markov-chain photon passes (Section 4)
inline constexpr MethodSet kSppmMethods = kUps | kChainMethods;
inline constexpr MethodSet kTracingMethods = kPt | kSppmMethods;   // all but the preview: seeded, with a path depth
inline constexpr MethodSet kEveryMethod = kTracingMethods | kEyelight;

enum class OptionKind { integer, odd_integer, real, choice, text, flag };

// The values [lo, hi] allowed to the methods in `methods`. Integer bounds
// are doubles holding whole numbers: each one here is below 2^53 or a
// power of two, so exact.
struct OptionRange {
  MethodSet methods = 0;  // 0: an unused slot
  double lo = 0, hi = 0;
};

struct Option {
  const char* name;        // "--spp"
  const char* value_name;  // "N"; "" for a flag
  OptionKind kind;
  double number;           // the default of a number; of a choice, its index in `choices`
  const char* text;        // the default of a text option ("": none)
  std::array<OptionRange, 2> ranges;      // numbers: by method, the first that holds the method applies
  std::array<const char*, 5> choices;     // a choice's values in the order of the enum they select; then nullptr
  MethodSet methods;       // render: the methods that read it (other commands: unused)
  const char* commands;    // space-separated commands that take it
  const char* help;        // one line; the paper's value where it has one
  // A real whose 0 asks for an automatic value (--radius 0: four pixel
  // footprints); its ranges hold the other values it takes.
  bool zero_is_automatic = false;
};

// Row builders, so that each row below reads as one line of the table.
constexpr Option number_option(OptionKind kind, const char* name, const char* value_name, double value,
                               std::array<OptionRange, 2> ranges, const char* help) {
  return Option{name, value_name, kind, value, "", ranges, {}, ranges[0].methods | ranges[1].methods, "render", help};
}
constexpr Option integer_option(const char* name, const char* value_name, int64_t value, double lo, double hi,
                                MethodSet methods, const char* help) {
  return number_option(OptionKind::integer, name, value_name, double(value), {{{methods, lo, hi}}}, help);
}
constexpr Option real_option(const char* name, const char* value_name, double value, double lo, double hi,
                             MethodSet methods, const char* help) {
  return number_option(OptionKind::real, name, value_name, value, {{{methods, lo, hi}}}, help);
}
constexpr bool same_text(const char* a, const char* b) {
  while (*a && *a == *b) ++a, ++b;
  return *a == *b;
}
// The default is named by its value; a default not among the choices
// does not compile (the throw is not a constant expression).
constexpr Option choice_option(const char* name, const char* value_name, std::array<const char*, 5> choices,
                               const char* value, MethodSet methods, const char* help) {
  size_t index = 0;
  while (index < choices.size() && choices[index] && !same_text(choices[index], value)) ++index;
  if (index == choices.size() || !choices[index]) throw std::logic_error("option table: default is not a choice");
  return Option{name, value_name, OptionKind::choice, double(index), "", {}, choices, methods, "render", help};
}
constexpr Option text_option(const char* name, const char* value_name, const char* value, MethodSet methods,
                             const char* commands, const char* help) {
  return Option{name, value_name, OptionKind::text, 0, value, {}, {}, methods, commands, help};
}
// A row as built above, taken by other commands than render.
constexpr Option with_commands(Option o, const char* commands) {
  o.commands = commands;
  return o;
}
constexpr Option or_zero_for_automatic(Option o) {
  o.zero_is_automatic = true;
  return o;
}
constexpr Option flag_option(const char* name, MethodSet methods, const char* help) {
  return Option{name, "", OptionKind::flag, 0, "", {}, {}, methods, "render", help};
}

// The rows, in the order --help prints them.
namespace option {

inline constexpr Option method = choice_option(
    "--method", "NAME", kMethodNames, "pt", kEveryMethod,
    "pt (path-traced reference); SPPM with ups (uniform photon shooting), rapt, or ours (the paper's method); "
    "eyelight (preview)");
inline constexpr Option spp = integer_option("--spp", "N", 16, 1, 1 << 24, kPt,
                                          "paths per pixel (with --seconds: per round, rounds until the budget)");
inline constexpr Option iterations = integer_option("--iterations", "N", 16, 0, double(1LL << 40), kSppmMethods,
                                                    "iterations (eye pass + photon pass each); 0: until --seconds");
inline constexpr Option seconds = real_option("--seconds", "T", 0, 0, 1e9, kTracingMethods,
                                              "stop after T seconds of rendering (0: no time limit; pt: one round)");
inline constexpr Option photons = integer_option("--photons", "N", 50000, 1, double(1LL << 32), kSppmMethods,
                                                 "photon paths per pass (paper: Door 200K, Dark Room 100K, Cornell 50K)");
inline constexpr Option alpha = real_option("--alpha", "A", 0.7, 1e-6, 1, kSppmMethods,
                                            "alpha of Eq. (1), (2), (13) (paper: 0.7)");
// A radius below 1e-15 m is finer than the float spacing of the coordinates
// of a scene 1e-8 m across, the smallest photonshoot renders (kMinSceneSize,
// scene/scene_scale.h): it could gather nothing; below 1e-162, R^2
// underflows to 0 in the radiance estimate (a NaN image).
inline constexpr double kSmallestRadius = 1e-15;
inline constexpr Option radius = or_zero_for_automatic(
    real_option("--radius", "R", 0, kSmallestRadius, 1e30, kSppmMethods,
                "initial radius R_0 in metres (0: four pixel footprints)"));
inline constexpr Option radius_rule = choice_option("--radius-rule", "RULE", {"kz", "ppm"}, "kz", kSppmMethods,
                                                    "kz (Eq. (13), as the paper renders) or ppm (Eq. (2))");
inline constexpr Option reference = text_option(
    "--reference", "REF.exr", "", kTracingMethods, "render",
    "write RMSE/relMSE per checkpoint (iterations, pt: rounds, 1, 2, 4, ...) to OUT.convergence.csv");
inline constexpr Option dump = text_option(
    "--dump", "DIR", "", kSppmMethods, "render",
    "dump the last iteration's hit points and per-pixel statistics, for ours its maps (notes/formats.md)");
inline constexpr Option dump_every = integer_option(
    "--dump-every", "K", 0, 0, double(1LL << 40), kSppmMethods,
    "with --dump DIR: also dump after every K-th iteration into DIR/iter-NNNN (0: the last only)");
inline constexpr Option exchange = choice_option(
    "--exchange", "RULE", {"paper", "mh"}, "mh", kChainMethods,
    "replica exchange: mh (accepted with min(1, F(y)/F(x)): keeps F) or paper (a visible uniform path becomes the "
    "state, as published: biased for ours' F = M U)");
inline constexpr Option normalization = choice_option("--normalization", "MODE", {"frozen", "running"}, "running", kOurs,
                                                      "f of Eq. (11) running, or frozen after 10 iterations (paper)");
inline constexpr Option rapt_share = choice_option(
    "--rapt-share", "SHARE", {"pass", "running"}, "pass", kRapt,
    "RAPT's visible share: each pass's own, scaling that pass's flux, or one running count over the run (as "
    "published: biased while the radii shrink)");
inline constexpr Option paper = flag_option(
    "--paper", kChainMethods,
    "the published choices: --exchange paper, --normalization frozen (ours), --rapt-share running (rapt)");
inline constexpr Option initial_state = integer_option(
    "--initial-state", "K", 1, 1, 1 << 20, kChainMethods,
    "1: first visible uniform path (paper); K > 1: resampled by F among K uniform paths");
inline constexpr Option preprocess_passes = integer_option("--preprocess-passes", "N", 10, 0, 1 << 20, kOurs,
                                                           "UPS passes before the maps, pooled into the image (paper: 10)");
inline constexpr Option visibility_radius = or_zero_for_automatic(real_option(
    "--visibility-radius", "R", 0, kSmallestRadius, 1e30, kSppmMethods,
    "fixed visibility radius r_vis >= R_0 (0: R_0; Section 4.3): ours' target U; for every SPPM method the "
    "visible shares under r_vis in --stats"));
inline constexpr Option delta = real_option("--delta", "D", 0.3, 1e-9, 1, kOurs, "delta of Eq. (9) (paper: 0.3)");
inline constexpr Option k = real_option("--k", "K", 4, 0, 1e6, kOurs, "k of Eq. (9) (paper: 4)");
inline constexpr Option rho_mid = choice_option("--rho-mid", "READING", {"mean", "median", "midrange"}, "mean", kOurs,
                                                "rho_mid of Eq. (9): the mean, median or midrange of the densities");
inline constexpr Option median_window = number_option(
    OptionKind::odd_integer, "--median-window", "W", 3, {{{kOurs, 1, 99}}},
    "median filter window of the maps, odd: it needs a centre pixel (3: 3x3)");
inline constexpr Option width = integer_option("--width", "W", 256, 1, 16384, kEveryMethod, "image width in pixels");
inline constexpr Option height = integer_option("--height", "H", 256, 1, 16384, kEveryMethod, "image height in pixels");
inline constexpr Option seed = with_commands(
    integer_option("--seed", "S", 1, 0, double(1LL << 62), kTracingMethods,
                   "random seed: the same seed and arguments give a bit-identical image, without --seconds (trace-photons: of --write-u)"),
    "render trace-photons");
// Depth 0 leaves a photon path no surface to land on: SPPM needs 1.
// A command without --method (trace-photons) takes the values every method
// allows (cli/options.cpp): [1, 1024], the photon paths' range.
inline constexpr Option max_depth = with_commands(
    number_option(OptionKind::integer, "--max-depth", "D", 16, {{{kPt, 0, 1024}, {kSppmMethods, 1, 1024}}},
                  "scattering events per path at most (pt, eye and photon paths; trace-photons: the layout of IN.u)"),
    "render trace-photons");
inline constexpr Option camera = integer_option("--camera", "N", 0, 0, 1 << 20, kEveryMethod,
                                                "perspective camera of the scene, in node order");
// Every command that reads a scene checks its triangles against this
// before it reads any accessor (scene/gltf_reader.h): about 220 bytes each
// to read and trace (notes/formats.md, "Scenes"), 3.7 GB at the default.
inline constexpr Option max_triangles = with_commands(
    integer_option("--max-triangles", "N", 1 << 24, 1, 2147483647, kEveryMethod,
                   "refuse a scene of more triangles, before reading its geometry (about 220 bytes each)"),
    "render trace-rays trace-photons info");
inline constexpr Option out = text_option("--out", "FILE.exr", "out/render.exr", kEveryMethod, "render",
                                          "output EXR; the PNG preview lands beside it");
inline constexpr Option exposure = real_option("--exposure", "STOPS", 0, -64, 64, kEveryMethod,
                                               "exposure of the PNG preview, in stops");
inline constexpr Option stats = text_option("--stats", "FILE.json", "", kEveryMethod, "render trace-rays trace-photons",
                                            "write counters and timings as JSON (render: and every option the method reads)");
inline constexpr Option quiet = flag_option("--quiet", kTracingMethods, "no progress line on stderr");
inline constexpr Option plain = with_commands(
    flag_option("--plain", kEveryMethod,
                "run on the plain tier (the code to read first: notes/reading.md): the same output bit for bit, "
                "slower"),
    "render trace-rays trace-photons");
inline constexpr Option diff = text_option("--diff", "FILE.exr", "", kEveryMethod, "compare",
                                           "also write |B - A| per channel as an EXR (and PNG preview)");
inline constexpr Option write_u = with_commands(
    integer_option("--write-u", "N", 0, 0, double(1LL << 32), kEveryMethod,
                   "write to IN.u the vectors of the first N paths of UPS pass --pass of --seed, then trace them "
                   "(0: read IN.u)"),
    "trace-photons");
inline constexpr Option pass = with_commands(
    integer_option("--pass", "I", 1, 1, double(1LL << 40), kEveryMethod,
                   "with --write-u: the SPPM iteration (1-based) whose UPS pass, ours' preprocessing passes included"),
    "trace-photons");

}  // namespace option

inline constexpr std::array<const Option*, 36> kOptionTable = {
    &option::method,        &option::spp,           &option::iterations,        &option::seconds,
    &option::photons,       &option::alpha,         &option::radius,            &option::radius_rule,
    &option::reference,     &option::dump,          &option::dump_every,        &option::exchange,
    &option::normalization, &option::rapt_share,    &option::paper,
    &option::initial_state, &option::preprocess_passes, &option::visibility_radius, &option::delta,
    &option::k,             &option::rho_mid,       &option::median_window,     &option::width,
    &option::height,        &option::seed,          &option::max_depth,         &option::camera,
    &option::max_triangles, &option::out,           &option::exposure,      &option::stats,             &option::quiet,
    &option::plain,         &option::diff,          &option::write_u,       &option::pass};

// A variant choice: an option's value, for the methods in `methods`.
struct VariantChoice {
  const Option* option;
  const char* value;
  MethodSet methods;
};

// What --paper sets (the published algorithms as printed; notes/metropolis.md),
// for the methods that read each option. The table's defaults are the
// consistent choices.
inline constexpr std::array<VariantChoice, 3> kPaperChoices = {{
    {&option::exchange, "paper", kChainMethods},
    {&option::normalization, "frozen", kOurs},
    {&option::rapt_share, "running", kRapt},
}};

// The choices known to be biased, each with why in a few words, for the
// note on stderr (notes/metropolis.md measures each). The published
// exchange is exact for RAPT's 0/1 target, so it is listed for ours only.
struct BiasedChoice {
  VariantChoice choice;
  const char* why;
};
inline constexpr std::array<BiasedChoice, 3> kBiasedChoices = {{
    {{&option::exchange, "paper", kOurs}, "its chain does not sample F = M U"},
    {{&option::normalization, "frozen", kOurs}, "a per-seed brightness error of 1-3 % that never averages out"},
    {{&option::rapt_share, "running", kRapt}, "too bright while the radii shrink"},
}};

// An option's default as the type of the settings field it initializes;
// an enum field takes the default choice's index (its enum lists the
// choices in the same order; tests/test_options.cpp checks each).
template <class T>
constexpr T option_default(const Option& o) {
  if constexpr (std::is_enum_v<T>) return T(int(o.number));
  else return T(o.number);
}

}  // namespace ps
