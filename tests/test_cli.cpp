// The program as a user drives it: help, exit statuses, one-line errors
// naming the file, refusals of scenes that cannot render, determinism of
// the written EXR, and the compare command's output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "cli_runner.h"
#include "geometry/bvh.h"
#include "image/exr_io.h"
#include "io/rays_hits.h"
#include "math/rng.h"
#include "scene/gltf_reader.h"

namespace ps {
namespace {

using testing::CliResult;
using testing::count_lines;
using testing::read_file_bytes;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;


TEST(Cli, HelpListsCommandsAndEveryDefault) {
  CliResult top = run_cli("--help");
  EXPECT_EQ(top.status, 0);
  for (const char* word : {"render", "trace-rays", "compare", "info", "exit status"})
    EXPECT_NE(top.output.find(word), std::string::npos) << word;
  CliResult render = run_cli("render --help");
  EXPECT_EQ(render.status, 0);
  for (const char* word : {"--method", "--spp", "--width", "--height", "--seed", "--out", "[16]", "[pt]"})
    EXPECT_NE(render.output.find(word), std::string::npos) << word;
}

TEST(Cli, BadArgumentsExitWithStatusTwoAndOneLine) {
  const std::string scene = source_path("scenes/cornell.gltf");
  const std::vector<std::string> cases = {
       std::string("frobnicate"), "render", "render " + scene + " --spp 0", "render " + scene + " --spp many",
        "render " + scene + " --width -3", "render " + scene + " --method nonsense", "render " + scene + " --bogus 1",
        "render " + scene + " --seed", "compare only-one.exr", "render " + scene + " --exposure nan"};
  for (const std::string& args : cases) {
    CliResult r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << args << "\n" << r.output;
  }
}

TEST(Cli, MissingSceneFileIsNamed) {
  CliResult r = run_cli("render /nonexistent/scene.gltf");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/nonexistent/scene.gltf"), std::string::npos) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
}

// Every Khronos sample lacks a camera or an emitter: render refuses it with
// that reason; the geometry-only commands accept it.
TEST(Cli, SamplesWithoutCameraOrEmitterAreRefusedForRendering) {
  const char* samples[] = {"Triangle.gltf", "Box.gltf", "Cameras.gltf", "SimpleSparseAccessor.gltf"};
  std::string dir = scratch_dir("samples");
  for (const char* s : samples) {
    std::string path = source_path(std::string("tests/data/gltf-samples/") + s);
    CliResult r = run_cli("render " + path + " --quiet --out " + dir + "/x.exr");
    EXPECT_EQ(r.status, 2) << s << "\n" << r.output;
    bool reason = r.output.find("no camera") != std::string::npos || r.output.find("no emitter") != std::string::npos;
    EXPECT_TRUE(reason) << s << "\n" << r.output;
    CliResult info = run_cli("info " + path);
    EXPECT_EQ(info.status, 0) << s << "\n" << info.output;
  }
}

// Same seed and arguments: the same EXR bit for bit, but for the bytes of
// the measured render time (the one header field a run cannot repeat; see
// notes/formats.md). Another seed: other pixels.
TEST(Cli, RenderIsBitIdenticalForTheSameSeedAndCompareReportsZero) {
  std::string dir = scratch_dir("determinism");
  std::string base = "render " + source_path("scenes/cornell.gltf") + " --method pt --spp 2 --width 24 --height 24 --quiet";
  ASSERT_EQ(run_cli(base + " --seed 5 --out " + dir + "/a.exr").status, 0);
  std::filesystem::rename(dir + "/a.exr", dir + "/b.exr");
  ASSERT_EQ(run_cli(base + " --seed 5 --out " + dir + "/a.exr").status, 0);
  ASSERT_EQ(run_cli(base + " --seed 6 --out " + dir + "/c.exr").status, 0);
  std::string fa = read_file_bytes(dir + "/a.exr"), fb = read_file_bytes(dir + "/b.exr");
  ASSERT_FALSE(fa.empty());
  ASSERT_EQ(fa.size(), fb.size());
  size_t timing = fa.find("render_seconds");
  ASSERT_NE(timing, std::string::npos);
  for (size_t k = 0; k < fa.size(); ++k) {
    if (fa[k] != fb[k]) {
      EXPECT_TRUE(k > timing && k < timing + 64) << "byte " << k << " differs outside render_seconds";
    }
  }
  Image a = read_exr(dir + "/a.exr"), b = read_exr(dir + "/b.exr"), c = read_exr(dir + "/c.exr");
  ASSERT_EQ(a.rgb.size(), size_t(3 * 24 * 24));
  EXPECT_EQ(std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)), 0);
  EXPECT_NE(std::memcmp(a.rgb.data(), c.rgb.data(), a.rgb.size() * sizeof(float)), 0);

