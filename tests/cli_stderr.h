// Runs the photonshoot program for its exit status and its stderr alone,
// under `timeout` (status 124 after 20 s), so that a run that would block
// fails its test instead of hanging it. cli_runner.h mixes in stdout.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

namespace ps::testing {

struct StderrRun {
  int status = -1;  // exit status, or -1 when it did not exit normally (a signal)
  std::string err;
};

// `before` runs in the same shell first (e.g. "ulimit -v 400000; ").
inline StderrRun run_for_stderr(const std::string& arguments, const std::string& before = "") {
  std::string command =
      before + "timeout 20 " + std::string(PHOTONSHOOT_BINARY) + " " + arguments + " 2>&1 >/dev/null";
  StderrRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.err.append(buf.data(), n);
  int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

inline long line_count(const std::string& text) { return long(std::count(text.begin(), text.end(), '\n')); }

}  // namespace ps::testing
