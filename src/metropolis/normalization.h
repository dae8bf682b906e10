// The normalization factor f of the contribution function F = M U / f,
// Eq. (11) (Section 3.3; notes/equations.md, Eq. (11)):
//   f ~ (1/n) sum over n uniform photon paths of M(p_i) U(p_i),
// invisible paths (U = 0) counting 0. The samples are the uniform companion
// paths that every Metropolis step traces anyway, and only those: the UPS
// preprocessing passes run before M exists, and the first-state search
// stops at a visible path (its mean would be biased).
//
// Two modes, the paper's the default (notes/equations.md, Eq. (11)):
//  - frozen: the paper's; f is fixed when the caller ends its 10th
//    iteration ("We compute f in the first several iterations (10
//    iterations in this paper)"). Later samples do not change it.
//  - running: every sample counts, as RAPT's visible/all ratio does
//    (Section 5.2 suggests it).
// f = 0 (no visible uniform path yet) cannot normalize the image: value()
// is then "not yet available". A frozen estimate whose f is still 0 when its
// iterations are over keeps gathering and freezes at the end of the first
// iteration with f > 0; how long to wait before giving up is the caller's
// documented limit, then a clear error naming the scene (notes/equations.md).
#pragma once

#include <cstdint>

namespace ps {

// The paper's number of iterations over which f is estimated.
constexpr int kNormalizationIterations = 10;

enum class NormalizationMode { frozen, running };

class NormalizationEstimate {
 public:
  // Frozen after `iterations` calls of end_iteration(); iterations >= 1
  // (std::invalid_argument).
  static NormalizationEstimate frozen_after(int iterations = kNormalizationIterations);
  // Never frozen.
  static NormalizationEstimate running();

  // One uniform path's M(p) U(p): 0 for an invisible path. Negative or
  // non-finite values throw std::invalid_argument. Ignored once frozen.
  void add_uniform_path(double M_times_U);
  // The caller's iteration (pass) ended.
  void end_iteration();

  // f > 0 is known: value() may be called.
  bool available() const;
  // f by Eq. (11). Throws std::logic_error when !available() ("not yet
  // available": no sample, or no visible one).
  double value() const;

  NormalizationMode mode() const { return mode_; }
  bool frozen() const { return frozen_; }
  uint64_t samples() const { return samples_; }  // the n of Eq. (11)
  double sum() const { return sum_; }            // sum of M U over them
  int iterations_ended() const { return iterations_ended_; }

 private:
  NormalizationEstimate(NormalizationMode mode, int freeze_after);

  NormalizationMode mode_;
  int freeze_after_;  // unused in running mode
  int iterations_ended_ = 0;
  bool frozen_ = false;
  uint64_t samples_ = 0;
  double sum_ = 0;
};

}  // namespace ps
