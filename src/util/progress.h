// A progress line on stderr for long renders, redrawn at most every half
// second; silent when quiet. Never touches stdout, which carries results.
#pragma once

#include <cstdio>
#include <string>

#include "util/timer.h"

namespace ps {

class Progress {
 public:
  Progress(std::string label, double total, bool quiet) : label_(std::move(label)), total_(total), quiet_(quiet) {}

  void update(double done) {
    if (quiet_ || clock_.seconds() - last_ < 0.5) return;
    last_ = clock_.seconds();
    double share = total_ > 0 ? 100.0 * done / total_ : 0.0;
    std::fprintf(stderr, "\r%s: %5.1f%%  %.1f s", label_.c_str(), share, last_);
    std::fflush(stderr);
    drawn_ = true;
  }

  void finish() {
    if (quiet_) return;
    std::fprintf(stderr, "%s%s: done in %.2f s\n", drawn_ ? "\r" : "", label_.c_str(), clock_.seconds());
  }

 private:
  std::string label_;
  double total_;
  bool quiet_;
  bool drawn_ = false;
  double last_ = 0;
  Timer clock_;
};

}  // namespace ps
