// The command line's options. The one table (util/option_table.h): each
// row well formed, the settings structs' defaults taken from it, the enums
// in the order of its choices, the README's copy true. The parser (issue 10
// point 9): an option the chosen method does not read, a repeated option
// and an unknown dash word are refused with exit 2 and one line; the EXR
// header and the --stats file record exactly the options the method reads;
// --help prints each option's default, its range or choices and the
// methods that read it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cli/options.h"
#include "cli_runner.h"
#include "image/exr_io.h"
#include "maps/importance_maps.h"
#include "render/pt/path_tracer.h"
#include "sppm/progressive_run.h"
#include "sppm/sppm_renderer.h"
#include "util/error.h"
#include "util/option_table.h"

namespace ps {
namespace {

using testing::CliResult;
using testing::count_lines;
using testing::read_file_bytes;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string render_base(const std::string& out) {
  return "render " + source_path("scenes/cornell.gltf") + " --width 8 --height 8 --out " + out;
}

// `--method pt --photons 7 ...` used to exit 0 and write photons=7 into a
// path-traced image's header. Each case: exit 2, one line naming the
// option and the method, no image written.
TEST(Options, AnOptionTheMethodDoesNotReadIsRefusedNamingOptionAndMethod) {
  const std::string dir = scratch_dir("options-unread");
  struct Case {
    std::string args, option, method;
  };
  const std::vector<Case> cases = {
      {"--method pt --photons 7 --exchange mh --delta 0.9", "--photons", "pt"},
      {"--spp 2 --iterations 3", "--iterations", "pt"},  // pt is the default method
      {"--method pt --spp 2 --dump d", "--dump", "pt"},
      {"--method ups --iterations 1 --photons 100 --exchange mh", "--exchange", "ups"},
      {"--method ups --iterations 1 --photons 100 --spp 2", "--spp", "ups"},
      {"--method rapt --iterations 1 --photons 100 --normalization running", "--normalization", "rapt"},
      {"--method rapt --iterations 1 --photons 100 --delta 0.5", "--delta", "rapt"},
      {"--method rapt --iterations 1 --photons 100 --preprocess-passes 2", "--preprocess-passes", "rapt"},
      {"--method ours --iterations 1 --photons 100 --preprocess-passes 0 --spp 4", "--spp", "ours"},
      {"--method eyelight --seed 3", "--seed", "eyelight"},
      {"--method eyelight --max-depth 3", "--max-depth", "eyelight"},
      {"--method eyelight --dump d", "--dump", "eyelight"},
  };
  for (const Case& c : cases) {
    const std::string out = dir + "/x.exr";
    std::filesystem::remove(out);
    CliResult r = run_cli(render_base(out) + " " + c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << c.args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.option)) << c.args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "--method " + c.method)) << c.args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
}