  CliResult same = run_cli("compare " + dir + "/a.exr " + dir + "/b.exr");
  EXPECT_EQ(same.status, 0);
  EXPECT_NE(same.output.find("rmse: 0\n"), std::string::npos) << same.output;
  EXPECT_NE(same.output.find("max_abs: 0\n"), std::string::npos) << same.output;
  CliResult other = run_cli("compare " + dir + "/a.exr " + dir + "/c.exr");
  EXPECT_EQ(other.output.find("rmse: 0\n"), std::string::npos) << other.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/a.png"));
  for (const char* metric : {"rmse: ", "relmse: ", "mae: ", "max_abs: ", "mean_r: ", "mean_g: ", "mean_b: "})
    EXPECT_NE(other.output.find(metric), std::string::npos) << metric;
}


// The value of "name: value" in compare's output ("" when absent).
std::string field(const std::string& output, const std::string& name) {
  const size_t at = output.find("\n" + name + ": ");
  if (at == std::string::npos) return "";
  const size_t start = at + name.size() + 3;
  return output.substr(start, output.find('\n', start) - start);
}

// Cornell with its lamp 5 % brighter: the same file but emissiveStrength.
std::string brighter_cornell(const std::string& dir) {
  std::string gltf = read_file_bytes(source_path("scenes/cornell.gltf"));
  const std::string from = "\"emissiveStrength\": 4.25";
  const size_t at = gltf.find(from);
  EXPECT_NE(at, std::string::npos) << "the Cornell lamp's strength moved";
  if (at != std::string::npos) gltf.replace(at, from.size(), "\"emissiveStrength\": 4.4625");
  const std::string path = dir + "/cornell_brighter.gltf";
  std::ofstream(path, std::ios::binary) << gltf;
  return path;
}

// compare's noise-aware verdict: two path-traced renders with other seeds
// are the same image up to noise; the lamp 5 % brighter is not; the same
// seed twice gets no verdict, and says why. (Seeds 1 and 2 at this size are
// one of the false alarms, 0.8 % of independent pairs: z_shift = -3.05,
// p_value_shift = 0.002; any fixed pair is a fixed test, and 3 and 4 is not one.)
TEST(Cli, CompareGivesANoiseAwareVerdict) {
  const std::string dir = scratch_dir("compare-verdict");
  const std::string base = " --method pt --spp 256 --width 32 --height 32 --quiet";
  ASSERT_EQ(run_cli("render " + source_path("scenes/cornell.gltf") + base + " --seed 3 --out " + dir + "/a.exr").status, 0);
  ASSERT_EQ(run_cli("render " + source_path("scenes/cornell.gltf") + base + " --seed 4 --out " + dir + "/b.exr").status, 0);
  ASSERT_EQ(run_cli("render " + brighter_cornell(dir) + base + " --seed 4 --out " + dir + "/c.exr").status, 0);

  const CliResult same = run_cli("compare " + dir + "/a.exr " + dir + "/b.exr");
  EXPECT_EQ(same.status, 0) << same.output;
  EXPECT_EQ(field(same.output, "noise"), "sigma of both images");
  for (const char* name : {"z_rms", "z_max", "frac_z_gt_3", "p_value", "p_value_shift", "p_value_max"})
    EXPECT_FALSE(field(same.output, name).empty()) << name << "\n" << same.output;
  EXPECT_EQ(field(same.output, "false_alarm_rate"), "0.01");
  EXPECT_EQ(field(same.output, "consistent"), "yes") << same.output;

  const CliResult brighter = run_cli("compare " + dir + "/a.exr " + dir + "/c.exr");
  EXPECT_EQ(brighter.status, 0);
  EXPECT_EQ(field(brighter.output, "consistent"), "no") << brighter.output;

  const CliResult twice = run_cli("compare " + dir + "/b.exr " + dir + "/c.exr");
  EXPECT_EQ(field(twice.output, "consistent"), "none") << twice.output;
  EXPECT_NE(field(twice.output, "reason").find("both runs used seed 4"), std::string::npos) << twice.output;
}

