// The conformance set (notes/formats.md, "Conformance set"), read from what
// the ctest ConformanceRuns (tests/conformance/run_conformance.sh) left in
// BUILD/test-data/conformance: every branch of the photon path, of the
// gather and of the eye path reached at least 100 times over the set, each
// scene the branches it is built for; the gather of the notes, done here
// from the exchange files alone, gives the dumps' statistics bit for bit.
// Also the end-to-end halves of issue 24's part 5: the frozen f of Eq. (11)
// after ten chain passes, the median filters in the dumped maps, and M(p)
// as a maximum, each from the command line's outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "geometry/triangle_intersect.h"
#include "image/exr_io.h"
#include "io/photon_paths.h"
#include "paper/sppm_equations.h"
#include "scene/gltf_reader.h"
#include "sppm/photon_path.h"
#include "util/json_reader.h"

namespace ps {
namespace {

using testing::read_file_bytes;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;

const std::string kRuns = std::string(PHOTONSHOOT_TEST_DATA_DIR) + "/conformance";

// The scenes of tests/conformance/conformance.conf, in its order.
std::vector<std::string> listed_scenes() {
  std::ifstream in(source_path("tests/conformance/conformance.conf"));
  std::vector<std::string> names;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    names.push_back(line.substr(0, line.find(' ')));
  }
  return names;
}

JsonValue read_json(const std::string& path) {
  const std::string text = read_file_bytes(path);
  JsonParseResult r = parse_json(text.data(), text.size(), 16);
  if (!r.ok) ADD_FAILURE() << path << ": " << r.error;
  return r.root;
}

uint64_t json_count(const JsonValue& object, const std::string& key) {
  const JsonValue* v = json_member(object, key);
  if (!v) {
    ADD_FAILURE() << "no " << key;
    return 0;
  }
  return uint64_t(v->number);
}

// One hit point of hit_points.csv.
struct CsvHitPoint {
  int pixel = 0;
  Vec3 p, n;
  Rgb beta;
  uint32_t material = 0;
};

std::vector<CsvHitPoint> read_hit_points(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "pixel,x,y,px,py,pz,nx,ny,nz,beta_r,beta_g,beta_b,material") << path;
  std::vector<CsvHitPoint> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) f.push_back(cell);
    if (f.size() != 13) {
      ADD_FAILURE() << path << ": " << line;
      continue;
    }
    CsvHitPoint h;
    h.pixel = std::atoi(f[0].c_str());
    h.p = Vec3(std::strtof(f[3].c_str(), nullptr), std::strtof(f[4].c_str(), nullptr), std::strtof(f[5].c_str(), nullptr));
    h.n = Vec3(std::strtof(f[6].c_str(), nullptr), std::strtof(f[7].c_str(), nullptr), std::strtof(f[8].c_str(), nullptr));
    h.beta = Rgb(std::strtod(f[9].c_str(), nullptr), std::strtod(f[10].c_str(), nullptr), std::strtod(f[11].c_str(), nullptr));
    h.material = uint32_t(std::strtoul(f[12].c_str(), nullptr, 10));
    out.push_back(h);
  }
  return out;
}

// The branches of the gather and of the eye path, counted from a scene's
// exchange files (notes/formats.md, "Conformance set").
enum class Other : int {
  gather_counted, gather_behind, gather_counted_shading_not_one, gather_counted_beta_not_one,
  gather_counted_on_emitter, pixels_without_hit_point,
  eye_direct, eye_through_specular, eye_emitter_direct, eye_emitter_through_specular,
  eye_roulette_survived, eye_roulette_ended, count
};
constexpr const char* kOtherNames[] = {
    "gather_counted", "gather_behind", "gather_counted_shading_not_one", "gather_counted_beta_not_one",
    "gather_counted_on_emitter", "pixels_without_hit_point",
    "eye_direct", "eye_through_specular", "eye_emitter_direct", "eye_emitter_through_specular",
    "eye_roulette_survived", "eye_roulette_ended"};
