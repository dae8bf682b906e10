// Do two sets of independent runs have the same expected image? The test
// for any method, the Markov chains included (notes/formats.md,
// "Noise-aware comparison", "Two sets of runs"). One pair of chain images
// backs no verdict: the chain carries its state from path to path and its
// image scale multiplies every pixel by one random number, so no test over
// the pixels of one image holds. Runs with independent seeds are
// independent, though, and 2K runs of one random procedure are
// exchangeable: every split of their labels into two sides of K is as
// likely as the observed one, so a permutation test over the labels is
// exact, whatever ties the pixels of one run together.
//
// Entries: the whole image and the cells of a kRegionGrid x kRegionGrid
// grid (cell (i, j) spans x in [floor(i W / 4), floor((i + 1) W / 4)), y
// likewise; empty cells left out), each in channels r, g and b. Per run r
// and entry e, m_re = the entry's mean over its pixels; s_e^2 = the
// variance of m_re over all 2K runs (denominator 2K - 1), the same for
// every split; an entry with s_e = 0 (equal in every run) is left out. For
// a split into sides A and B of K runs each, with side means mA_e, mB_e:
//   z_e = (mB_e - mA_e) / (s_e sqrt(2 / K)),   T = max_e |z_e|.
// p_value = the share of the C(2K, K) splits with T >= the observed T
// (within a relative 1e-12; the observed split and its mirror counted),
// enumerated when there are at most kMaxEnumeratedSplits, else
// (hits + 1) / (kSplitDraws + 1) over kSplitDraws random splits from a
// fixed generator. Swapping the sides leaves T unchanged, so each T comes
// at least twice and the smallest p_value is 2 / C(2K, K):
// kMinimumRunsPerSide = 5 is the least K for which it falls below
// kFalseAlarmRate (2/252; K = 4 gives 2/70).
//
// For sides of one size z_e is a monotone function of the entry's Welch t,
// t^2 = 2 (K - 1) z^2 / (2K - 1 - z^2) (the total sum of squares is the
// same for every split), so this is the permutation test of the largest
// Welch t.
//
// What it tests: that the 2K runs are draws of one distribution, exactly.
// Two procedures with one expected image but another spread (two methods)
// are not: with K = 5 to 8 the test sees a spread 2 to 6 times another's
// as it sees a shift (measured with made-up runs: notes/formats.md).
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace ps {

inline constexpr int kMinimumRunsPerSide = 5;
inline constexpr int kRegionGrid = 4;
inline constexpr int64_t kMaxEnumeratedSplits = 200000;
inline constexpr int kSplitDraws = 100000;

// A region of the image, pixels x0 <= x < x1, y0 <= y < y1.
struct ImageRegion {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

// The whole image first, then the non-empty grid cells, row by row.
std::vector<ImageRegion> test_regions(int width, int height);

// C(2K, K), the splits of 2K run labels into two sides of K; saturates at
// INT64_MAX.
int64_t label_splits(int runs_per_side);

// 2 / C(2K, K): the smallest p_value K runs per side can give.
double smallest_p_value(int runs_per_side);

struct RunSetTest {
  int runs_per_side = 0;
  int entries = 0;           // region-channel entries in the test
  int constant_entries = 0;  // left out: the same value in every run
  // The whole image's mean over pixels and channels, averaged over a
  // side's runs, and over the runs its standard error.
  double mean_a = 0, mean_b = 0, mean_a_se = 0, mean_b_se = 0;
  double z_max = 0;  // the observed T
  ImageRegion z_max_region;
  int z_max_channel = 0;
  int64_t splits = 0;      // the splits p_value counts over
  bool enumerated = true;  // every split, or kSplitDraws drawn
  double p_value = 1;
};

// The mean image of a set of runs (pixel by pixel, in double, then float).
Image mean_of_runs(const std::vector<const Image*>& runs);

// a and b hold K >= kMinimumRunsPerSide runs each, of one size, with
// finite values (the caller checks: compare_images, plan_set_comparison);
// std::invalid_argument otherwise.
RunSetTest run_set_test(const std::vector<const Image*>& a, const std::vector<const Image*>& b);

}  // namespace ps
