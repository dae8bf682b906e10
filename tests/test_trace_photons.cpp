// trace-photons and its files (issue 14 point 1; notes/formats.md, "Photon
// paths"): the deposits it writes for a UPS pass's vectors are bit for bit
// the ones that pass recorded; the .u and .photons layouts as documented,
// byte by byte; bad files refused with one line naming them (exit 2);
// --max-depth sets the layout; the same arguments give the same bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "binary_files.h"
#include "cli_runner.h"
#include "geometry/bvh.h"
#include "io/photon_paths.h"
#include "math/rng.h"
#include "scene/emitters.h"
#include "scene/gltf_reader.h"
#include "sppm/eye_pass.h"
#include "sppm/photon_gather.h"
#include "sppm/photon_path.h"
#include "sppm/uniform_photon_pass.h"
#include "util/error.h"

namespace ps {
namespace {

using testing::count_lines;
using testing::file_bytes;
using testing::input_error;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;
using testing::write_bytes;

// Little-endian bytes written by hand, independent of io/photon_paths.cpp.
void put(std::vector<unsigned char>* b, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) b->push_back((unsigned char)(v >> (8 * i)));
}
void put_f32(std::vector<unsigned char>* b, float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  put(b, u, 4);
}
void put_f64(std::vector<unsigned char>* b, double d) {
  uint64_t u;
  std::memcpy(&u, &d, 8);
  put(b, u, 8);
}
void put_text(std::vector<unsigned char>* b, const char* magic) { b->insert(b->end(), magic, magic + 8); }

// A .u file of `paths` vectors of `dimension` numbers, u[k][j] = value(k, j).
template <class F>
std::vector<unsigned char> u_file(uint32_t dimension, uint64_t paths, F value) {
  std::vector<unsigned char> b;
  put_text(&b, "PS-UVECS");
  put(&b, 1, 4);
  put(&b, dimension, 4);
  put(&b, paths, 8);
  for (uint64_t k = 0; k < paths; ++k)
    for (uint32_t j = 0; j < dimension; ++j) put_f32(&b, value(k, j));
  return b;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, 4) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, 8) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }
bool same_bits(const Rgb& a, const Rgb& b) { return same_bits(a.r, b.r) && same_bits(a.g, b.g) && same_bits(a.b, b.b); }

std::string cornell() { return source_path("scenes/cornell.gltf"); }

// The value of "name: value" in a command's output.
std::string printed(const std::string& output, const std::string& name) {
  const size_t at = output.find("\n" + name + ": ");
  const size_t begin = output.compare(0, name.size() + 2, name + ": ") == 0 ? name.size() + 2
                       : at == std::string::npos                        ? std::string::npos
                                                                        : at + name.size() + 3;
  if (begin == std::string::npos) return "";
  return output.substr(begin, output.find('\n', begin) - begin);
}

// A number of a flat JSON object, by key.
std::string json_number(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return "";
  size_t begin = at + key.size() + 3;
  while (json[begin] == ' ') ++begin;
  return json.substr(begin, json.find_first_of(",}\n", begin) - begin);
}

