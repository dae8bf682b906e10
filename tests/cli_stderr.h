// Runs the photonshoot program for its exit status and its stderr alone,
// under `timeout` (status 124 after 20 s), so that a run that would block
// fails its test instead of hanging it. cli_runner.h mixes in stdout.
#pragma once

#include <algorithm>
#include <string>

#include "cli_runner.h"

namespace ps::testing {

struct StderrRun {
  int status = -1;  // exit status, or -1 when it did not exit normally (a signal)
  std::string err;
};

// `before` runs in the same shell first (e.g. "ulimit -v 400000; ").
inline StderrRun run_for_stderr(const std::string& arguments, const std::string& before = "") {
  std::string command =
      before + "timeout 20 " + std::string(PHOTONSHOOT_BINARY) + " " + arguments + " 2>&1 >/dev/null";
  const CliResult c = run_shell(command);
  return StderrRun{c.status, c.output};
}

inline long line_count(const std::string& text) { return long(std::count(text.begin(), text.end(), '\n')); }

}  // namespace ps::testing
