// Which noise-aware verdict the headers of two images back (compare;
// notes/formats.md, "Noise-aware comparison"), or why none:
// - the same seed in both headers: the runs share their random numbers, so
//   they are not independent: no verdict;
// - SPPM (ups, rapt, ours) is biased at finite radii, so an SPPM image is
//   only compared with another run of the same method and the same settings
//   (photons, iterations run, alpha, radius option and rule, max depth,
//   camera): the two runs are then independent draws of one estimator with
//   one expected image, bias included. Only with the default R_0
//   (--radius 0), which the tiles of image/tile_sign_test.h are spaced for.
//   Only ups: a Markov chain's state and its image scale (rapt: visible /
//   all uniform paths; ours: f) tie every pixel together, which no test on
//   one pair of images can allow for;
// - two path-traced images must have the same max depth and camera (the
//   expected image depends on both);
// - otherwise the sigma of whichever images carry one.
// Two sets of runs (plan_set_comparison) are compared by their runs'
// spread (image/run_set_test.h), for every method: K runs on each side,
// K >= kMinimumRunsPerSide; no seed twice; each side's runs share their
// settings; the sides share size, camera, iterations and what fixes the
// expected image (SPPM: photons, alpha, radius, radius rule, max depth;
// the path tracer: max depth). Sides of other methods or settings (two
// procedures) are allowed when their expected images may agree (SPPM
// methods under Eq. (13)'s radius rule): the test stays exact for runs of
// one distribution, and the noise line says that two procedures may
// differ in their spread alone.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"

namespace ps {

enum class NoiseMode {
  sigma,  // per-pixel standard errors (image/noise_test.h)
  pair,   // two SPPM runs of the same settings (image/tile_sign_test.h)
  sets,   // two sets of independent runs (image/run_set_test.h)
  none,   // no verdict; `reason` says why
};

struct ComparisonPlan {
  NoiseMode mode = NoiseMode::none;
  bool reference_sigma = false, test_sigma = false;  // mode sigma: whose sigma enters
  std::string noise;   // what the noise estimate is, and what is compared with what
  std::string reason;  // mode none: why there is no verdict
  bool exchangeable = false;  // mode sets: one procedure on both sides (not two methods or settings)
};

struct NamedImage {
  const Image* image = nullptr;
  std::string name;  // its file, for messages
};

ComparisonPlan plan_comparison(const Image& reference, const std::string& reference_name, const Image& test,
                               const std::string& test_name);

// a: the images before --, b: those after it (sizes and finite values are
// the caller's to check: compare_images).
ComparisonPlan plan_set_comparison(const std::vector<NamedImage>& a, const std::vector<NamedImage>& b);

}  // namespace ps
