// photon_path_numbers_read (sppm/photon_path.h): the prefix of u a photon
// path's trace may read, which the Markov chain mutates while it draws the
// numbers after it fresh (metropolis/replica_exchange_chain.h). What the
// chain needs of it: changing u beyond the prefix changes neither the path
// nor the prefix. Checked on the three scenes (diffuse, glass and mirror
// bounces, paths ended by a miss, by roulette and by max_depth).
#include <gtest/gtest.h>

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
      if (max_depth == 8) EXPECT_GT(shorter, 1000) << name;
      EXPECT_GT(ended_by_depth, 0) << name << " max_depth " << max_depth;
    }
  }
  PhotonPath none;
  EXPECT_EQ(photon_path_numbers_read(none, 0), 0);
}

}  // namespace
}  // namespace ps