// `--method pt --method ups` used to run UPS (the last one won).
TEST(Options, ARepeatedOptionIsRefused) {
  const std::string dir = scratch_dir("options-repeated");
  for (const std::string& args : {std::string("--method pt --method ups"), std::string("--spp 2 --spp=3"),
                                  std::string("--quiet --spp 1 --quiet")}) {
    const std::string out = dir + "/x.exr";
    CliResult r = run_cli(render_base(out) + " " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << args << "\n" << r.output;
    const std::string option = args.substr(0, args.find(' '));
    EXPECT_TRUE(contains(r.output, option + " is given twice")) << args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

// --plain selects the plain tier for the commands that trace, and every
// method of render reads it; without it, the fast tier.
TEST(Options, PlainSelectsThePlainTier) {
  for (const char* method : {"pt", "ups", "rapt", "ours", "eyelight"}) {
    const Args plain = parse_args("render", {"s.gltf", "--method", method, "--plain"}, 1);
    EXPECT_EQ(tier_of(plain), Tier::plain) << method;
    EXPECT_EQ(plain.values.at("--plain"), "1") << method;
    const Args fast = parse_args("render", {"s.gltf", "--method", method}, 1);
    EXPECT_EQ(tier_of(fast), Tier::fast) << method;
    EXPECT_EQ(fast.values.at("--plain"), "") << method;
  }
  EXPECT_EQ(tier_of(parse_args("trace-rays", {"s.gltf", "a.rays", "b.hits", "--plain"}, 3)), Tier::plain);
  EXPECT_EQ(tier_of(parse_args("trace-photons", {"s.gltf", "a.u", "b.photons", "--plain"}, 3)), Tier::plain);
  EXPECT_THROW(parse_args("compare", {"a.exr", "b.exr", "--plain"}, 2), InputError);
  EXPECT_THROW(parse_args("render", {"s.gltf", "--plain=1"}, 1), InputError);
}

// `-x` used to count as a second scene ("expected 1 argument(s), got 2").
TEST(Options, AnUnknownDashWordIsAnUnknownOption) {
  const std::string dir = scratch_dir("options-dash");
  for (const std::string word : {"-x", "-spp", "-", "--"}) {
    CliResult r = run_cli(render_base(dir + "/x.exr") + " --quiet " + word + " 2");
    EXPECT_EQ(r.status, 2) << word << "\n" << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << word << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "unknown option " + word + " ")) << word << "\n" << r.output;
  }
  CliResult compare = run_cli("compare a.exr -d b.exr");
  EXPECT_EQ(compare.status, 2) << compare.output;
  EXPECT_TRUE(contains(compare.output, "unknown option -d ")) << compare.output;
}

// A file name given empty used to switch its output off without a word
// (`--stats=` wrote no statistics, exit 0). Each: exit 2, one line, no image.
TEST(Options, AnEmptyFileNameIsRefused) {
  const std::string dir = scratch_dir("options-empty");
  for (const std::string& args : {std::string("--stats="), std::string("--stats \"\""), std::string("--dump="),
                                  std::string("--reference \"\"")}) {
    const std::string out = dir + "/x.exr";
    CliResult r = run_cli(render_base(out) + " --method ups --iterations 1 --photons 10 --quiet " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, args.substr(0, args.find_first_of("= ")) + " needs a value")) << args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
  CliResult compare = run_cli("compare a.exr b.exr --diff=");
  EXPECT_EQ(compare.status, 2) << compare.output;
  EXPECT_TRUE(contains(compare.output, "--diff needs a value")) << compare.output;
}

// The header's initial_radius reads back to the run's R_0 exactly (it was
// written with six decimals: 1.2345678901234e-7 read "0.000000").
TEST(Options, TheHeaderRecordsTheInitialRadiusExactly) {
  const std::string out = scratch_dir("options-radius") + "/x.exr";
  const double radius = 1.2345678901234e-7;
  CliResult r = run_cli(render_base(out) + " --method ups --iterations 1 --photons 10 --quiet --radius 1.2345678901234e-7");
  ASSERT_EQ(r.status, 0) << r.output;
  std::string text;
  for (const auto& [key, value] : read_exr(out).metadata)
    if (key == "initial_radius") text = value;
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(std::stod(text), radius) << text;
}

std::set<std::string> header_keys(const std::string& exr) {
  std::set<std::string> keys;
  for (const auto& [key, value] : read_exr(exr).metadata) keys.insert(key);
  return keys;
}

// The keys of the "parameters" object of a --stats file.
std::set<std::string> stats_parameters(const std::string& json) {
  std::set<std::string> keys;
  const std::string text = read_file_bytes(json);
  size_t at = text.find("\"parameters\": {");
  if (at == std::string::npos) return keys;
  const size_t end = text.find('}', at);
  for (size_t q = text.find('"', at + 14); q < end; q = text.find('"', q + 1)) {
    const size_t close = text.find('"', q + 1);
    if (text.compare(close + 1, 1, ":") == 0) keys.insert(text.substr(q + 1, close - q - 1));
    q = text.find('\n', close);
  }
  return keys;
}

// Each method's header and --stats parameters: exactly the options it reads
// (given or default), no other option of render.
TEST(Options, HeaderAndStatsRecordExactlyTheOptionsTheMethodReads) {
  const std::string dir = scratch_dir("options-header");
  const std::set<std::string> all = {"method", "spp", "iterations", "seconds", "photons", "alpha", "radius",
                                     "radius-rule", "reference", "dump", "exchange", "normalization", "rapt-share", "paper", "initial-state",
                                     "preprocess-passes", "visibility-radius", "delta", "k", "rho-mid", "median-window",
                                     "width", "height", "seed", "max-depth", "camera", "max-triangles", "out", "exposure", "stats", "quiet"};
  const std::set<std::string> every = {"method", "width", "height", "camera", "max-triangles", "out", "exposure", "stats"};
  std::set<std::string> tracing = every;
  tracing.insert({"seed", "max-depth", "quiet"});
  std::set<std::string> pt = tracing, ups = tracing;
  pt.insert({"spp", "seconds", "reference"});
  ups.insert({"iterations", "seconds", "photons", "alpha", "radius", "radius-rule", "reference", "dump", "visibility-radius"});
  std::set<std::string> rapt = ups;
  rapt.insert({"exchange", "initial-state", "paper"});
  std::set<std::string> ours = rapt;
  rapt.insert("rapt-share");
  ours.insert({"normalization", "preprocess-passes", "delta", "k", "rho-mid", "median-window"});
  struct Case {
    std::string method, args;
    std::set<std::string> reads;
  };
  const std::vector<Case> cases = {
      {"pt", "--spp 1 --quiet", pt},
      {"ups", "--iterations 2 --photons 500 --quiet", ups},
      {"rapt", "--iterations 2 --photons 500 --quiet", rapt},
      {"ours", "--iterations 3 --preprocess-passes 2 --photons 500 --quiet", ours},
      {"eyelight", "", every},
  };
  for (const Case& c : cases) {
    const std::string out = dir + "/" + c.method + ".exr", stats = dir + "/" + c.method + ".json";
    CliResult r = run_cli(render_base(out) + " --method " + c.method + " " + c.args + " --stats " + stats);
    ASSERT_EQ(r.status, 0) << c.method << "\n" << r.output;
    const std::set<std::string> header = header_keys(out), parameters = stats_parameters(stats);
    for (const std::string& option : all) {
      const bool reads = c.reads.count(option) > 0;
      EXPECT_EQ(header.count(option) > 0, reads) << c.method << ": header key " << option;
      EXPECT_EQ(parameters.count(option) > 0, reads) << c.method << ": stats parameter " << option;
    }
  }
}

// The two lines of `render --help` that describe one option.
std::string help_of(const std::string& help, const std::string& option) {
  const size_t at = help.find("\n  " + option + " ");
  if (at == std::string::npos) return "";
  const size_t second = help.find('\n', at + 1);
  const size_t end = help.find('\n', second + 1);
  return help.substr(at + 1, end - at - 1);
}

TEST(Options, HelpPrintsEachOptionsDefaultRangeOrChoicesAndMethods) {
  CliResult r = run_cli("render --help");
  ASSERT_EQ(r.status, 0) << r.output;
  struct Case {
    std::string option;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {"--spp", {"[16]", "in [1, 16777216]", "read by pt\n"}},
      {"--photons", {"[50000]", "in [1, 4294967296]", "read by ups rapt ours\n"}},
      {"--alpha", {"[0.7]", "in [1e-06, 1]", "read by ups rapt ours\n"}},
      {"--max-depth", {"[16]", "in [0, 1024] for pt", "in [1, 1024] for ups rapt ours", "read by pt ups rapt ours\n"}},
      {"--rho-mid", {"[mean]", "one of mean, median, midrange", "read by ours\n"}},
      {"--exchange", {"[mh]", "one of paper, mh", "read by rapt ours\n"}},
      {"--rapt-share", {"[pass]", "one of pass, running", "read by rapt\n"}},
      {"--paper", {"a flag", "read by rapt ours\n"}},
      {"--median-window", {"[3]", "odd", "in [1, 99]", "read by ours\n"}},
      {"--method", {"[pt]", "one of pt, ups, rapt, ours, eyelight", "read by every method\n"}},
      {"--seed", {"[1]", "read by pt ups rapt ours\n"}},
      {"--quiet", {"a flag", "read by pt ups rapt ours\n"}},
  };
  for (const Case& c : cases) {
    const std::string lines = help_of(r.output, c.option) + "\n";
    for (const std::string& part : c.parts) EXPECT_TRUE(contains(lines, part)) << c.option << ": " << part << "\n" << lines;
  }
}

// Every row: a name of its own, a kind and the fields its kind needs, its
// default among its values for every method that reads it, integer bounds
// whole, every per-method range for methods that read the option.
TEST(OptionTable, EveryRowIsWellFormed) {
  std::set<std::string> names;
  for (const Option* o : kOptionTable) {
    SCOPED_TRACE(o->name);
    EXPECT_TRUE(names.insert(o->name).second);
    EXPECT_EQ(std::string(o->name).compare(0, 2, "--"), 0);
    EXPECT_NE(o->help[0], '\0');
    EXPECT_NE(o->commands[0], '\0');
    EXPECT_NE(o->methods, 0u);
    EXPECT_EQ(o->methods & ~kEveryMethod, 0u);
    EXPECT_EQ(o->value_name[0] == '\0', o->kind == OptionKind::flag);
    const bool number = o->kind == OptionKind::integer || o->kind == OptionKind::odd_integer || o->kind == OptionKind::real;
    MethodSet covered = 0;
    for (const OptionRange& r : o->ranges) {
      if (!r.methods) continue;
      EXPECT_TRUE(number);
      EXPECT_EQ(covered & r.methods, 0u) << "two ranges for one method";
      covered |= r.methods;
      EXPECT_LE(r.lo, r.hi);
      EXPECT_TRUE((r.lo <= o->number && o->number <= r.hi) || (o->zero_is_automatic && o->number == 0))
          << "default outside [" << r.lo << ", " << r.hi << "]";
      if (o->kind != OptionKind::real) {
        for (double v : {r.lo, r.hi, o->number}) {
          EXPECT_EQ(v, std::floor(v));
          EXPECT_LE(std::fabs(v), 4611686018427387904.0);  // 2^62: each converts to int64_t exactly
        }
      }
    }
    if (number) {
      EXPECT_EQ(covered, o->methods) << "a method that reads it has no range";
    }
    if (o->kind == OptionKind::odd_integer) {
      EXPECT_EQ(int64_t(o->number) % 2, 1);
    }
    if (o->zero_is_automatic) {
      EXPECT_EQ(o->kind, OptionKind::real);
      EXPECT_GT(o->ranges[0].lo, 0) << "0 is the automatic value, not in the range";
    }
    if (o->kind == OptionKind::choice) {
      ASSERT_GE(o->number, 0);
      ASSERT_LT(size_t(o->number), o->choices.size());
      EXPECT_NE(o->choices[size_t(o->number)], nullptr);
    }
  }
  EXPECT_EQ(option::method.choices, kMethodNames);
  // Bit i of a MethodSet names kMethodNames[i].
  const std::vector<std::pair<MethodSet, std::string>> bits = {
      {kPt, "pt"}, {kUps, "ups"}, {kRapt, "rapt"}, {kOurs, "ours"}, {kEyelight, "eyelight"}};
  ASSERT_EQ(bits.size(), kMethodNames.size());
  for (size_t i = 0; i < bits.size(); ++i) {
    EXPECT_EQ(bits[i].first, MethodSet(1u << i));
    EXPECT_EQ(bits[i].second, kMethodNames[i]);
  }
}

// The paper's values (Sections 3.1-3.3, 4, 5) where it gives one: what the
// table must hold, so what every struct below starts from.
TEST(OptionTable, RowsHoldThePapersValues) {
  EXPECT_EQ(option::alpha.number, 0.7);
  EXPECT_EQ(option::delta.number, 0.3);
  EXPECT_EQ(option::k.number, 4);
  EXPECT_EQ(option::preprocess_passes.number, 10);
  EXPECT_EQ(option::initial_state.number, 1);
  EXPECT_STREQ(option::radius_rule.choices[size_t(option::radius_rule.number)], "kz");
  // Where the published choice is biased, the default is the consistent
  // one and --paper sets the published one (notes/metropolis.md).
  EXPECT_STREQ(option::exchange.choices[size_t(option::exchange.number)], "mh");
  EXPECT_STREQ(option::normalization.choices[size_t(option::normalization.number)], "running");
  EXPECT_STREQ(option::rapt_share.choices[size_t(option::rapt_share.number)], "pass");
  const std::map<std::string, std::pair<std::string, MethodSet>> paper = {
      {"--exchange", {"paper", kChainMethods}}, {"--normalization", {"frozen", kOurs}}, {"--rapt-share", {"running", kRapt}}};
  ASSERT_EQ(kPaperChoices.size(), paper.size());
  for (const VariantChoice& c : kPaperChoices) {
    ASSERT_EQ(paper.count(c.option->name), 1u) << c.option->name;
    EXPECT_EQ(c.value, paper.at(c.option->name).first) << c.option->name;
    EXPECT_EQ(c.methods, paper.at(c.option->name).second) << c.option->name;
  }
}

// Each settings struct's default is its row's: a struct that wrote its own
// (the path tracer's max depth was 32 beside the table's 16) fails here.
TEST(OptionTable, SettingsStructsTakeTheirDefaultsFromTheRows) {
  const SppmSettings sppm;
  EXPECT_EQ(double(sppm.photons_per_pass), option::photons.number);
  EXPECT_EQ(sppm.alpha, option::alpha.number);
  EXPECT_EQ(double(sppm.max_depth), option::max_depth.number);
  EXPECT_EQ(double(sppm.seed), option::seed.number);
  EXPECT_EQ(sppm.initial_radius, option::radius.number);
  EXPECT_EQ(double(int(sppm.radius_rule)), option::radius_rule.number);
  EXPECT_EQ(double(sppm.preprocess_passes), option::preprocess_passes.number);
  EXPECT_EQ(sppm.visibility_radius, option::visibility_radius.number);
  const MetropolisSettings& chain = sppm.metropolis;
  EXPECT_EQ(double(int(chain.exchange)), option::exchange.number);
  EXPECT_EQ(double(int(chain.normalization)), option::normalization.number);
  EXPECT_EQ(double(int(chain.rapt_share)), option::rapt_share.number);
  EXPECT_EQ(double(chain.initial_candidates), option::initial_state.number);
  const ImportanceMapSettings& maps = sppm.maps;
  EXPECT_EQ(double(maps.median_window), option::median_window.number);
  EXPECT_EQ(maps.delta, option::delta.number);
  EXPECT_EQ(maps.k, option::k.number);
  EXPECT_EQ(double(int(maps.rho_mid)), option::rho_mid.number);
  const ProgressiveRunSettings run;
  EXPECT_EQ(double(run.iterations), option::iterations.number);
  EXPECT_EQ(run.seconds, option::seconds.number);
  const PathTracerSettings pt;
  EXPECT_EQ(double(pt.spp), option::spp.number);
  EXPECT_EQ(double(pt.max_depth), option::max_depth.number);
  EXPECT_EQ(double(pt.seed), option::seed.number);
}

Args render_args(std::vector<std::string> words) {
  words.insert(words.begin(), "scene.gltf");
  return parse_args("render", words, 1);
}

// A choice is read as the enum at its index: each enum lists the choices
// in the table's order, checked by name.
TEST(OptionTable, ChoicesAreInTheOrderOfTheirEnums) {
  EXPECT_EQ(render_args({"--method", "ups", "--radius-rule", "kz"}).choice<RadiusRule>(option::radius_rule), RadiusRule::kz);
  EXPECT_EQ(render_args({"--method", "ups", "--radius-rule", "ppm"}).choice<RadiusRule>(option::radius_rule), RadiusRule::ppm);
  EXPECT_EQ(render_args({"--method", "rapt", "--exchange", "paper"}).choice<ExchangeRule>(option::exchange), ExchangeRule::paper);
  EXPECT_EQ(render_args({"--method", "rapt", "--exchange", "mh"}).choice<ExchangeRule>(option::exchange), ExchangeRule::mh);
  const std::vector<std::pair<std::string, NormalizationMode>> modes = {{"frozen", NormalizationMode::frozen},
                                                                        {"running", NormalizationMode::running}};
  for (const auto& [name, mode] : modes)
    EXPECT_EQ(render_args({"--method", "ours", "--normalization", name}).choice<NormalizationMode>(option::normalization), mode);
  EXPECT_EQ(render_args({"--method", "rapt", "--rapt-share", "pass"}).choice<RaptShare>(option::rapt_share), RaptShare::pass);
  EXPECT_EQ(render_args({"--method", "rapt", "--rapt-share", "running"}).choice<RaptShare>(option::rapt_share),
            RaptShare::running);
  const std::vector<std::pair<std::string, RhoMid>> readings = {
      {"mean", RhoMid::mean}, {"median", RhoMid::median}, {"midrange", RhoMid::mid_range}};
  for (const auto& [name, reading] : readings)
    EXPECT_EQ(render_args({"--method", "ours", "--rho-mid", name}).choice<RhoMid>(option::rho_mid), reading);
  const std::vector<std::pair<std::string, MethodSet>> methods = {
      {"pt", kPt}, {"ups", kUps}, {"rapt", kRapt}, {"ours", kOurs}, {"eyelight", kEyelight}};
  for (const auto& [name, bit] : methods) EXPECT_EQ(render_args({"--method", name}).method, bit) << name;
  EXPECT_EQ(render_args({}).method, kPt);
}

// The parser keeps exactly the options the method reads, defaults as the
// table's text; reading any other is a bug (std::logic_error), and so is
// leaving one unread (main refuses to exit 0 then).
TEST(OptionTable, ArgsHoldTheOptionsTheMethodReadsAndTrackWhichWereRead) {
  const Args ups = render_args({"--method", "ups", "--photons", "700", "--alpha=0.5"});
  EXPECT_EQ(ups.values.at("--photons"), "700");
  EXPECT_EQ(ups.values.at("--alpha"), "0.5");
  EXPECT_EQ(ups.values.at("--radius-rule"), "kz");
  EXPECT_EQ(ups.values.at("--out"), "out/render.exr");
  EXPECT_EQ(ups.values.at("--iterations"), "16");
  EXPECT_EQ(ups.values.count("--spp"), 0u);
  EXPECT_EQ(ups.values.count("--exchange"), 0u);
  EXPECT_THROW(ups.integer(option::spp), std::logic_error);
  EXPECT_THROW(ups.choice<ExchangeRule>(option::exchange), std::logic_error);
  EXPECT_EQ(ups.unread().size(), ups.values.size());
  EXPECT_EQ(ups.integer(option::photons), 700);
  EXPECT_EQ(ups.real(option::alpha), 0.5);
  const std::vector<std::string> unread = ups.unread();
  EXPECT_EQ(unread.size(), ups.values.size() - 2);
  EXPECT_EQ(std::count(unread.begin(), unread.end(), "--photons"), 0);
  // Ranges by method: --max-depth 0 is a path tracer's depth, not SPPM's.
  EXPECT_EQ(render_args({"--method", "pt", "--max-depth", "0"}).integer(option::max_depth), 0);
  EXPECT_THROW(render_args({"--method", "ups", "--max-depth", "0"}), InputError);
  EXPECT_EQ(render_args({"--method", "ours", "--max-depth", "1"}).integer(option::max_depth), 1);
  EXPECT_THROW(render_args({"--max-depth", "1025"}), InputError);
  EXPECT_THROW(render_args({"--seed", "4611686018427387905"}), InputError);  // 2^62 + 1
  EXPECT_EQ(render_args({"--seed", "4611686018427387904"}).integer(option::seed), 4611686018427387904LL);
}

// --radius and --visibility-radius: 0 (automatic) or [1e-15, 1e30] (issue
// 26, defect 14). Values inside the old range [0, 1e30] but below 1e-162
// rendered the whole run, then exited 1 on a NaN pixel (R^2 underflows in
// the radiance estimate); 1e-320 said "internal error". Now refused before
// any work, exit 2, naming the option; both ends of the range render.
TEST(Options, ARadiusBelowItsRangeIsRefusedBeforeTheRender) {
  const std::string dir = scratch_dir("options-tiny-radius");
  const std::string base = render_base(dir + "/r.exr") + " --method ups --iterations 2 --photons 200 --quiet";
  for (std::string radius : {"1e-163", "1e-320", "1e-16"}) {
    for (std::string option : {"--radius", "--visibility-radius"}) {
      CliResult r = run_cli(base + " " + option + " " + radius);
      EXPECT_EQ(r.status, 2) << option << " " << radius << "\n" << r.output;
      EXPECT_TRUE(contains(r.output, option + ": " + radius + " is out of range [1e-15, 1e+30] (or 0: automatic)"))
          << r.output;
      EXPECT_EQ(count_lines(r.output), 1) << r.output;
    }
  }
  for (std::string radius : {"1e-15", "1e30", "0"}) {
    CliResult r = run_cli(base + " --radius " + radius + " --visibility-radius " + radius);
    EXPECT_EQ(r.status, 0) << radius << "\n" << r.output;
    for (float v : read_exr(dir + "/r.exr").rgb) ASSERT_TRUE(std::isfinite(v)) << radius;
  }
  EXPECT_EQ(render_args({"--method", "ups", "--radius", "0"}).real(option::radius), 0);
  EXPECT_THROW(render_args({"--method", "ups", "--radius", "-1e-20"}), InputError);
}

// A number is recorded as the value it parsed to, in one spelling (issue
// 26, defect 18): `--seed 01`, `+1` and ` 1` used to be recorded as typed,
// so compare's same-seed guard missed two bit-identical renders. Integers in
// decimal, reals in the fewest digits that read back to the same double
// (-0 as 0); choices and file names as given.
TEST(OptionTable, NumbersAreRecordedInOneSpellingOfTheirValue) {
  for (std::string seed : {"01", "+1", " 1", "1"}) {
    const Args a = render_args({"--method", "ups", "--seed", seed, "--alpha", "0.50", "--radius", "1e-3",
                                "--photons", "+0700", "--exposure", "-0"});
    EXPECT_EQ(a.values.at("--seed"), "1") << "'" << seed << "'";
    EXPECT_EQ(a.values.at("--alpha"), "0.5");
    EXPECT_EQ(a.values.at("--radius"), "0.001");
    EXPECT_EQ(a.values.at("--photons"), "700");
    EXPECT_EQ(a.values.at("--exposure"), "0");
    EXPECT_EQ(a.integer(option::seed), 1);
    EXPECT_EQ(a.real(option::alpha), 0.5);
  }
  EXPECT_EQ(render_args({"--method", "ups", "--alpha", "0x1p-1"}).values.at("--alpha"), "0.5");
  EXPECT_EQ(render_args({"--method", "ups", "--radius", "0.1234567890123456789"}).values.at("--radius"),
            "0.12345678901234568");
}

// The same through the program: the header and --stats hold the parsed
// seed, and compare sees that two renders share it.
TEST(Options, TheSameSeedSpelledTwoWaysIsOneSeedToCompare) {
  const std::string dir = scratch_dir("options-canonical-seed");
  for (std::string spelling : {"01", "1"}) {
    const std::string out = dir + "/seed" + spelling + ".exr", stats = dir + "/seed" + spelling + ".json";
    CliResult r = run_cli(render_base(out) + " --method pt --spp 2 --quiet --seed '" + spelling + "' --stats " + stats);
    ASSERT_EQ(r.status, 0) << r.output;
    std::string seed;
    for (const auto& [key, value] : read_exr(out).metadata)
      if (key == "seed") seed = value;
    EXPECT_EQ(seed, "1") << spelling;
    EXPECT_TRUE(contains(read_file_bytes(stats), "\"seed\": \"1\"")) << read_file_bytes(stats);
  }
  CliResult c = run_cli("compare " + dir + "/seed1.exr " + dir + "/seed01.exr");
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_TRUE(contains(c.output, "consistent: none")) << c.output;
  EXPECT_TRUE(contains(c.output, "both runs used seed 1")) << c.output;
}

// --paper sets every published choice the method reads, beside an
// explicit option that agrees; one that contradicts it is refused.
TEST(OptionTable, PaperSetsThePublishedChoicesAndRefusesAContradiction) {
  const Args ours = render_args({"--method", "ours", "--paper"});
  EXPECT_EQ(ours.values.at("--exchange"), "paper");
  EXPECT_EQ(ours.values.at("--normalization"), "frozen");
  EXPECT_EQ(ours.values.count("--rapt-share"), 0u);
  const Args rapt = render_args({"--method", "rapt", "--paper", "--exchange", "paper"});
  EXPECT_EQ(rapt.values.at("--exchange"), "paper");
  EXPECT_EQ(rapt.values.at("--rapt-share"), "running");
  const Args defaults = render_args({"--method", "rapt"});
  EXPECT_EQ(defaults.values.at("--exchange"), "mh");
  EXPECT_EQ(defaults.values.at("--rapt-share"), "pass");
  EXPECT_EQ(defaults.values.at("--paper"), "");
  for (const std::vector<std::string>& words :
       {std::vector<std::string>{"--method", "ours", "--paper", "--exchange", "mh"},
        std::vector<std::string>{"--method", "ours", "--normalization", "running", "--paper"},
        std::vector<std::string>{"--method", "rapt", "--paper", "--rapt-share", "pass"}}) {
    try {
      render_args(words);
      ADD_FAILURE() << "accepted " << words[1] << " " << words[2] << " " << words[3];
    } catch (const InputError& e) {
      EXPECT_TRUE(contains(e.what(), "--paper sets ")) << e.what();
      EXPECT_TRUE(contains(e.what(), "contradicts it")) << e.what();
    }
  }
  EXPECT_THROW(render_args({"--method", "ups", "--paper"}), InputError);
}

// The variant that ran, in the header and the --stats file; a note on
// stderr, kept by --quiet, when a choice known to be biased runs, and none
// for the defaults.
TEST(Options, HeaderAndStatsRecordTheVariantAndABiasedOneIsNoted) {
  const std::string dir = scratch_dir("options-variant");
  struct Case {
    std::string args, variant;
    std::vector<std::string> noted;  // the biased choices the note names
  };
  const std::vector<Case> cases = {
      {"--method rapt", "consistent", {}},
      {"--method rapt --paper", "paper", {"--rapt-share running"}},
      {"--method rapt --exchange paper", "custom", {}},
      {"--method ours --preprocess-passes 1", "consistent", {}},
      {"--method ours --preprocess-passes 1 --paper", "paper", {"--exchange paper", "--normalization frozen"}},
      {"--method ours --preprocess-passes 1 --exchange paper --normalization frozen", "paper",
       {"--exchange paper", "--normalization frozen"}},
      {"--method ours --preprocess-passes 1 --normalization frozen", "custom", {"--normalization frozen"}},
      {"--method ups", "", {}},
  };
  for (const Case& c : cases) {
    const std::string out = dir + "/x.exr", stats = dir + "/x.json";
    CliResult r = run_cli(render_base(out) + " " + c.args + " --iterations 2 --photons 300 --quiet --stats " + stats);
    ASSERT_EQ(r.status, 0) << c.args << "\n" << r.output;
    std::string header;
    for (const auto& [key, value] : read_exr(out).metadata)
      if (key == "variant") header = value;
    EXPECT_EQ(header, c.variant) << c.args;
    const std::string json = read_file_bytes(stats);
    EXPECT_EQ(contains(json, "\"variant\": \"" + c.variant + "\""), !c.variant.empty()) << c.args << "\n" << json;
    const bool noted = contains(r.output, "note: this variant is known to be biased");
    EXPECT_EQ(noted, !c.noted.empty()) << c.args << "\n" << r.output;
    for (const std::string& choice : c.noted) EXPECT_TRUE(contains(r.output, choice + " (")) << c.args << "\n" << r.output;
    EXPECT_EQ(count_lines(r.output), noted ? 2 : 1) << c.args << "\n" << r.output;  // the note, "wrote ..."
  }
}

// The cells of the README's "Defaults" table, by option name.
std::map<std::string, std::vector<std::string>> readme_defaults() {
  const std::string readme = read_file_bytes(source_path("README.md"));
  const size_t begin = readme.find("### Defaults\n");
  const size_t end = readme.find("\n#", begin + 1);
  std::map<std::string, std::vector<std::string>> rows;
  size_t line = readme.find("\n| `--", begin);
  while (line < end) {
    const size_t stop = readme.find('\n', line + 1);
    std::vector<std::string> cells;
    for (size_t bar = readme.find('|', line); bar + 1 < stop; bar = readme.find('|', bar + 1)) {
      const size_t next = readme.find('|', bar + 1);
      if (next > stop) break;
      std::string cell = readme.substr(bar + 1, next - bar - 1);
      cell = cell.substr(cell.find_first_not_of(' '));
      cells.push_back(cell.substr(0, cell.find_last_not_of(' ') + 1));
    }
    if (!cells.empty()) rows[cells[0].substr(1, cells[0].size() - 2)] = cells;
    line = readme.find("\n| `--", stop);
  }
  return rows;
}

// A README number: "16", "0.7", "1e-6" or a power of two "2^24".
double readme_number(const std::string& s) {
  if (s.compare(0, 2, "2^") == 0) return std::ldexp(1.0, std::stoi(s.substr(2)));
  return std::stod(s);
}

// The README's copy of the table: a row per option of render with the
// table's default, values (ranges in order, or choices) and methods.
TEST(OptionTable, ReadmeDefaultsListEveryOptionOfRenderAsTheTableHasIt) {
  const auto rows = readme_defaults();
  size_t render_options = 0;
  for (const Option* o : kOptionTable) {
    if (std::string(o->commands).find("render") == std::string::npos) continue;
    ++render_options;
    SCOPED_TRACE(o->name);
    auto row = rows.find(o->name);
    ASSERT_NE(row, rows.end());
    ASSERT_EQ(row->second.size(), 5u);
    const std::string& def = row->second[1];
    const std::string& values = row->second[2];
    const std::string& methods = row->second[3];
    std::string names;
    for (size_t i = 0; i < kMethodNames.size(); ++i)
      if (o->methods & (1u << i)) names += (names.empty() ? "" : " ") + std::string(kMethodNames[i]);
    EXPECT_EQ(methods, o->methods == kEveryMethod ? "every method" : names);
    switch (o->kind) {
      case OptionKind::integer:
      case OptionKind::odd_integer:
      case OptionKind::real: {
        EXPECT_EQ(readme_number(def), o->number) << def;
        std::vector<double> bounds;
        for (size_t at = values.find('['); at != std::string::npos; at = values.find('[', at + 1)) {
          const size_t comma = values.find(',', at), close = values.find(']', at);
          bounds.push_back(readme_number(values.substr(at + 1, comma - at - 1)));
          bounds.push_back(readme_number(values.substr(comma + 2, close - comma - 2)));
        }
        std::vector<double> expected;
        for (const OptionRange& r : o->ranges)
          if (r.methods) expected.insert(expected.end(), {r.lo, r.hi});
        EXPECT_EQ(bounds, expected) << values;
        EXPECT_EQ(values.compare(0, 4, "odd,") == 0, o->kind == OptionKind::odd_integer) << values;
        EXPECT_EQ(values.compare(0, 5, "0 or ") == 0, o->zero_is_automatic) << values;
        break;
      }
      case OptionKind::choice: {
        EXPECT_EQ(def, "`" + std::string(o->choices[size_t(o->number)]) + "`");
        std::string list;
        for (const char* c : o->choices)
          if (c) list += (list.empty() ? "`" : ", `") + std::string(c) + "`";
        EXPECT_EQ(values, list);
        break;
      }
      case OptionKind::text:
        EXPECT_EQ(def, o->text[0] ? "`" + std::string(o->text) + "`" : std::string("none"));
        break;
      case OptionKind::flag:
        EXPECT_EQ(def, "off");
        EXPECT_EQ(values, "a flag");
        break;
    }
  }
  EXPECT_EQ(rows.size(), render_options);
}

}  // namespace
}  // namespace ps
