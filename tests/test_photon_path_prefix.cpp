// photon_path_numbers_read (sppm/photon_path.h): the prefix of u a photon
// path's trace may read, which the Markov chain mutates while it draws the
// numbers after it fresh (metropolis/replica_exchange_chain.h). What the
// chain needs of it: changing u beyond the prefix changes neither the path
// nor the prefix. Checked on the three scenes (diffuse, glass and mirror
// bounces, paths ended by a miss, by roulette and by max_depth).
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "geometry/bvh.h"
#include "math/rng.h"
#include "scene/emitters.h"
#include "scene/gltf_reader.h"
#include "sppm/photon_path.h"

namespace ps {
namespace {

bool same_path(const PhotonPath& a, const PhotonPath& b) {
  if (a.segments != b.segments || a.deposits.size() != b.deposits.size()) return false;
  for (size_t k = 0; k < a.deposits.size(); ++k) {
    const PhotonDeposit &x = a.deposits[k], &y = b.deposits[k];
    if (!(x.p == y.p) || !(x.wi == y.wi) || x.flux.r != y.flux.r || x.flux.g != y.flux.g ||
        x.flux.b != y.flux.b || x.shading != y.shading)
      return false;
  }
  return true;
}

TEST(PhotonPathPrefix, NumbersBeyondThePrefixChangeNeitherPathNorPrefix) {
  for (const char* name : {"door", "darkroom", "cornell"}) {
    Scene scene = read_gltf(testing::source_path(std::string("scenes/") + name + ".gltf"));
    Bvh bvh(scene.triangles, scene.degenerate);
    EmitterTable emitters = build_emitter_table(scene);
    RenderContext ctx{scene, bvh, emitters, scene.cameras[0], 8, 8};
    Rng rng(17);
    for (int max_depth : {1, 2, 8}) {
      const size_t D = size_t(photon_path_dimension(max_depth));
      int shorter = 0, ended_by_depth = 0;
      for (int i = 0; i < 2000; ++i) {
        std::vector<Real> u(D);
        for (Real& v : u) v = rng.uniform();
        PhotonPath path, again;
        trace_photon_path(ctx, u.data(), max_depth, &path);
        const int n = photon_path_numbers_read(path, max_depth);
        ASSERT_GE(n, 5);
        ASSERT_LE(size_t(n), D);
        shorter += size_t(n) < D - 4;
        ended_by_depth += path.segments == max_depth;
        for (size_t j = size_t(n); j < D; ++j) u[j] = rng.uniform();
        trace_photon_path(ctx, u.data(), max_depth, &again);
        ASSERT_TRUE(same_path(path, again)) << name << " max_depth " << max_depth << " path " << i;
        ASSERT_EQ(photon_path_numbers_read(again, max_depth), n);
      }
      // The prefix is shorter than all of u for most paths (the last four
      // numbers are never read), and both kinds of ending occur.
      if (max_depth == 8) {
        EXPECT_GT(shorter, 1000) << name;
      }
      EXPECT_GT(ended_by_depth, 0) << name << " max_depth " << max_depth;
    }
  }
  PhotonPath none;
  EXPECT_EQ(photon_path_numbers_read(none, 0), 0);
}

// The chain makes a candidate's numbers as its trace asks for them
// (metropolis/candidate_numbers.h): the trace asks for [0, 5), then for
// [5 + 4k, 9 + 4k) in order, never past photon_path_numbers_read, and reads
// nothing it did not ask for (NaN after it changes nothing).
struct RecordingSource final : PrimarySampleSource {
  const Real* u = nullptr;
  int next = 0;
  bool in_order = true;
  const Real* block(int first, int count) override {
    in_order = in_order && first == next && count == (first == 0 ? 5 : 4);
    next = first + count;
    return u + first;
  }
};

TEST(PhotonPathPrefix, TraceAsksForItsBlocksInOrderAndReadsNothingElse) {
  for (const char* name : {"door", "darkroom", "cornell"}) {
    Scene scene = read_gltf(testing::source_path(std::string("scenes/") + name + ".gltf"));
    Bvh bvh(scene.triangles, scene.degenerate);
    EmitterTable emitters = build_emitter_table(scene);
    RenderContext ctx{scene, bvh, emitters, scene.cameras[0], 8, 8};
    Rng rng(19);
    for (int max_depth : {1, 2, 8}) {
      const size_t D = size_t(photon_path_dimension(max_depth));
      int fewer = 0;
      for (int i = 0; i < 1000; ++i) {
        std::vector<Real> u(D);
        for (Real& v : u) v = rng.uniform();
        RecordingSource source;
        source.u = u.data();
        PhotonPath path, from_array;
        trace_photon_path(ctx, source, max_depth, &path);
        ASSERT_TRUE(source.in_order) << name;
        ASSERT_LE(source.next, photon_path_numbers_read(path, max_depth)) << name;
        fewer += source.next < photon_path_numbers_read(path, max_depth);
        for (size_t j = size_t(source.next); j < D; ++j) u[j] = std::numeric_limits<Real>::quiet_NaN();
        trace_photon_path(ctx, u.data(), max_depth, &from_array);
        ASSERT_TRUE(same_path(path, from_array)) << name << " max_depth " << max_depth << " path " << i;
      }
      // A path ended by a miss asks for less (the Cornell box is open; the
      // Door's and the Dark Room's paths end by roulette or max_depth).
      if (max_depth > 1 && std::string(name) == "cornell") {
        EXPECT_GT(fewer, 0) << name;
      }
    }
  }
}

}  // namespace
}  // namespace ps
