// The orderings the paper's Table 1 rests on (Section 5), checked fast and
// deterministically at tiny resolution with fixed seeds: on the Door the
// Metropolis methods record many times more visible photon paths than
// uniform shooting; on the Cornell box all three methods are high; on the
// Dark Room the Metropolis methods are well above UPS.
//
// "Visible" is the share of recorded paths with a photon counted at some hit
// point within its *current* gather radius: visible_share() for UPS (every
// path is recorded), chain_visible / chain_paths for the chain passes of
// RAPT and ours (the paper's method also records its UPS preprocessing
// passes; those are left out so that the chain is judged on its own). The
// second definition of notes/equations.md, candidates visible under the
// fixed r_vis, is checked with a weaker bound where it says something.
//
// The thresholds come from measured values (seeds 1, 2, 3 and 11 of these
// settings spread by less than 0.01 in every share), with a margin of at
// least 1.5 on every ratio: the numbers are in the comments beside each
// bound. At these sizes the gather radius is four pixel footprints of a tiny
// image and only a few iterations shrink it, so the UPS shares are higher
// than at the paper's 640x480 (Door: 6.6 % here, 2.8 % at 640x480).
#include <gtest/gtest.h>

#include <string>

#include "scene/gltf_reader.h"
#include "sppm/sppm_renderer.h"
#include "util/share.h"

namespace ps {
namespace {

struct LoadedScene {
  Scene scene;
  Bvh bvh;
  EmitterTable emitters;
  RenderContext ctx;
  LoadedScene(const std::string& name, int width, int height)
      : scene(read_gltf(std::string(PHOTONSHOOT_SOURCE_DIR) + "/scenes/" + name + ".gltf")),
        bvh(scene.triangles, scene.degenerate),
        emitters(build_emitter_table(scene)),
        ctx{scene, bvh, emitters, scene.cameras[0], width, height} {}
};

// The Door needs 80x60: at 40x30 four pixel footprints are a sixth of the
// room's depth in the image, the UPS share rises to 15 % and the ratio the
// paper reports is compressed below what the test should ask for.
const LoadedScene& door() {
  static const LoadedScene s("door", 80, 60);
  return s;
}
const LoadedScene& cornell() {
  static const LoadedScene s("cornell", 40, 40);
  return s;
}
const LoadedScene& darkroom() {
  static const LoadedScene s("darkroom", 40, 30);
  return s;
}

struct Shares {
  double recorded = 0;    // UPS: all paths; rapt/ours: chain passes only
  double candidates = 0;  // rapt/ours: traced candidates visible under r_vis
  uint64_t chain_paths = 0;
};

// A few iterations of one method. The paper's method runs 2 UPS passes
// before its maps instead of 10: the maps need only a rough photon density,
// and 10 passes would leave no time for the chain in a test this short.
Shares measure(const LoadedScene& s, PhotonShooting shooting, int64_t photons, int iterations, uint64_t seed) {
  SppmSettings settings;
  settings.photons_per_pass = photons;
  settings.seed = seed;
  settings.shooting = shooting;
  settings.preprocess_passes = 2;
  SppmRenderer renderer(s.ctx, settings);
  for (int i = 0; i < iterations; ++i) renderer.run_iteration();
  const ChainPassRecord chain = sum_of_chain_passes(renderer.stats().chain_passes);
  Shares out;
  out.chain_paths = chain.steps;
  if (shooting == PhotonShooting::ups) {
    out.recorded = share(visible_paths(renderer.stats()), renderer.photon_paths());
  } else {
    out.recorded = share(chain.recorded_visible, chain.steps);
    out.candidates = share(chain.candidates_visible, chain.candidates);
  }
  return out;
}

TEST(ExperimentOrderings, DoorMetropolisMethodsRecordManyTimesTheUpsShare) {
  const Shares ups = measure(door(), PhotonShooting::ups, 10000, 4, 1);
  const Shares rapt = measure(door(), PhotonShooting::rapt, 5000, 4, 1);
  const Shares ours = measure(door(), PhotonShooting::ours, 5000, 6, 1);
  ASSERT_GT(rapt.chain_paths, 0u);
  ASSERT_GT(ours.chain_paths, 0u);
  // Measured: UPS 6.4-6.7 %: the Door's regime, few paths get through.
  EXPECT_GT(ups.recorded, 0.01);
  EXPECT_LT(ups.recorded, 0.15);
  // Measured: RAPT ~100 % (its states are visible under the current radii by
  // construction), ours 65-70 % (its target uses the fixed r_vis = R_0,
  // larger than the shrinking gather radii): 15x and 10x the UPS share.
  EXPECT_GE(rapt.recorded, 5 * ups.recorded);
  EXPECT_GE(ours.recorded, 5 * ups.recorded);
  // Candidates (uniform companions and mutations) visible under r_vis:
  // measured 16 % (RAPT) and 17-18 % (ours), 2.4-2.8x UPS: mutations of a
  // visible state land near the slit far more often than uniform paths get
  // through, but half of each step's candidates are uniform companions.
  EXPECT_GE(rapt.candidates, 1.5 * ups.recorded);
  EXPECT_GE(ours.candidates, 1.5 * ups.recorded);
}

TEST(ExperimentOrderings, CornellAllThreeMethodsAreHigh) {
  const Shares ups = measure(cornell(), PhotonShooting::ups, 5000, 4, 1);
  const Shares rapt = measure(cornell(), PhotonShooting::rapt, 5000, 4, 1);
  const Shares ours = measure(cornell(), PhotonShooting::ours, 5000, 6, 1);
  // Measured: UPS 76 %, RAPT 100 %, ours 99 %; candidates 76-77 % for both.
  // With UPS at >= 60 % a Metropolis method can gain at most 1/0.6 = 1.7x:
  // the limitation the paper shows with this scene (Fig. 5).
  EXPECT_GE(ups.recorded, 0.6);
  EXPECT_GE(rapt.recorded, 0.6);
  EXPECT_GE(ours.recorded, 0.6);
  EXPECT_GE(rapt.candidates, 0.6);
  EXPECT_GE(ours.candidates, 0.6);
}

TEST(ExperimentOrderings, DarkRoomMetropolisMethodsAreWellAboveUps) {
  const Shares ups = measure(darkroom(), PhotonShooting::ups, 5000, 4, 1);
  const Shares rapt = measure(darkroom(), PhotonShooting::rapt, 5000, 4, 1);
  const Shares ours = measure(darkroom(), PhotonShooting::ours, 5000, 6, 1);
  // Measured: UPS 29 %, RAPT 100 %, ours 97 %, 3.3x and more (paper: 23.6,
  // 61.9, 71.2 %).
  EXPECT_GT(ups.recorded, 0.1);
  EXPECT_GE(rapt.recorded, 2 * ups.recorded);
  EXPECT_GE(ours.recorded, 2 * ups.recorded);
}

// Same seed, same counts: the orderings above are not a lucky draw that a
// rerun could flip.
TEST(ExperimentOrderings, SharesAreDeterministicForASeed) {
  const Shares a = measure(door(), PhotonShooting::ours, 2000, 4, 7);
  const Shares b = measure(door(), PhotonShooting::ours, 2000, 4, 7);
  EXPECT_EQ(a.recorded, b.recorded);
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.chain_paths, b.chain_paths);
  const Shares c = measure(door(), PhotonShooting::ours, 2000, 4, 8);
  EXPECT_NE(a.recorded, c.recorded);
}

}  // namespace
}  // namespace ps