constexpr size_t kOthers = size_t(Other::count);

struct SceneCoverage {
  std::array<uint64_t, kPhotonBranches> photon{};
  std::array<uint64_t, kOthers> other{};
};

// What the gather of the notes gives for one scene: M and phi per hit
// point, from pass1.photons at hit_points.csv with the run's R_0.
struct Gather {
  std::vector<double> M;
  std::vector<Rgb> phi;
};


// The unit front normal of any triangle of material `material` (the
// conformance scenes' lamps are flat rectangles).
Vec3 front_normal_of(const Scene& scene, uint32_t material) {
  for (size_t t = 0; t < scene.triangles.size(); ++t)
    if (scene.material_of[t] == material) return unit_normal(scene.triangles[t]);
  return Vec3();
}

// The gather of notes/formats.md ("The gather"), brute force, in the
// notes' arithmetic, counting its branches into *c.
Gather gather(const Scene& scene, const std::vector<CsvHitPoint>& hit_points, const PhotonDeposits& deposits, double R0,
              SceneCoverage* c) {
  Gather g;
  g.M.assign(hit_points.size(), 0.0);
  g.phi.assign(hit_points.size(), Rgb());
  const Real r = Real(R0);
  for (const PhotonDepositRecord& d : deposits.deposits) {
    for (size_t j = 0; j < hit_points.size(); ++j) {
      const CsvHitPoint& h = hit_points[j];
      const Vec3 v = d.p - h.p;
      if (!(dot(v, v) <= r * r)) continue;
      if (!(dot(d.wi, h.n) > 0)) {
        ++c->other[size_t(Other::gather_behind)];
        continue;
      }
      const Material& m = scene.materials[h.material];
      g.M[j] += 1;
      g.phi[j] += h.beta * ((((m.albedo / kPiD) * d.shading) * d.flux) * 1.0);
      ++c->other[size_t(Other::gather_counted)];
      if (d.shading != 1) ++c->other[size_t(Other::gather_counted_shading_not_one)];
      if (!(h.beta == Rgb(1.0))) ++c->other[size_t(Other::gather_counted_beta_not_one)];
      if (m.is_emitter()) ++c->other[size_t(Other::gather_counted_on_emitter)];
    }
  }
  return g;
}

// The eye path's branches seen in one scene's hit points.
void count_eye_paths(const std::string& name, const Scene& scene, const std::vector<CsvHitPoint>& hit_points,
                     int pixels, SceneCoverage* c) {
  c->other[size_t(Other::pixels_without_hit_point)] += uint64_t(pixels) - hit_points.size();
  for (const CsvHitPoint& h : hit_points) {
    const bool direct = h.beta == Rgb(1.0);
    ++c->other[size_t(direct ? Other::eye_direct : Other::eye_through_specular)];
    const Material& m = scene.materials[h.material];
    // Emission is seen from an emitter's front (its hit point's normal is
    // n_g turned to the eye).
    if (m.is_emitter() && (m.double_sided || dot(h.n, front_normal_of(scene, h.material)) > 0))
      ++c->other[size_t(direct ? Other::eye_emitter_direct : Other::eye_emitter_through_specular)];
    // eye_mirrors' reflectance is (0.75, 0.5, 0.25): without roulette
    // beta = (0.75^n, ...); each q is beta's red channel (below 0.95), so a
    // survivor's red channel is q x (1/q), 1 to rounding.
    if (name == "eye_mirrors" && !direct && std::abs(h.beta.r - 1) < 1e-12)
      ++c->other[size_t(Other::eye_roulette_survived)];
  }
  // The corridor is closed: an eye path leaves no hit point only when its
  // roulette ended it (or max-depth did, after 16 reflections).
  if (name == "eye_mirrors")
    c->other[size_t(Other::eye_roulette_ended)] += uint64_t(pixels) - hit_points.size();
}

struct SceneRun {
  std::string name;
  Scene scene;
  JsonValue trace, render;
  std::vector<CsvHitPoint> hit_points;
  PhotonDeposits deposits;
};