// The test: pass 3 of seed 7 on the Cornell box (its glass sphere
// bends and splits paths, so flux, bounce and triangle all vary; the
// shading field's bits are checked by DepositsFileLayoutIsTheDocumentedOne),
// traced by uniform_photon_pass against the eye pass's hit points; every
// path it traced (its test hook) against what trace-photons --write-u
// wrote, field by field, bit for bit; and the file's deposits recorded
// again give the pass's M and phi bit for bit.
TEST(TracePhotons, DepositsAreBitForBitWhatTheUpsPassRecorded) {
  const uint64_t seed = 7;
  const int64_t pass = 3, photons = 3000;
  const int max_depth = 16;
  Scene scene = read_gltf(cornell());
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, scene.cameras[0], 24, 24};
  EyePass eye = trace_eye_pass(ctx, seed, pass, max_depth);
  std::vector<Vec3> positions;
  std::vector<Real> radii;
  for (const HitPoint& hp : eye.hit_points) positions.push_back(hp.p), radii.push_back(Real(0.08));
  HitPointKdTree tree(positions, radii);
  PhotonSums sums;
  sums.reset(eye.hit_points.size());
  UniformPassCounters counters;
  std::vector<PhotonPath> traced;
  ASSERT_EQ(uniform_photon_pass(ctx, seed, pass, photons, max_depth, eye.hit_points, tree, Real(0.08), &sums,
                                &counters, Deadline(), &traced),
            photons);

  const std::string dir = scratch_dir("trace_photons_pass");
  testing::CliResult r = run_cli("trace-photons " + cornell() + " " + dir + "/pass.u " + dir +
                                 "/pass.photons --write-u 3000 --seed 7 --pass 3 --max-depth 16");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(printed(r.output, "paths"), "3000");
  EXPECT_EQ(printed(r.output, "deposits"), std::to_string(counters.photons_deposited));
  EXPECT_EQ(printed(r.output, "rays"), std::to_string(counters.rays));
  PhotonDeposits file = read_photon_deposits(dir + "/pass.photons");
  EXPECT_EQ(file.paths, uint64_t(photons));
  EXPECT_EQ(file.max_depth, uint32_t(max_depth));

  size_t next = 0, later = 0;
  std::vector<bool> triangles(scene.triangles.size());
  for (size_t k = 0; k < traced.size(); ++k) {
    for (const PhotonDeposit& d : traced[k].deposits) {
      ASSERT_LT(next, file.deposits.size());
      const PhotonDepositRecord& f = file.deposits[next++];
      SCOPED_TRACE("path " + std::to_string(k) + " bounce " + std::to_string(d.bounce));
      ASSERT_EQ(f.path, k);
      ASSERT_EQ(f.bounce, d.bounce);
      ASSERT_EQ(f.triangle, d.triangle);
      ASSERT_TRUE(same_bits(f.p, d.p));
      ASSERT_TRUE(same_bits(f.wi, d.wi));
      ASSERT_TRUE(same_bits(f.flux, d.flux));
      ASSERT_TRUE(same_bits(f.shading, d.shading));
      later += d.bounce > 0;
      triangles[size_t(d.triangle)] = true;
    }
  }
  EXPECT_EQ(next, file.deposits.size());
  EXPECT_GT(later, next / 3);  // bounces after the first
  size_t distinct = 0;
  for (bool t : triangles) distinct += t;
  EXPECT_GT(distinct, 30u);

  // The file alone, recorded as the pass records (Eq. (5)), gives its sums.
  PhotonSums again;
  again.reset(eye.hit_points.size());
  PhotonPath path;
  for (size_t i = 0; i < file.deposits.size();) {
    path.deposits.clear();
    const uint64_t k = file.deposits[i].path;
    for (; i < file.deposits.size() && file.deposits[i].path == k; ++i) {
      const PhotonDepositRecord& f = file.deposits[i];
      path.deposits.push_back(PhotonDeposit{f.p, f.wi, f.flux, f.shading, f.triangle, f.bounce});
    }
    record_photon_path(path, 1.0, eye.hit_points, tree, scene, &again);
  }
  size_t lit = 0;
  for (size_t j = 0; j < sums.M.size(); ++j) {
    ASSERT_TRUE(same_bits(again.M[j], sums.M[j])) << j;
    ASSERT_TRUE(same_bits(again.phi[j], sums.phi[j])) << j;
    lit += sums.M[j] > 0;
  }
  EXPECT_GT(lit, sums.M.size() / 2);
}

// Through the renderer itself: `render --method ups` of the same seed and
// photons deposits, over passes 1 and 2, what trace-photons gives for
// --pass 1 and --pass 2, and traces as many rays.
TEST(TracePhotons, PassesOneAndTwoDepositWhatTheRendererCounts) {
  const std::string dir = scratch_dir("trace_photons_render");
  testing::CliResult render = run_cli("render " + cornell() + " --method ups --iterations 2 --photons 1500 --seed 11" +
                                      " --width 16 --height 16 --quiet --out " + dir + "/ups.exr --stats " + dir +
                                      "/ups.json");
  ASSERT_EQ(render.status, 0) << render.output;
  const std::string json = testing::read_file_bytes(dir + "/ups.json");
  uint64_t deposits = 0, rays = 0;
  for (int pass : {1, 2}) {
    testing::CliResult r = run_cli("trace-photons " + cornell() + " " + dir + "/p.u " + dir +
                                   "/p.photons --write-u 1500 --seed 11 --pass " + std::to_string(pass));
    ASSERT_EQ(r.status, 0) << r.output;
    deposits += std::stoull(printed(r.output, "deposits"));
    rays += std::stoull(printed(r.output, "rays"));
  }
  EXPECT_EQ(json_number(json, "photons_deposited"), std::to_string(deposits));
  EXPECT_EQ(json_number(json, "photon_rays"), std::to_string(rays));
}

