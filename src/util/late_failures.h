// What fails after the work has started (a checkpoint, a dump, the
// statistics once the image is written) must not cost the render
// (notes/formats.md, "Outputs"): each such write runs through attempt(),
// which keeps its RunError and lets the run go on; the command reports the
// first (exit 1) once every output that can be written is written.
#pragma once

#include <string>
#include <vector>

#include "util/error.h"

namespace ps {

class LateFailures {
 public:
  // Runs write(); a RunError it throws is kept, not thrown. False when it failed.
  template <class Write>
  bool attempt(Write&& write) {
    try {
      write();
      return true;
    } catch (const RunError& e) {
      messages_.push_back(e.what());
      return false;
    }
  }

  bool empty() const { return messages_.empty(); }
  const std::vector<std::string>& messages() const { return messages_; }

  // When any failed: RunError("<the first message> (and N more); <what was written>").
  void throw_first(const std::string& written) const {
    if (messages_.empty()) return;
    const size_t more = messages_.size() - 1;
    throw RunError(messages_.front() + (more ? " (and " + std::to_string(more) + " more)" : "") + "; " + written);
  }

 private:
  std::vector<std::string> messages_;
};

}  // namespace ps