SceneRun read_run(const std::string& name) {
  SceneRun r{name, read_gltf(source_path("tests/data/conformance/" + name + ".gltf")), {}, {}, {}, {}};
  const std::string dir = kRuns + "/" + name;
  r.trace = read_json(dir + "/trace.json");
  r.render = read_json(dir + "/render.json");
  r.hit_points = read_hit_points(dir + "/dump/hit_points.csv");
  r.deposits = read_photon_deposits(dir + "/pass1.photons");
  return r;
}

// Counted once per test process: the gather is brute force.
const std::map<std::string, SceneCoverage>& coverage_of_the_set() {
  static std::map<std::string, SceneCoverage> all;
  if (!all.empty()) return all;
  for (const std::string& name : listed_scenes()) {
    SceneRun run = read_run(name);
    SceneCoverage& c = all[name];
    const JsonValue* branches = json_member(run.trace, "branches");
    EXPECT_TRUE(branches) << name;
    if (!branches) continue;
    for (size_t b = 0; b < kPhotonBranches; ++b) c.photon[b] = json_count(*branches, kPhotonBranchNames[b]);
    if (name == "roulette") {
      JsonValue edge = read_json(kRuns + "/roulette/edge.json");
      const JsonValue* e = json_member(edge, "branches");
      EXPECT_TRUE(e);
      for (size_t b = 0; e && b < kPhotonBranches; ++b) c.photon[b] += json_count(*e, kPhotonBranchNames[b]);
    }
    const JsonValue* counters = json_member(run.render, "counters");
    EXPECT_TRUE(counters) << name;
    if (!counters) continue;
    gather(run.scene, run.hit_points, run.deposits, json_member(*counters, "initial_radius")->number, &c);
    count_eye_paths(name, run.scene, run.hit_points, 32 * 32, &c);
  }
  return all;
}

// The table: every counter's total over the set, printed by the
// test (and copied into the closing note).
TEST(Conformance, EveryBranchIsReachedAHundredTimesOverTheSet) {
  const std::map<std::string, SceneCoverage>& all = coverage_of_the_set();
  ASSERT_EQ(all.size(), 11u) << "tests/conformance/conformance.conf lists the 11 scenes of notes/formats.md";
  std::printf("%-34s %10s\n", "branch", "total");
  for (size_t b = 0; b < kPhotonBranches; ++b) {
    uint64_t total = 0;
    for (const auto& [name, c] : all) total += c.photon[b];
    std::printf("%-34s %10llu\n", kPhotonBranchNames[b], (unsigned long long)total);
    // scatter_failed counts ends of measure zero (notes/formats.md).
    if (PhotonBranch(b) != PhotonBranch::scatter_failed) {
      EXPECT_GE(total, 100u) << kPhotonBranchNames[b];
    }
  }
  for (size_t o = 0; o < kOthers; ++o) {
    uint64_t total = 0;
    for (const auto& [name, c] : all) total += c.other[o];
    std::printf("%-34s %10llu\n", kOtherNames[o], (unsigned long long)total);
    EXPECT_GE(total, 100u) << kOtherNames[o];
  }
}

