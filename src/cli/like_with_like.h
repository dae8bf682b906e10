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
#pragma once

#include <string>

#include "image/image.h"

namespace ps {

enum class NoiseMode {
  sigma,  // per-pixel standard errors (image/noise_test.h)
  pair,   // two SPPM runs of the same settings (image/tile_sign_test.h)
  none,   // no verdict; `reason` says why
};

struct ComparisonPlan {
  NoiseMode mode = NoiseMode::none;
  bool reference_sigma = false, test_sigma = false;  // mode sigma: whose sigma enters
  std::string noise;   // what the noise estimate is, and what is compared with what
  std::string reason;  // mode none: why there is no verdict
};

ComparisonPlan plan_comparison(const Image& reference, const std::string& reference_name, const Image& test,
                               const std::string& test_name);

}  // namespace ps
