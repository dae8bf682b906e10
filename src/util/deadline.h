// When a photon pass must stop early (README, "Time budget"): the run's
// time budget has passed or an interrupt was requested (util/interrupt.h).
// Passes ask every kPathsPerCheck paths, so a check costs nothing next to
// tracing, and a run ends within a few hundred paths of its budget.
#pragma once

#include <chrono>
#include <cstdint>

#include "util/interrupt.h"

namespace ps {

class Deadline {
 public:
  // No time limit: only an interrupt ends a pass early.
  Deadline() = default;
  // Ends `seconds` from now (seconds <= 0: no time limit).
  explicit Deadline(double seconds) : timed_(seconds > 0) {
    if (timed_)
      end_ = std::chrono::steady_clock::now() +
             std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  }
  bool passed() const {
    return interrupt_signal() != 0 || (timed_ && std::chrono::steady_clock::now() >= end_);
  }
  // Path k of a pass (0-based) checks before it is traced when k is a
  // positive multiple of kPathsPerCheck: a pass traces at least
  // kPathsPerCheck paths (or all of them), so N_paths is never 0.
  bool stops_before(int64_t k) const { return k > 0 && k % kPathsPerCheck == 0 && passed(); }

  static constexpr int64_t kPathsPerCheck = 256;

 private:
  bool timed_ = false;
  std::chrono::steady_clock::time_point end_{};
};

}  // namespace ps