// The .u stream as notes/formats.md states it, written out here: PCG32
// seeded with mix_seed(seed ^ 0x70686f746f6e73, pass), stream 0, path k the
// next 5 + 4 x max-depth draws. --max-depth 4 makes 21 numbers per path
// (header and size say so), the same stream cut shorter; a file of another
// depth is refused naming it; its deposits never bounce past the depth.
TEST(TracePhotons, MaxDepthSetsTheLayoutOfTheDocumentedStream) {
  const std::string dir = scratch_dir("trace_photons_depth");
  for (int depth : {4, 16}) {
    testing::CliResult r = run_cli("trace-photons " + cornell() + " " + dir + "/d" + std::to_string(depth) + ".u " +
                                   dir + "/d" + std::to_string(depth) + ".photons --write-u 10 --seed 5 --pass 2" +
                                   " --max-depth " + std::to_string(depth));
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const std::vector<unsigned char> short_u = file_bytes(dir + "/d4.u");
  ASSERT_EQ(short_u.size(), 24u + 10u * 21u * 4u);
  EXPECT_EQ(short_u[12], 21);  // dimension, u32 at offset 12
  EXPECT_EQ(file_bytes(dir + "/d16.u").size(), 24u + 10u * 69u * 4u);
  PrimarySamples s4 = read_primary_samples(dir + "/d4.u"), s16 = read_primary_samples(dir + "/d16.u");
  Rng rng(mix_seed(5 ^ 0x70686f746f6e73ULL, 2));
  for (size_t i = 0; i < s16.u.size(); ++i) ASSERT_TRUE(same_bits(s16.u[i], float(rng.uniform()))) << i;
  for (size_t i = 0; i < s4.u.size(); ++i) ASSERT_TRUE(same_bits(s4.u[i], s16.u[i])) << i;
  for (const PhotonDepositRecord& d : read_photon_deposits(dir + "/d4.photons").deposits) EXPECT_LT(d.bounce, 4);

  testing::CliResult wrong = run_cli("trace-photons " + cornell() + " " + dir + "/d4.u " + dir + "/x.photons");
  EXPECT_EQ(wrong.status, 2);
  EXPECT_EQ(count_lines(wrong.output), 1) << wrong.output;
  EXPECT_NE(wrong.output.find(dir + "/d4.u: holds 21 numbers per path, but --max-depth 16 reads"), std::string::npos)
      << wrong.output;
  testing::CliResult right =
      run_cli("trace-photons " + cornell() + " " + dir + "/d4.u " + dir + "/y.photons --max-depth 4");
  ASSERT_EQ(right.status, 0) << right.output;
  EXPECT_EQ(file_bytes(dir + "/y.photons"), file_bytes(dir + "/d4.photons"));
  testing::CliResult zero = run_cli("trace-photons " + cornell() + " " + dir + "/d4.u " + dir + "/z.photons --max-depth 0");
  EXPECT_EQ(zero.status, 2) << zero.output;
  EXPECT_NE(zero.output.find("--max-depth: 0 is out of range [1, 1024]"), std::string::npos) << zero.output;
}

// Same arguments, same bytes; and a .u file read back traces to the same
// .photons as the run that wrote it.
TEST(TracePhotons, OutputIsDeterministic) {
  const std::string dir = scratch_dir("trace_photons_determinism");
  for (const char* name : {"a", "b"}) {
    testing::CliResult r = run_cli("trace-photons " + cornell() + " " + dir + "/" + name + ".u " + dir + "/" + name +
                                   ".photons --write-u 500 --seed 3 --pass 1");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  testing::CliResult c = run_cli("trace-photons " + cornell() + " " + dir + "/a.u " + dir + "/c.photons");
  ASSERT_EQ(c.status, 0) << c.output;
  const std::vector<unsigned char> a = file_bytes(dir + "/a.photons");
  EXPECT_GT(a.size(), 32u + 500u * 72u);  // most paths deposit more than once
  EXPECT_EQ(file_bytes(dir + "/b.photons"), a);
  EXPECT_EQ(file_bytes(dir + "/c.photons"), a);
  EXPECT_EQ(file_bytes(dir + "/b.u"), file_bytes(dir + "/a.u"));
  testing::CliResult other = run_cli("trace-photons " + cornell() + " " + dir + "/d.u " + dir +
                                     "/d.photons --write-u 500 --seed 3 --pass 2");
  ASSERT_EQ(other.status, 0) << other.output;
  EXPECT_NE(file_bytes(dir + "/d.photons"), a);  // --pass chooses the stream
}

// --stats counts the branches with the counting trace, which must leave
// every deposit as it is: the .photons file with --stats is the one
// without, byte for byte, on a scene whose paths take the glass
// fallbacks; the JSON names every counter of notes/formats.md ("Photon
// path branches") in order, and its totals add up to the paths and
// deposits printed.
TEST(TracePhotons, StatsCountTheBranchesAndLeaveTheDepositsAsTheyAre) {
  const std::string dir = scratch_dir("trace_photons_stats");
  const std::string scene = source_path("tests/data/conformance/smooth_glass.gltf");
  testing::CliResult plain = run_cli("trace-photons " + scene + " " + dir + "/a.u " + dir +
                                     "/plain.photons --write-u 3000 --seed 2 --pass 1");
  ASSERT_EQ(plain.status, 0) << plain.output;
  testing::CliResult counted =
      run_cli("trace-photons " + scene + " " + dir + "/a.u " + dir + "/counted.photons --stats " + dir + "/s.json");
  ASSERT_EQ(counted.status, 0) << counted.output;
  EXPECT_EQ(file_bytes(dir + "/counted.photons"), file_bytes(dir + "/plain.photons"));
  const std::string json = testing::read_file_bytes(dir + "/s.json");
  EXPECT_EQ(json_number(json, "paths"), "3000");
  EXPECT_EQ(json_number(json, "deposits"), printed(plain.output, "deposits"));
  EXPECT_EQ(json_number(json, "rays"), printed(plain.output, "rays"));
  size_t at = 0;
  uint64_t emitted = 0, glass = 0;
  for (size_t b = 0; b < kPhotonBranches; ++b) {
    const size_t next = json.find(std::string("\"") + kPhotonBranchNames[b] + "\":", at);
    ASSERT_NE(next, std::string::npos) << kPhotonBranchNames[b] << " missing or out of order";
    at = next;
    const uint64_t n = std::stoull(json_number(json, kPhotonBranchNames[b]));
    if (PhotonBranch(b) == PhotonBranch::emitted_front || PhotonBranch(b) == PhotonBranch::emitted_back) emitted += n;
    if (PhotonBranch(b) == PhotonBranch::glass_redone_about_ng || PhotonBranch(b) == PhotonBranch::glass_below_shading_horizon)
      glass += n;
  }
  EXPECT_EQ(emitted, 3000u);
  EXPECT_GT(glass, 0u);  // the counting trace met the fallbacks it must not change
  const std::string notes = testing::read_file_bytes(source_path("notes/formats.md"));
  for (const char* name : kPhotonBranchNames)
    EXPECT_NE(notes.find(std::string("`") + name + "`"), std::string::npos) << name << " is not in notes/formats.md";
}

// Bad .u files: each refused by trace-photons with exit 2 and one line
// naming the file and the problem.
TEST(TracePhotons, RefusesBadPrimarySampleFiles) {
  const std::string dir = scratch_dir("trace_photons_bad_u");
  auto value = [](uint64_t k, uint32_t j) { return float(k * 9 + j) / 64.0f; };
  std::vector<unsigned char> good = u_file(9, 3, value);
  struct Case {
    const char* name;
    std::vector<unsigned char> bytes;
    const char* problem;
  };
  std::vector<unsigned char> one_short(good.begin(), good.end() - 1), one_more = good, bad_magic = good,
      bad_version = good;
  one_more.insert(one_more.end(), {0, 0, 0, 0});
  bad_magic[0] = 'X';
  bad_version[8] = 2;
  const std::vector<Case> cases = {
      {"short", one_short, "size 131 bytes, but its header says 3 paths of 36 bytes"},
      {"long", one_more, "size 136 bytes, but its header says 3 paths of 36 bytes"},
      {"empty", {}, "not a primary-sample (.u) file"},
      {"magic", bad_magic, "not a primary-sample (.u) file"},
      {"version", bad_version, "primary-sample (.u) version 2"},
      {"zero", u_file(0, 3, value), "its header says 0 numbers per path"},
      {"nan", u_file(9, 3, [&](uint64_t k, uint32_t j) { return k == 2 && j == 4 ? std::nanf("") : value(k, j); }),
       "path 2, u[4] = nan is not a number in [0, 1)"},
      {"inf", u_file(9, 3, [&](uint64_t k, uint32_t j) { return k == 1 && j == 0 ? INFINITY : value(k, j); }),
       "path 1, u[0] = inf is not a number in [0, 1)"},
      {"one", u_file(9, 3, [&](uint64_t k, uint32_t j) { return k == 0 && j == 8 ? 1.0f : value(k, j); }),
       "path 0, u[8] = 1 is not a number in [0, 1)"},
      {"negative", u_file(9, 3, [&](uint64_t k, uint32_t j) { return k == 2 && j == 7 ? -0.25f : value(k, j); }),
       "path 2, u[7] = -0.25 is not a number in [0, 1)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = dir + "/" + c.name + ".u";
    write_bytes(path, c.bytes);
    testing::CliResult r = run_cli("trace-photons " + cornell() + " " + path + " " + dir + "/out.photons --max-depth 1");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << r.output;
    EXPECT_NE(r.output.find(path + ": " + c.problem), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out.photons"));
  }
  write_bytes(dir + "/good.u", good);
  testing::CliResult r = run_cli("trace-photons " + cornell() + " " + dir + "/good.u " + dir + "/out.photons --max-depth 1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(printed(r.output, "paths"), "3");
}

// The .photons layout, byte by byte as notes/formats.md gives it: a file
// made here by hand reads as the values put in, and the writer makes
// exactly those bytes back.
TEST(PhotonPathsFormat, DepositsFileLayoutIsTheDocumentedOne) {
  std::vector<unsigned char> b;
  put_text(&b, "PS-PHOTS");
  put(&b, 1, 4);                 // version
  put(&b, 3, 4);                 // max depth
  put(&b, (1ULL << 33) + 5, 8);  // paths
  put(&b, 2, 8);                 // deposits
  const double tiny = 4.9406564584124654e-324;  // a subnormal survives
  for (int i = 0; i < 2; ++i) {
    put(&b, (1ULL << 33) + 4, 8);  // path
    put(&b, uint32_t(i * 2), 4);   // bounce
    put(&b, 123456 + i, 4);        // triangle
    for (float f : {0.1f, -2.5f, 3e-38f}) put_f32(&b, f);
    for (float f : {0.6f, 0.8f, 0.0f}) put_f32(&b, f);
    for (double d : {1.0 / 3.0, tiny, 1e300}) put_f64(&b, d);
    put_f64(&b, 0.75);
  }
  ASSERT_EQ(b.size(), kPhotonDepositsHeaderBytes + 2 * kPhotonDepositRecordBytes);
  const std::string path = ::testing::TempDir() + "photonshoot_layout.photons";
  write_bytes(path, b);
  PhotonDeposits d = read_photon_deposits(path);
  EXPECT_EQ(d.max_depth, 3u);
  EXPECT_EQ(d.paths, (1ULL << 33) + 5);
  ASSERT_EQ(d.deposits.size(), 2u);
  const PhotonDepositRecord& r = d.deposits[1];
  EXPECT_EQ(r.path, (1ULL << 33) + 4);
  EXPECT_EQ(r.bounce, 2);
  EXPECT_EQ(r.triangle, 123457);
  EXPECT_TRUE(same_bits(r.p, Vec3(0.1f, -2.5f, 3e-38f)));
  EXPECT_TRUE(same_bits(r.wi, Vec3(0.6f, 0.8f, 0.0f)));
  EXPECT_TRUE(same_bits(r.flux, Rgb(1.0 / 3.0, tiny, 1e300)));
  EXPECT_TRUE(same_bits(r.shading, 0.75));
  const std::string again = ::testing::TempDir() + "photonshoot_layout_again.photons";
  write_photon_deposits(again, d);
  EXPECT_EQ(file_bytes(again), b);
}

TEST(PhotonPathsFormat, PrimarySamplesRoundTripExactly) {
  PrimarySamples s;
  s.dimension = 9;
  s.paths = 4;
  Rng rng(42);
  for (int i = 0; i < 36; ++i) s.u.push_back(rng.uniform());
  s.u[0] = 0.0f;
  s.u[1] = std::nextafter(1.0f, 0.0f);  // the largest float below 1
  s.u[2] = 1e-45f;                       // subnormal
  const std::string path = ::testing::TempDir() + "photonshoot_round.u";
  write_primary_samples(path, s);
  const std::vector<unsigned char> bytes = file_bytes(path);
  EXPECT_EQ(bytes, u_file(9, 4, [&](uint64_t k, uint32_t j) { return s.u[k * 9 + j]; }));
  PrimarySamples back = read_primary_samples(path);
  EXPECT_EQ(back.dimension, 9u);
  EXPECT_EQ(back.paths, 4u);
  ASSERT_EQ(back.u.size(), s.u.size());
  for (size_t i = 0; i < s.u.size(); ++i) EXPECT_TRUE(same_bits(back.u[i], s.u[i])) << i;
}

// A bad .photons file, each refused naming the file and the deposit.
TEST(PhotonPathsFormat, RefusesBadDepositFiles) {
  PhotonDeposits good;
  good.max_depth = 4;
  good.paths = 3;
  good.deposits = {PhotonDepositRecord{0, 0, 7, Vec3(0, 1, 2), Vec3(0, 1, 0), Rgb(1, 2, 3), 1.0},
                   PhotonDepositRecord{0, 2, 8, Vec3(0, 1, 2), Vec3(0, 1, 0), Rgb(1, 2, 3), 0.5},
                   PhotonDepositRecord{2, 1, 9, Vec3(0, 1, 2), Vec3(0, 1, 0), Rgb(1, 2, 3), 1.0}};
  const std::string path = ::testing::TempDir() + "photonshoot_bad.photons";
  write_photon_deposits(path, good);
  EXPECT_EQ(read_photon_deposits(path).deposits.size(), 3u);
  struct Case {
    const char* name;
    void (*spoil)(PhotonDeposits*);
    const char* problem;
  };
  const Case cases[] = {
      {"path", [](PhotonDeposits* d) { d->deposits[2].path = 3; }, "deposit 2 names path 3 of 3"},
      {"order", [](PhotonDeposits* d) { d->deposits[1].bounce = 0; }, "deposit 1 is out of order"},
      {"bounce", [](PhotonDeposits* d) { d->deposits[2].bounce = 4; }, "deposit 2 has bounce 4, not in [0, max depth 4)"},
      {"triangle", [](PhotonDeposits* d) { d->deposits[0].triangle = -1; }, "deposit 0 has triangle -1"},
      {"nan", [](PhotonDeposits* d) { d->deposits[1].flux.g = std::nan(""); }, "deposit 1 has a non-finite value"},
      {"inf", [](PhotonDeposits* d) { d->deposits[0].p.y = INFINITY; }, "deposit 0 has a non-finite value"},
      {"negative", [](PhotonDeposits* d) { d->deposits[2].shading = -0.5; }, "deposit 2 has a negative flux or shading"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    PhotonDeposits d = good;
    c.spoil(&d);
    write_photon_deposits(path, d);
    EXPECT_NE(input_error([&] { read_photon_deposits(path); }).find(path + ": " + c.problem), std::string::npos);
  }
  write_photon_deposits(path, good);
  std::vector<unsigned char> b = file_bytes(path);
  b.pop_back();
  write_bytes(path, b);
  EXPECT_EQ(input_error([&] { read_photon_deposits(path); }),
            path + ": size 247 bytes, but its header says 3 deposits of 72 bytes after the 32-byte header");
}

// Without --write-u, --seed and --pass would choose nothing: refused. The
// command is in --help.
TEST(TracePhotons, SeedWithoutWriteUIsRefusedAndHelpListsTheCommand) {
  const std::string dir = scratch_dir("trace_photons_args");
  testing::CliResult r = run_cli("trace-photons " + cornell() + " " + dir + "/a.u " + dir + "/a.photons --seed 3");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--seed and --pass choose the UPS pass of --write-u"), std::string::npos) << r.output;
  testing::CliResult help = run_cli("--help");
  EXPECT_NE(help.output.find("  trace-photons  "), std::string::npos) << help.output;
  testing::CliResult own = run_cli("trace-photons --help");
  for (const char* o : {"--write-u N", "--seed S", "--pass I", "--max-depth D"})
    EXPECT_NE(own.output.find(o), std::string::npos) << o << "\n" << own.output;
  EXPECT_NE(own.output.find("usage: photonshoot trace-photons SCENE.gltf IN.u OUT.photons"), std::string::npos);
}

}  // namespace
}  // namespace ps