// Each scene reaches what it is built for on its own, so dropping one
// fails even where another scene happens to cover the same branch.
TEST(Conformance, EachSceneReachesTheBranchesItIsBuiltFor) {
  using B = PhotonBranch;
  const std::map<std::string, std::vector<B>> photon = {
      {"back_faces", {B::deposited_back, B::diffuse_back, B::mirror_back}},
      {"smooth_diffuse", {B::deposited_shading_between, B::deposited_shading_zero, B::diffuse_smooth,
                          B::diffuse_below_shading_horizon}},
      {"smooth_glass", {B::glass_about_ns, B::glass_below_shading_horizon, B::glass_redone_about_ng,
                        B::glass_total_internal_reflection}},
      {"smooth_mirror", {B::mirror_about_ns, B::mirror_below_shading_horizon, B::mirror_redone_about_ng}},
      {"double_sided_emitter", {B::emitted_back, B::deposited_on_emitter}},
      {"max_depth", {B::depth_reached, B::roulette_q_one}},
      {"roulette", {B::roulette_ended_u_equal_q}},
      {"behind_hit_point", {B::deposited_back}},
      {"background", {B::escaped}},
      {"eye_mirrors", {B::mirror_front}},
      {"eye_glass", {B::glass_entering, B::glass_leaving, B::glass_flat}}};
  const std::map<std::string, std::vector<Other>> other = {
      {"smooth_diffuse", {Other::gather_counted_shading_not_one}},
      {"double_sided_emitter", {Other::eye_emitter_direct, Other::gather_counted_on_emitter}},
      {"behind_hit_point", {Other::gather_behind}},
      {"background", {Other::pixels_without_hit_point}},
      {"eye_mirrors", {Other::eye_through_specular, Other::eye_emitter_through_specular,
                       Other::eye_roulette_survived, Other::eye_roulette_ended, Other::gather_counted_beta_not_one}},
      {"eye_glass", {Other::eye_through_specular, Other::eye_emitter_through_specular,
                     Other::gather_counted_beta_not_one}}};
  const std::map<std::string, SceneCoverage>& all = coverage_of_the_set();
  for (const auto& [name, branches] : photon) {
    ASSERT_EQ(all.count(name), 1u) << name << " is missing from tests/conformance/conformance.conf";
    for (B b : branches) {
      EXPECT_GE(all.at(name).photon[size_t(b)], 100u) << name << ": " << kPhotonBranchNames[size_t(b)];
    }
  }
  for (const auto& [name, branches] : other) {
    ASSERT_EQ(all.count(name), 1u) << name << " is missing from tests/conformance/conformance.conf";
    for (Other o : branches) {
      EXPECT_GE(all.at(name).other[size_t(o)], 100u) << name << ": " << kOtherNames[size_t(o)];
    }
  }
}

// The counters add up as notes/formats.md says, in every scene.
TEST(Conformance, PhotonBranchCountersAddUp) {
  using B = PhotonBranch;
  std::vector<std::string> runs;
  for (const std::string& name : listed_scenes()) runs.push_back(name + "/trace.json");
  runs.push_back("roulette/edge.json");
  for (const std::string& name : runs) {
    JsonValue trace = read_json(kRuns + "/" + name);
    const JsonValue* j = json_member(trace, "branches");
    ASSERT_TRUE(j) << name;
    auto n = [&](B b) { return json_count(*j, kPhotonBranchNames[size_t(b)]); };
    const uint64_t paths = json_count(trace, "paths"), deposits = json_count(trace, "deposits");
    EXPECT_EQ(n(B::emitted_front) + n(B::emitted_back), paths) << name;
    EXPECT_EQ(n(B::escaped) + n(B::depth_reached) + n(B::diffuse_below_shading_horizon) + n(B::scatter_failed) +
                  n(B::roulette_ended),
              paths)
        << name;
    EXPECT_EQ(n(B::deposited_front) + n(B::deposited_back), deposits) << name;
    EXPECT_EQ(n(B::deposited_shading_one) + n(B::deposited_shading_between) + n(B::deposited_shading_zero), deposits)
        << name;
    EXPECT_EQ(n(B::diffuse_front) + n(B::diffuse_back), n(B::diffuse_flat) + n(B::diffuse_smooth)) << name;
    const uint64_t mirror = n(B::mirror_front) + n(B::mirror_back);
    EXPECT_EQ(mirror, n(B::mirror_flat) + n(B::mirror_about_ns) + n(B::mirror_below_shading_horizon) +
                          n(B::mirror_redone_about_ng))
        << name;
    const uint64_t glass = n(B::glass_entering) + n(B::glass_leaving);
    EXPECT_EQ(glass, n(B::glass_reflected) + n(B::glass_refracted)) << name;
    EXPECT_EQ(glass, n(B::glass_flat) + n(B::glass_about_ns) + n(B::glass_below_shading_horizon) +
                         n(B::glass_redone_about_ng))
        << name;
    EXPECT_EQ(n(B::roulette_survived) + n(B::roulette_ended), n(B::diffuse_front) + n(B::diffuse_back) + mirror + glass)
        << name;
  }
}