// Two UPS runs of the same settings are compared like with like over tiles;
// a UPS image against a path-traced one gets no verdict.
TEST(Cli, CompareOfTwoUpsRunsIsLikeWithLike) {
  const std::string dir = scratch_dir("compare-ups");
  const std::string base = "render " + source_path("scenes/cornell.gltf") +
                           " --method ups --iterations 4 --photons 2000 --width 120 --height 96 --quiet";
  ASSERT_EQ(run_cli(base + " --seed 1 --out " + dir + "/a.exr").status, 0);
  ASSERT_EQ(run_cli(base + " --seed 2 --out " + dir + "/b.exr").status, 0);
  ASSERT_EQ(run_cli("render " + source_path("scenes/cornell.gltf") +
                    " --method pt --spp 4 --width 120 --height 96 --quiet --seed 3 --out " + dir + "/pt.exr").status, 0);
  const CliResult pair = run_cli("compare " + dir + "/a.exr " + dir + "/b.exr");
  EXPECT_EQ(pair.status, 0);
  EXPECT_EQ(field(pair.output, "noise").rfind("pair: like with like, two ups runs of the same settings", 0), 0u)
      << pair.output;
  EXPECT_EQ(field(pair.output, "tiles"), "20 (16x16 pixels, 8 apart)");
  EXPECT_EQ(field(pair.output, "consistent"), "yes") << pair.output;
  const CliResult mixed = run_cli("compare " + dir + "/pt.exr " + dir + "/a.exr");
  EXPECT_EQ(field(mixed.output, "consistent"), "none") << mixed.output;
  EXPECT_NE(field(mixed.output, "reason").find("a.exr is an SPPM image"), std::string::npos) << mixed.output;
}

// compare names the file in its size and non-finite messages.
TEST(Cli, CompareNamesTheFileInItsErrors) {
  const std::string dir = scratch_dir("compare-errors");
  write_exr(dir + "/small.exr", Image(4, 4));
  write_exr(dir + "/wide.exr", Image(8, 4));
  Image bad(4, 4);
  bad.pixel(1, 2)[2] = std::nanf("");
  write_exr(dir + "/bad.exr", bad);
  CliResult r = run_cli("compare " + dir + "/small.exr " + dir + "/wide.exr");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "photonshoot compare: image sizes differ: " + dir + "/small.exr is 4x4, " + dir +
                          "/wide.exr is 8x4\n");
  r = run_cli("compare " + dir + "/small.exr " + dir + "/bad.exr");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "photonshoot compare: " + dir + "/bad.exr: pixel (1, 2) channel B is nan\n");
}

