// How a progressive render stops early (README, "Interrupts" and "Time
// budget"): SIGINT or SIGTERM, sent to a real child process, ends the run
// after its current iteration with its outputs written and marked, exit
// 128 + signal; a time budget reaches into the photon pass, which ends
// early and counts only the paths it traced. Nothing here measures time:
// the tests assert what was written, never how fast.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "cli_runner.h"
#include "gltf_text.h"
#include "image/exr_io.h"

namespace ps {
namespace {

using testing::CliResult;
using testing::count_lines;
using testing::read_file_bytes;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;

std::string metadata(const Image& image, const std::string& key) {
  for (const auto& [k, v] : image.metadata)
    if (k == key) return v;
  return "";
}

// In a child process: becomes the program started with `args`, its stdout
// and stderr on descriptor `out`.
[[noreturn]] void exec_program(const std::vector<std::string>& args, int out) {
  dup2(out, 1);
  dup2(out, 2);
  std::vector<char*> argv;
  std::string binary = PHOTONSHOOT_BINARY;
  argv.push_back(binary.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(binary.c_str(), argv.data());
  _exit(127);
}

// The program started with `args`, its output into `log`.
pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) exec_program(args, open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644));
  return pid;
}

// Sends `signal` once `ready` exists (the run is past its first
// iteration), then returns the exit status (-1: killed by a signal).
int signal_when_ready(pid_t pid, const std::string& ready, int signal) {
  // A guard against a run that never gets there, not a timing assertion.
  for (int i = 0; i < 6000 && !std::filesystem::exists(ready); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void expect_interrupted_run(int signal, const char* name, int expected_status) {
  const std::string dir = scratch_dir(std::string("interrupt-") + name);
  const std::string scene = source_path("scenes/cornell.gltf");
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 1 --width 16 --height 16 --quiet --out " + dir + "/ref.exr").status, 0);
  // A previous run's convergence CSV, which the interrupted run must replace whole.
  ASSERT_EQ(run_cli("render " + scene + " --method ups --iterations 2 --photons 100 --width 16 --height 16 --quiet --reference " +
                    dir + "/ref.exr --out " + dir + "/o.exr").status, 0);
  std::filesystem::remove(dir + "/o.iter0002.exr");
  const pid_t pid = spawn({"render", scene, "--method", "ups", "--iterations", "1000000000", "--photons", "2000", "--width",
                           "16", "--height", "16", "--quiet", "--reference", dir + "/ref.exr", "--stats", dir + "/s.json",
                           "--out", dir + "/o.exr"},
                          dir + "/log.txt");
  const int status = signal_when_ready(pid, dir + "/o.iter0002.exr", signal);
  const std::string log = read_file_bytes(dir + "/log.txt");
  EXPECT_EQ(status, expected_status) << log;
  EXPECT_EQ(count_lines(log), 2) << log;  // "wrote ..." and the interrupt's line
  EXPECT_NE(log.find(std::string("interrupted by ") + name), std::string::npos) << log;

  const Image image = read_exr(dir + "/o.exr");
  EXPECT_EQ(metadata(image, "interrupted"), name);
  const long long iterations = std::stoll(metadata(image, "iterations_run"));
  EXPECT_GE(iterations, 2);
  EXPECT_NE(read_file_bytes(dir + "/s.json").find(std::string("\"interrupted\": \"") + name + "\""), std::string::npos);

  // The CSV holds every checkpoint up to the iterations run and ends with the last one.
  const std::string csv = read_file_bytes(dir + "/o.convergence.csv");
  EXPECT_EQ(csv.rfind("iteration,photon_paths,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\n2,4000,"), std::string::npos) << csv;
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_EQ(last.substr(0, last.find(',')), std::to_string(iterations)) << csv;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Interrupts, SigintEndsTheRunAfterItsIterationWithMarkedOutputs) { expect_interrupted_run(SIGINT, "SIGINT", 130); }

TEST(Interrupts, SigtermEndsTheRunAfterItsIterationWithMarkedOutputs) { expect_interrupted_run(SIGTERM, "SIGTERM", 143); }

// The temporary files in dir (util/atomic_file.h), by name.
std::vector<std::string> temporaries_in(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) found.push_back(e.path().string());
  return found;
}

// Waits (a guard, not a timing assertion) for a temporary to exist in dir.
bool temporary_appears(const std::string& dir) {
  for (int i = 0; i < 6000; ++i) {
    if (!temporaries_in(dir).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Defect 11 of issue 26: a signal the command does not catch ended it with
// its temporaries left behind (`pt --reference` on SIGINT: the convergence
// CSV's; SIGHUP anywhere). The process still ends by that signal.
TEST(Interrupts, ASignalThatEndsTheProgramLeavesNoTemporary) {
  const std::string dir = scratch_dir("interrupt-temporaries");
  const std::string scene = source_path("scenes/cornell.gltf");
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 1 --width 16 --height 16 --quiet --out " + dir + "/ref.exr").status, 0);
  struct Case {
    std::vector<std::string> args;
    int signal;
  };
  const std::vector<Case> cases = {
      {{"--method", "pt", "--spp", "1", "--seconds", "1000"}, SIGINT},
      {{"--method", "ups", "--iterations", "1000000000", "--photons", "2000"}, SIGHUP},
      {{"--method", "ups", "--iterations", "1000000000", "--photons", "2000"}, SIGUSR1},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(strsignal(c.signal));
    std::vector<std::string> args = {"render", scene, "--width", "16", "--height", "16", "--quiet", "--reference",
                                     dir + "/ref.exr", "--out", dir + "/o.exr"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const pid_t pid = spawn(args, dir + "/log.txt");
    ASSERT_TRUE(temporary_appears(dir));
    kill(pid, c.signal);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == c.signal) << read_file_bytes(dir + "/log.txt");
    EXPECT_EQ(temporaries_in(dir), std::vector<std::string>());
  }
}

// The program started with `args`, its stdout and stderr a pipe whose
// reading end is closed: every write to either fails (EPIPE, and SIGPIPE
// unless ignored). Returns the raw wait status.
int run_into_a_closed_pipe(const std::vector<std::string>& args) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  close(fds[0]);
  const pid_t pid = fork();
  if (pid == 0) exec_program(args, fds[1]);
  close(fds[1]);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

// Defect 3: a closed pipe on stderr killed an SPPM render at its first
// progress line (SIGPIPE, exit 141) and nothing was written. SIGPIPE is
// ignored: the messages are lost, the outputs are not.
TEST(Interrupts, AClosedPipeOnStderrLosesTheMessagesNotTheRender) {
  const std::string dir = scratch_dir("closed-stderr");
  const int status = run_into_a_closed_pipe({"render", source_path("scenes/cornell.gltf"), "--method", "ups", "--iterations",
                                             "3", "--photons", "300", "--width", "16", "--height", "16", "--out",
                                             dir + "/o.exr"});
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(metadata(read_exr(dir + "/o.exr"), "iterations_run"), "3");
  EXPECT_TRUE(std::filesystem::exists(dir + "/o.png"));
}

// A closed descriptor 2 (`2>&-`): the first file the program opens would
// be given descriptor 2, and the progress lines would go into it (here the
// convergence CSV).
TEST(Interrupts, AClosedStderrDescriptorTakesNoOutputFile) {
  const std::string dir = scratch_dir("closed-descriptor");
  const std::string scene = source_path("scenes/cornell.gltf");
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 1 --width 16 --height 16 --quiet --out " + dir + "/ref.exr").status, 0);
  const CliResult r = testing::run_shell(std::string(PHOTONSHOOT_BINARY) + " render " + scene +
                                         " --method ups --iterations 3 --photons 300 --width 16 --height 16 --reference " +
                                         dir + "/ref.exr --out " + dir + "/o.exr 2>&- >/dev/null");
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string csv = read_file_bytes(dir + "/o.convergence.csv");
  EXPECT_EQ(csv.rfind("iteration,photon_paths,", 0), 0u) << csv;
  EXPECT_EQ(csv.find("sppm"), std::string::npos) << csv;
  EXPECT_EQ(count_lines(csv), 4) << csv;
}

std::string stats_value(const std::string& stats, const std::string& key) {
  const size_t at = stats.find("\"" + key + "\": ");
  if (at == std::string::npos) return "";
  const size_t from = at + key.size() + 4;
  return stats.substr(from, stats.find_first_of(",\n", from) - from);
}

// 2^32 photons per pass would take hours: the first pass must end at the
// budget, with N_paths the paths it traced.
TEST(TimeBudget, ThePhotonPassEndsAtTheBudgetAndCountsOnlyItsPaths) {
  const std::string dir = scratch_dir("time-budget");
  const std::string scene = source_path("scenes/cornell.gltf");
  const double photons = 4294967296.0;
  for (const char* method : {"ups", "rapt"}) {
    const std::string stats = dir + "/" + method + ".json";
    CliResult r = run_cli("render " + scene + " --method " + method + " --seconds 1 --iterations 0 --photons 4294967296" +
                          " --width 16 --height 16 --quiet --stats " + stats + " --out " + dir + "/" + method + ".exr");
    ASSERT_EQ(r.status, 0) << method << "\n" << r.output;
    const std::string s = read_file_bytes(stats);
    const double paths = std::stod(stats_value(s, "photon_paths"));
    EXPECT_GT(paths, 0) << method;
    EXPECT_LT(paths, photons) << method;
    // N_paths is exactly the paths traced: the pass's own count.
    const std::string traced = stats_value(s, std::string(method) == "ups" ? "uniform_pass_paths" : "chain_paths");
    EXPECT_EQ(stats_value(s, "photon_paths"), traced) << method << "\n" << s;
    const Image image = read_exr(dir + "/" + method + ".exr");
    EXPECT_EQ(metadata(image, "photon_paths"), stats_value(s, "photon_paths"));
  }
}

// A camera that sees a lit-by-nothing triangle: the lamp behind it faces
// away from everything, so no photon path is ever visible and the chain's
// first-state search never succeeds.
std::string unlit_scene(const std::string& dir) {
  testing::GltfText t;
  t.primitives.push_back({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, {}, 0});
  t.primitives.push_back({{Vec3(0, 0, -1), Vec3(0, 1, -1), Vec3(1, 0, -1)}, {}, 1});
  t.materials = R"({"pbrMetallicRoughness":{"metallicFactor":0}},{"pbrMetallicRoughness":{"metallicFactor":0},)"
                R"("emissiveFactor":[1,1,1]})";
  const std::string path = dir + "/unlit.gltf";
  std::ofstream(path) << t.json();
  return path;
}

// Issue 26, defect 4: with --photons 2^32 the search would try 100 x 2^32
// uniform paths, and it checked neither --seconds (`--seconds 1` ran 672 s)
// nor SIGINT/SIGTERM. Now the budget ends it (exit 0, no chain path, a
// warning saying so), and so does SIGTERM (exit 143, the output marked).
TEST(TimeBudget, TheChainsFirstStateSearchEndsAtTheBudgetAndOnSigterm) {
  const std::string dir = scratch_dir("time-budget-first-state");
  const std::string scene = unlit_scene(dir);
  const std::string common = " --method rapt --photons 4294967296 --width 8 --height 8 --quiet --stats " + dir + "/s.json";
  // SIGKILL after a minute: the old search ignored timeout's SIGTERM too.
  CliResult r = testing::run_shell("timeout -s KILL 60 " + std::string(PHOTONSHOOT_BINARY) + " render " + scene + common +
                                   " --seconds 1 --iterations 0 --out " + dir + "/budget.exr 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("no first state of the chain in "), std::string::npos) << r.output;
  EXPECT_EQ(metadata(read_exr(dir + "/budget.exr"), "photon_paths"), "0");

  const pid_t pid = spawn({"render", scene, "--method", "rapt", "--photons", "4294967296", "--iterations", "1", "--width", "8",
                           "--height", "8", "--quiet", "--out", dir + "/term.exr"},
                          dir + "/log.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // into the search (not a timing assertion)
  kill(pid, SIGTERM);
  int status = 0;
  // A guard against the old endless search, not a timing assertion.
  for (int i = 0; i < 6000 && waitpid(pid, &status, WNOHANG) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (waitpid(pid, &status, WNOHANG) == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "SIGTERM did not end the search within a minute";
  }
  ASSERT_TRUE(WIFEXITED(status)) << read_file_bytes(dir + "/log.txt");
  EXPECT_EQ(WEXITSTATUS(status), 143) << read_file_bytes(dir + "/log.txt");
  EXPECT_EQ(metadata(read_exr(dir + "/term.exr"), "interrupted"), "SIGTERM");
}

}  // namespace
}  // namespace ps