// The gather as notes/formats.md states it, done here from pass1.photons and
// hit_points.csv alone, gives the dump's N and tau after Eq. (1), (13), (4)
// bit for bit, in every scene: with the eye throughput of the hit point
// (eye_mirrors, eye_glass), the shading ratio of the photon (smooth_diffuse)
// and the facing test (behind_hit_point) all as the notes say.
TEST(Conformance, GatheringThePhotonsFileAtTheDumpsHitPointsGivesItsStatistics) {
  for (const std::string& name : listed_scenes()) {
    SceneRun run = read_run(name);
    const JsonValue* counters = json_member(run.render, "counters");
    ASSERT_TRUE(counters) << name;
    const double R0 = json_member(*counters, "initial_radius")->number;
    SceneCoverage c;
    Gather g = gather(run.scene, run.hit_points, run.deposits, R0, &c);
    EXPECT_EQ(c.other[size_t(Other::gather_counted)], json_count(*counters, "photons_counted")) << name;
    EXPECT_EQ(run.deposits.deposits.size(), json_count(*counters, "photons_deposited")) << name;
    const Image count = read_exr(kRuns + "/" + name + "/dump/photon_count.exr");
    const Image flux = read_exr(kRuns + "/" + name + "/dump/flux.exr");
    std::vector<int> hit_point_of_pixel(size_t(count.width * count.height), -1);
    for (size_t j = 0; j < run.hit_points.size(); ++j) hit_point_of_pixel[size_t(run.hit_points[j].pixel)] = int(j);
    int differing = 0;
    for (size_t p = 0; p < hit_point_of_pixel.size(); ++p) {
      const int j = hit_point_of_pixel[p];
      SppmPixelStats s;
      s.R = R0;
      update_pixel_statistics(s, j >= 0 ? g.M[size_t(j)] : 0.0, j >= 0 ? g.phi[size_t(j)] : Rgb(), FluxSum::uniform,
                              RadiusRule::kz, 1, 0.7, radius_floor(R0));
      const float want[4] = {float(s.N), float(s.tau_uniform.r), float(s.tau_uniform.g), float(s.tau_uniform.b)};
      const float got[4] = {count.rgb[3 * p], flux.rgb[3 * p], flux.rgb[3 * p + 1], flux.rgb[3 * p + 2]};
      for (int k = 0; k < 4; ++k)
        if (want[k] != got[k] && differing++ < 5)
          ADD_FAILURE() << name << " pixel " << p << (k == 0 ? " N " : " tau ") << got[k] << ", the notes' gather "
                        << want[k];
    }
    EXPECT_EQ(differing, 0) << name;
  }
}

// Part 5 of issue 24: behaviours that one unit test each guarded, seen
// here end to end in the command line's outputs, on conformance scenes.

// A render of conformance scene `name` with `arguments` into a fresh
// directory *dir (stats.json, image.exr; "DIR" in `arguments` stands for
// it), its --stats parsed.
JsonValue render_conformance(const std::string& test, const std::string& name, std::string arguments,
                             std::string* dir) {
  *dir = scratch_dir("conformance_" + test);
  for (size_t at; (at = arguments.find("DIR")) != std::string::npos;) arguments.replace(at, 3, *dir);
  const auto r = run_cli("render " + source_path("tests/data/conformance/" + name + ".gltf") + " " + arguments +
                         " --seed 1 --quiet --stats " + *dir + "/stats.json --out " + *dir + "/image.exr");
  EXPECT_EQ(r.status, 0) << r.output;
  return read_json(*dir + "/stats.json");
}

std::vector<double> json_numbers(const JsonValue* array) {
  std::vector<double> out;
  if (!array) {
    ADD_FAILURE() << "no such array";
    return out;
  }
  for (const JsonValue& v : array->items) out.push_back(v.number);
  return out;
}