// SPPM's side files: the convergence CSV with a row per checkpoint, the
// checkpoint images, the statistics and the oracle dumps.
TEST(Cli, UpsWritesConvergenceCheckpointsStatsAndDumps) {
  std::string dir = scratch_dir("ups-files");
  std::string scene = source_path("scenes/cornell.gltf");
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 4 --width 16 --height 16 --quiet --out " + dir + "/ref.exr").status, 0);
  CliResult r = run_cli("render " + scene + " --method ups --iterations 5 --photons 2000 --width 16 --height 16 --quiet" +
                        " --reference " + dir + "/ref.exr --stats " + dir + "/s.json --dump " + dir + "/dump --out " + dir +
                        "/ups.exr");
  ASSERT_EQ(r.status, 0) << r.output;
  std::string csv = read_file_bytes(dir + "/ups.convergence.csv");
  EXPECT_EQ(csv.compare(0, 47, "iteration,photon_paths,render_seconds,rmse,relm"), 0) << csv;
  EXPECT_EQ(count_lines(csv), 5) << csv;  // header + iterations 1, 2, 4 and the last, 5
  EXPECT_NE(csv.find("\n4,8000,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n5,10000,"), std::string::npos) << csv;
  for (const char* f : {"/ups.iter0001.exr", "/ups.iter0002.exr", "/ups.iter0004.exr", "/dump/radius.exr",
                        "/dump/photon_count.exr", "/dump/flux.exr", "/dump/hit_points.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir + f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir + "/ups.iter0005.exr"));
  std::string hits = read_file_bytes(dir + "/dump/hit_points.csv");
  EXPECT_GT(count_lines(hits), 200);  // nearly every one of the 256 pixels sees a diffuse surface
  std::string stats = read_file_bytes(dir + "/s.json");
  for (const char* key : {"\"visible_share\"", "\"photon_paths\": 10000", "\"initial_radius\"", "\"peak_memory_mib\"",
                          "\"photon_pass_seconds\""})
    EXPECT_NE(stats.find(key), std::string::npos) << key;
  Image radius = read_exr(dir + "/dump/radius.exr");
  EXPECT_EQ(radius.width, 16);
}

// A chain method's dump holds both flux sums: with R, N_paths and the
// chain's display scale from the dump alone, (tau_UPS + scale tau_chain) /
// (pi R^2 N_paths) is the image's photon part. The Door's camera sees no
// emitter, so that is nearly every pixel's whole value (the eye pass adds
// emission seen directly, never subtracts).
TEST(Cli, ChainDumpHoldsBothFluxSumsThatMakeTheImage) {
  std::string dir = scratch_dir("chain-dump");
  CliResult r = run_cli("render " + source_path("scenes/door.gltf") +
                        " --method ours --preprocess-passes 2 --iterations 5 --photons 3000 --width 24 --height 18" +
                        " --quiet --dump " + dir + "/dump --out " + dir + "/ours.exr");
  ASSERT_EQ(r.status, 0) << r.output;
  const Image image = read_exr(dir + "/ours.exr"), radius = read_exr(dir + "/dump/radius.exr");
  const Image tau_uniform = read_exr(dir + "/dump/flux.exr"), tau_chain = read_exr(dir + "/dump/flux_chain.exr");
  double scale = 0, paths = 0;
  for (const auto& [key, value] : tau_chain.metadata) {
    if (key == "image_scale") scale = std::stod(value);
    if (key == "photon_paths") paths = std::stod(value);
  }
  ASSERT_GT(scale, 0);
  EXPECT_EQ(paths, 5 * 3000);
  size_t equal = 0, chain_lit = 0;
  for (size_t i = 0; i < image.rgb.size(); ++i) {
    const double R = radius.rgb[i], L = image.rgb[i];
    const double photon_part = (double(tau_uniform.rgb[i]) + scale * tau_chain.rgb[i]) / (M_PI * R * R * paths);
    chain_lit += tau_chain.rgb[i] > 0;
    EXPECT_LE(photon_part, L * (1 + 1e-5) + 1e-30) << i;
    equal += std::abs(photon_part - L) <= 1e-5 * L + 1e-30;
  }
  EXPECT_GT(chain_lit, image.rgb.size() / 4);
  EXPECT_GT(equal, image.rgb.size() * 95 / 100);
}

TEST(Cli, UpsRefusesAnEndlessRunAndAReferenceOfAnotherSize) {
  std::string dir = scratch_dir("ups-refusals");
  std::string scene = source_path("scenes/cornell.gltf");
  CliResult endless = run_cli("render " + scene + " --method ups --iterations 0 --quiet --out " + dir + "/a.exr");
  EXPECT_EQ(endless.status, 2);
  EXPECT_NE(endless.output.find("never ends"), std::string::npos) << endless.output;
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 1 --width 8 --height 8 --quiet --out " + dir + "/ref.exr").status, 0);
  CliResult size = run_cli("render " + scene + " --method ups --width 16 --height 16 --quiet --reference " + dir +
                           "/ref.exr --out " + dir + "/b.exr");
  EXPECT_EQ(size.status, 2);
  EXPECT_NE(size.output.find("ref.exr"), std::string::npos) << size.output;
}

// The Markov-chain methods from the command line: the paper's maps and the
// photon distribution in the dumps, the chain's figures in the statistics,
// and their parameters checked.
TEST(Cli, OursDumpsItsMapsAndReportsTheChain) {
  std::string dir = scratch_dir("ours-files");
  std::string scene = source_path("scenes/cornell.gltf");
  CliResult r = run_cli("render " + scene + " --method ours --preprocess-passes 2 --iterations 4 --photons 2000" +
                        " --width 16 --height 16 --quiet --stats " + dir + "/s.json --dump " + dir + "/dump --out " + dir + "/o.exr");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"visual_raw", "visual", "density_raw", "density", "scale", "scalar", "photon_distribution"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/dump/" + f + ".exr")) << f;
    EXPECT_TRUE(std::filesystem::exists(dir + "/dump/" + f + ".png")) << f;
  }
  std::string stats = read_file_bytes(dir + "/s.json");
  for (const char* key : {"\"acceptance_rate\"", "\"mutation_size\"", "\"exchanges\"", "\"image_scale\"",
                          "\"chain_recorded_visible_share\"", "\"chain_candidates_visible_share_rvis\"", "\"chain_passes\"",
                          "\"map_seconds\""})
    EXPECT_NE(stats.find(key), std::string::npos) << key;
}

TEST(Cli, ChainParametersAreChecked) {
  std::string dir = scratch_dir("chain-args");
  std::string base = "render " + source_path("scenes/cornell.gltf") + " --width 8 --height 8 --iterations 1 --quiet --out " + dir + "/x.exr";
  for (const std::string& bad : {std::string(" --method rapt --exchange sometimes"), std::string(" --method ours --normalization later"),
                                 std::string(" --method ours --median-window 4"), std::string(" --method ours --rho-mid mode"),
                                 std::string(" --method ours --delta 1.5"), std::string(" --method ours --visibility-radius 1e-9")}) {
    CliResult r = run_cli(base + bad);
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << bad << "\n" << r.output;
  }
}

// trace-rays writes exactly the hits of notes/formats.md: checked
// against the brute-force tracer, ray by ray.
// The JSON text of a --stats file from `"counters": {` to `"timings"` (""
// when absent): the counters as the program wrote them.
std::string counters_text(const std::string& json) {
  const size_t at = json.find("\"counters\": {"), end = json.find("\"timings\": {");
  if (at == std::string::npos || end == std::string::npos || end < at) return "";
  return json.substr(at, end - at);
}

std::string header_value(const Image& image, const std::string& key) {
  for (const auto& [k, v] : image.metadata)
    if (k == key) return v;
  return "<absent>";
}

// --plain (the plain tier) for every method: the same pixels and the same
// counters as the default, bit for bit, and recorded in the EXR header and
// in --stats; trace-rays and trace-photons write the same files with it.
TEST(Cli, PlainTierChangesNothingButIsRecorded) {
  const std::string dir = scratch_dir("plain-tier");
  const std::string door = source_path("scenes/door.gltf");
  for (const char* method : {"pt", "ups", "rapt", "ours", "eyelight"}) {
    const bool seeded = std::string(method) != "eyelight";
    const std::string base = "render " + door + " --method " + method + " --width 24 --height 16" +
                             (seeded ? " --seed 3 --quiet" : "") +
                             (std::string(method) == "ours" ? " --iterations 3 --preprocess-passes 1" : "") +
                             (std::string(method) == "ups" || std::string(method) == "rapt" ? " --iterations 3" : "") +
                             (std::string(method) != "pt" && seeded ? " --photons 3000" : "");
    const std::string fast = dir + "/" + method + "_fast", plain = dir + "/" + method + "_plain";
    ASSERT_EQ(run_cli(base + " --out " + fast + ".exr --stats " + fast + ".json").status, 0) << method;
    ASSERT_EQ(run_cli(base + " --plain --out " + plain + ".exr --stats " + plain + ".json").status, 0) << method;
    const Image a = read_exr(fast + ".exr"), b = read_exr(plain + ".exr");
    ASSERT_EQ(a.rgb.size(), b.rgb.size()) << method;
    EXPECT_EQ(std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)), 0) << method;
    EXPECT_EQ(header_value(a, "plain"), "") << method;
    EXPECT_EQ(header_value(b, "plain"), "1") << method;
    const std::string sa = read_file_bytes(fast + ".json"), sb = read_file_bytes(plain + ".json");
    EXPECT_NE(sa.find("\"plain\": \"\""), std::string::npos) << method;
    EXPECT_NE(sb.find("\"plain\": \"1\""), std::string::npos) << method;
    const std::string counters = counters_text(sa);
    EXPECT_NE(counters.find("bvh_nodes"), std::string::npos) << method;
    EXPECT_EQ(counters, counters_text(sb)) << method;
  }
  // trace-rays: the camera's own rays and rays from inside the room.
  Rng rng(23);
  std::vector<Ray> rays;
  for (int i = 0; i < 3000; ++i) {
    Ray r;
    r.o = Vec3(4 * rng.uniform() - 2, 3 * rng.uniform(), 4 * rng.uniform() - 2);
    r.d = normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
    rays.push_back(r);
  }
  write_rays(dir + "/in.rays", rays);
  ASSERT_EQ(run_cli("trace-rays " + door + " " + dir + "/in.rays " + dir + "/fast.hits").status, 0);
  ASSERT_EQ(run_cli("trace-rays " + door + " " + dir + "/in.rays " + dir + "/plain.hits --plain").status, 0);
  const std::string hits = read_file_bytes(dir + "/fast.hits");
  EXPECT_EQ(hits.size(), rays.size() * 8);  // t and triangle per ray
  EXPECT_EQ(hits, read_file_bytes(dir + "/plain.hits"));
  // trace-photons: one UPS pass's first 2000 paths.
  const std::string photons = "trace-photons " + door + " " + dir + "/pass.u ";
  ASSERT_EQ(run_cli(photons + dir + "/fast.photons --write-u 2000 --seed 4 --pass 1").status, 0);
  ASSERT_EQ(run_cli(photons + dir + "/plain.photons --plain").status, 0);
  const std::string deposits = read_file_bytes(dir + "/fast.photons");
  EXPECT_GT(deposits.size(), size_t(2000));
  EXPECT_EQ(deposits, read_file_bytes(dir + "/plain.photons"));
}

