// The conformance set (notes/formats.md, "Conformance set"), read from what
// the ctest ConformanceRuns (tests/conformance/run_conformance.sh) left in
// BUILD/test-data/conformance: every branch of the photon path, of the
// gather and of the eye path reached at least 100 times over the set, each
// scene the branches it is built for; the gather of the notes, done here
// from the exchange files alone, gives the dumps' statistics bit for bit.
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
#include "conformance_files.h"
#include "geometry/triangle_intersect.h"
#include "image/exr_io.h"
#include "io/photon_paths.h"
#include "paper/sppm_equations.h"
#include "scene/gltf_reader.h"
#include "sppm/photon_path.h"
#include "util/json_reader.h"

namespace ps {
namespace {

using testing::CsvHitPoint;
using testing::json_count;
using testing::read_hit_points;
using testing::read_json;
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

}  // namespace
}  // namespace ps