// Eq. (11)'s f is frozen at the end of the tenth chain pass
// (--normalization frozen): the chain passes' image_scale, f after each
// pass, moves until the tenth and stays from then on, while the running f
// keeps moving. (The unit test: Normalization.FrozenAtTheTenthIterationEndVersusRunning.)
TEST(ConformanceEndToEnd, FrozenFStopsMovingAtTheEndOfTheTenthChainPass) {
  const std::string args = "--method ours --preprocess-passes 1 --iterations 13 --photons 200 --width 16 --height 16";
  std::string dir;
  for (const char* mode : {"frozen", "running"}) {
    JsonValue stats = render_conformance(std::string("frozen_f_") + mode, "roulette",
                                         args + " --normalization " + mode, &dir);
    const JsonValue* counters = json_member(stats, "counters");
    ASSERT_TRUE(counters);
    const JsonValue* passes = json_member(*counters, "chain_passes");
    ASSERT_TRUE(passes);
    const std::vector<double> iteration = json_numbers(json_member(*passes, "iteration"));
    const std::vector<double> f = json_numbers(json_member(*passes, "image_scale"));
    ASSERT_EQ(f.size(), 12u) << mode;  // chain passes at iterations 2 .. 13
    ASSERT_EQ(iteration.front(), 2);
    for (size_t k = 1; k < 10; ++k) EXPECT_NE(f[k], f[k - 1]) << mode << ": chain pass " << k + 1;
    for (size_t k = 10; k < 12; ++k) {
      if (std::string(mode) == "frozen")
        EXPECT_EQ(f[k], f[9]) << "chain pass " << k + 1 << " moved the frozen f";
      else
        EXPECT_NE(f[k], f[k - 1]) << "chain pass " << k + 1 << " left the running f where it was";
    }
  }
}

// The median of the valid values among the window x window square about
// (x, y), truncated at the borders; an even count's median is the mean of
// its two middle values (notes/equations.md, "Post-processing").
double median_at(const std::vector<double>& v, const std::vector<bool>& valid, int width, int height, int x, int y,
                 int window) {
  std::vector<double> values;
  for (int yy = std::max(0, y - window / 2); yy <= std::min(height - 1, y + window / 2); ++yy)
    for (int xx = std::max(0, x - window / 2); xx <= std::min(width - 1, x + window / 2); ++xx)
      if (valid[size_t(yy * width + xx)]) values.push_back(v[size_t(yy * width + xx)]);
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : values[n / 2 - 1] / 2 + values[n / 2] / 2;
}

// Checks that `filtered` is the 3x3 median of `unfiltered` at every valid
// pixel (to float rounding: the dumps are float, the run's maps double) and
// returns how many pixels the filter moved by more than 1e-3.
int check_median(const std::string& what, const std::vector<double>& unfiltered, const Image& filtered,
                 const std::vector<bool>& valid) {
  int moved = 0, wrong = 0;
  for (int y = 0; y < filtered.height; ++y) {
    for (int x = 0; x < filtered.width; ++x) {
      const size_t p = size_t(y * filtered.width + x);
      if (!valid[p]) continue;
      const double want = median_at(unfiltered, valid, filtered.width, filtered.height, x, y, 3);
      if (std::abs(double(filtered.rgb[3 * p]) - want) > 1e-5 && wrong++ < 5)
        ADD_FAILURE() << what << " pixel " << p << ": " << filtered.rgb[3 * p] << ", the median " << want;
      moved += std::abs(unfiltered[p] - want) > 1e-3;
    }
  }
  EXPECT_EQ(wrong, 0) << what;
  return moved;
}

