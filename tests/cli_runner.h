// Runs the photonshoot program as a user would and captures what it says.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ps::testing {

struct CliResult {
  int status = -1;     // exit status, or -1 when it did not exit normally (a crash)
  std::string output;  // stdout and stderr together
};

// Runs one shell command line and captures what it prints.
inline CliResult run_shell(const std::string& command) {
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// `prefix` is shell text run first in the same shell, e.g. "ulimit -f 1;".
inline CliResult run_cli_in_shell(const std::string& prefix, const std::string& arguments) {
  return run_shell(prefix + " " + std::string(PHOTONSHOOT_BINARY) + " " + arguments + " 2>&1");
}

inline CliResult run_cli(const std::string& arguments) { return run_cli_in_shell("", arguments); }

// Lines of a program's output (each ends in a newline).
inline int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

inline std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory under the build tree for one test's files: two build
// trees (Release and ASan, or two checkouts) may run their suites at once.
inline std::string scratch_dir(const std::string& name) {
  std::filesystem::path p = std::filesystem::path(PHOTONSHOOT_TEST_DATA_DIR) / "scratch" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

inline std::string source_path(const std::string& relative) { return std::string(PHOTONSHOOT_SOURCE_DIR) + "/" + relative; }

}  // namespace ps::testing