TEST(Cli, TraceRaysMatchesBruteForceAndRefusesABrokenRaysFile) {
  std::string dir = scratch_dir("trace-rays");
  std::string scene_path = source_path("scenes/cornell.gltf");
  Scene scene = read_gltf(scene_path);
  Rng rng(17);
  std::vector<Ray> rays;
  for (int i = 0; i < 2000; ++i) {
    Ray r;
    r.o = Vec3(0.556f * rng.uniform(), 0.5488f * rng.uniform(), -0.5f + 1.06f * rng.uniform());
    r.d = normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
    if (i % 7 == 0) r.tmax = 0.1f;
    rays.push_back(r);
  }
  write_rays(dir + "/in.rays", rays);
  CliResult r = run_cli("trace-rays " + scene_path + " " + dir + "/in.rays " + dir + "/out.hits");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("rays: 2000\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mrays_per_second: "), std::string::npos) << r.output;
  std::vector<HitRecord> hits = read_hits(dir + "/out.hits");
  ASSERT_EQ(hits.size(), rays.size());
  int mismatches = 0, found = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    Hit h;
    bool hit = intersect_brute_force(scene.triangles, scene.degenerate, rays[i], &h);
    found += hit;
    mismatches += hit ? (hits[i].triangle != h.triangle || hits[i].t != h.t) : (hits[i].triangle != -1 || !std::isinf(hits[i].t));
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(found, 500);
  { std::ofstream(dir + "/bad.rays", std::ios::binary) << std::string(33, '\0'); }
  CliResult bad = run_cli("trace-rays " + scene_path + " " + dir + "/bad.rays " + dir + "/bad.hits");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("bad.rays: size 33 is not a multiple of 32"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace ps