// The dumped V and D' of ours are the 3x3 median of the clamped,
// normalized visual_raw and of (density_raw / max)^0.7 (Sections 3.1,
// 3.2), pixel by pixel; the filters move many pixels, so a missing one
// fails. (The unit tests: ImportanceMaps.MedianRemovesASaltPixelFromV,
// ImportanceMaps.MedianRemovesASaltPixelFromTheDensity.)
TEST(ConformanceEndToEnd, DumpedMapsAreTheMedianFilteredRawMaps) {
  std::string dir;
  render_conformance("maps", "eye_mirrors",
                     "--method ours --preprocess-passes 1 --iterations 2 --photons 2000 --width 32 --height 32 "
                     "--median-window 3 --delta 0.3 --k 4 --rho-mid mean --dump DIR/dump",
                     &dir);
  const std::vector<CsvHitPoint> hit_points = read_hit_points(dir + "/dump/hit_points.csv");
  const Image visual_raw = read_exr(dir + "/dump/visual_raw.exr"), visual = read_exr(dir + "/dump/visual.exr");
  const Image density_raw = read_exr(dir + "/dump/density_raw.exr"), density = read_exr(dir + "/dump/density.exr");
  ASSERT_EQ(visual.width, 32);
  std::vector<bool> valid(32 * 32, false);
  for (const CsvHitPoint& h : hit_points) valid[size_t(h.pixel)] = true;
  double v_lo = INFINITY, v_hi = -INFINITY, d_hi = 0;
  for (size_t p = 0; p < valid.size(); ++p) {
    if (!valid[p]) continue;
    v_lo = std::min(v_lo, double(visual_raw.rgb[3 * p]));
    v_hi = std::max(v_hi, double(visual_raw.rgb[3 * p]));
    d_hi = std::max(d_hi, double(density_raw.rgb[3 * p]));
  }
  ASSERT_GT(v_hi, v_lo);
  ASSERT_GT(d_hi, 0);
  std::vector<double> v(valid.size(), 0.0), d(valid.size(), 0.0);
  for (size_t p = 0; p < valid.size(); ++p) {
    v[p] = std::clamp((double(visual_raw.rgb[3 * p]) - v_lo) / (v_hi - v_lo), 0.10, 0.85);  // the clamp after Eq. (8)
    d[p] = std::pow(double(density_raw.rgb[3 * p]) / d_hi, 0.7);                           // D' = (D / D_max)^0.7
  }
  EXPECT_GE(check_median("V", v, visual, valid), 20);
  EXPECT_GE(check_median("D'", d, density, valid), 20);
}

// M(p) is the largest m of the hit points a path's photons land near, over
// all its bounces, not their sum: so f of Eq. (11), the mean of M U over
// the uniform companion paths, cannot exceed the largest m of the scalar
// map. In the albedo-1 room every path leaves 16 photons, most of them
// near hit points, so a sum would put f far above it. (The unit test:
// PathTargets.ScalarImportanceIsTheLargestMOverAllBounces.)
TEST(ConformanceEndToEnd, NormalizationIsAMeanOfMaximaNotOfSums) {
  std::string dir;
  JsonValue stats = render_conformance("max_m", "max_depth",
                                       "--method ours --preprocess-passes 1 --iterations 2 --photons 500 "
                                       "--width 32 --height 32 --normalization running --dump DIR/dump",
                                       &dir);
  const JsonValue* counters = json_member(stats, "counters");
  ASSERT_TRUE(counters);
  const double f = json_member(*counters, "image_scale")->number;
  const Image scalar = read_exr(dir + "/dump/scalar.exr");
  const std::vector<CsvHitPoint> hit_points = read_hit_points(dir + "/dump/hit_points.csv");
  double m_max = 0, m_min = INFINITY;
  for (const CsvHitPoint& h : hit_points) {
    m_max = std::max(m_max, double(scalar.rgb[3 * size_t(h.pixel)]));
    m_min = std::min(m_min, double(scalar.rgb[3 * size_t(h.pixel)]));
  }
  ASSERT_GT(m_min, 0);  // so no pixel's m is floored to 1 (floored_scalar_importance)
  EXPECT_GT(f, 0.5 * m_min);
  EXPECT_LE(f, m_max * (1 + 1e-6)) << "f above every hit point's m: M(p) summed, not the largest";
}

}  // namespace
}  // namespace ps
