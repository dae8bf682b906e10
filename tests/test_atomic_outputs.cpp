// Every output appears whole or not at all, a failed write never exits 0,
// outputs are checked before the work starts, and the image comes before
// the dumps (README, "Outputs"; notes/formats.md, "Outputs"). Full disks are
// a file-size limit: RLIMIT_FSIZE in a forked child for the library calls,
// `ulimit -f` in the shell for the program (which ignores SIGXFSZ, so the
// write fails with EFBIG). Tests run as root, where chmod stops nothing:
// an unwritable place is a path whose parent is a regular file.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include "cli_runner.h"
#include "cornell_fixture.h"
#include "cli_stderr.h"
#include "image/convergence_csv.h"
#include "image/exr_io.h"
#include "image/png_preview.h"
#include "sppm/progressive_run.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/fatal_signals.h"
#include "util/late_failures.h"

namespace ps {
namespace {

using testing::CliResult;
using testing::count_lines;
using testing::read_file_bytes;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// Names in dir other than `keep`: a temporary file left behind shows here.
std::vector<std::string> files_besides(const std::string& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> extra;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) extra.push_back(name);
  }
  return extra;
}

// Runs `body` in a child under a file-size limit of `limit_bytes`, SIGXFSZ
// ignored; the child's exit status: 0 when body threw RunError naming
// `target`, 1 when it returned normally, 2 for any other outcome.
int under_file_size_limit(rlim_t limit_bytes, const std::string& target, const std::function<void()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{limit_bytes, limit_bytes};
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(3);
    try {
      body();
    } catch (const RunError& e) {
      _exit(std::string(e.what()).rfind(target + ": cannot write", 0) == 0 ? 0 : 2);
    } catch (...) {
      _exit(2);
    }
    _exit(1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

Image gradient(int w, int h) {
  Image im(w, h);
  for (size_t i = 0; i < im.rgb.size(); ++i) im.rgb[i] = float(i % 97) * 0.01f;
  return im;
}

TEST(AtomicFile, WritesTheWholeFileAndLeavesNoTemporary) {
  const std::string dir = scratch_dir("atomic-whole");
  write_file_atomically(dir + "/a.txt", "first");
  write_file_atomically(dir + "/a.txt", "second, longer");
  EXPECT_EQ(read_file_bytes(dir + "/a.txt"), "second, longer");
  EXPECT_TRUE(files_besides(dir, {"a.txt"}).empty());
}

TEST(AtomicFile, AFailedWriteKeepsThePreviousFileAndNamesTheTarget) {
  const std::string dir = scratch_dir("atomic-full");
  const std::string target = dir + "/a.txt";
  write_bytes(target, "the previous good file");
  const int status = under_file_size_limit(1000, target, [&] { write_file_atomically(target, std::string(5000, 'x')); });
  EXPECT_EQ(status, 0);
  EXPECT_EQ(read_file_bytes(target), "the previous good file");
  EXPECT_TRUE(files_besides(dir, {"a.txt"}).empty());
}

TEST(AtomicFile, AnUnfinishedFileIsRemovedAndTheTargetUntouched) {
  const std::string dir = scratch_dir("atomic-abandon");
  write_bytes(dir + "/a.txt", "old");
  {
    AtomicFile f(dir + "/a.txt");
    f.write("half of a new file");
  }
  EXPECT_EQ(read_file_bytes(dir + "/a.txt"), "old");
  EXPECT_TRUE(files_besides(dir, {"a.txt"}).empty());
  EXPECT_THROW(AtomicFile(dir + "/a.txt/below"), RunError);  // the parent is a regular file
}

// Defect 11 of issue 26: a signal that ends the process removes the
// temporaries first (util/fatal_signals.h), and the process still ends by
// that signal. In a child: a temporary is made, then the signal raised.
// A signal whose disposition was not the default (a sanitizer's SIGSEGV)
// keeps that disposition, and is skipped here.
TEST(AtomicFile, EverySignalThatEndsTheProcessRemovesTheTemporaryFirst) {
  const std::string dir = scratch_dir("atomic-signals");
  std::vector<int> signals = {SIGHUP,  SIGINT,    SIGQUIT, SIGUSR1, SIGUSR2, SIGPIPE,  SIGALRM,  SIGTERM,  SIGXCPU,
                              SIGXFSZ, SIGVTALRM, SIGPROF, SIGPOLL, SIGPWR,  SIGRTMIN, SIGRTMAX, SIGABRT,  SIGSEGV,
                              SIGBUS,  SIGFPE,    SIGILL,  SIGTRAP, SIGSYS,  SIGSTKFLT};
  constexpr int kSkipped = 77;
  int skipped = 0;
  for (int signal : signals) {
    SCOPED_TRACE(strsignal(signal));
    const pid_t pid = fork();
    if (pid == 0) {
      struct sigaction before {};
      sigaction(signal, nullptr, &before);
      if (before.sa_handler != SIG_DFL) _exit(kSkipped);
      const rlimit no_core{0, 0};  // SIGQUIT, SIGSEGV, ... would dump one
      setrlimit(RLIMIT_CORE, &no_core);
      remove_temporaries_on_fatal_signals();
      AtomicFile file(dir + "/a.txt");
      file.write("half of a file");
      file.flush();
      raise(signal);
      _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == kSkipped) {
      ++skipped;
      continue;
    }
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << status;
    EXPECT_EQ(files_besides(dir, {}), std::vector<std::string>());
  }
  EXPECT_LE(skipped, 6);  // the synchronous ones, at most
}

// A 1x1 EXR is smaller than stdio's buffer: its write error shows only at
// the flush, which must be checked.
TEST(AtomicOutputs, ATinyExrThatCannotBeWrittenFailsAndKeepsThePreviousFile) {
  const std::string dir = scratch_dir("atomic-exr");
  const std::string target = dir + "/a.exr";
  write_exr(target, gradient(16, 16));
  const std::string before = read_file_bytes(target);
  EXPECT_EQ(under_file_size_limit(100, target, [&] { write_exr(target, gradient(1, 1)); }), 0);
  EXPECT_EQ(read_file_bytes(target), before);
  EXPECT_TRUE(files_besides(dir, {"a.exr"}).empty());
}

// stb's own file writer ignores fwrite's result; ours does not.
TEST(AtomicOutputs, APngThatCannotBeWrittenFailsAndKeepsThePreviousFile) {
  const std::string dir = scratch_dir("atomic-png");
  const std::string target = dir + "/a.png";
  write_bytes(target, "previous png");
  EXPECT_EQ(under_file_size_limit(200, target, [&] { write_png_preview(target, gradient(64, 64), 0.0); }), 0);
  EXPECT_EQ(read_file_bytes(target), "previous png");
  EXPECT_TRUE(files_besides(dir, {"a.png"}).empty());
}

const std::string kRender16 = " --method pt --spp 1 --width 16 --height 16 --quiet";

// A render whose EXR cannot be written exits 1, one line naming the file,
// and the previous good EXR survives (it used to become a truncated file).
TEST(AtomicOutputs, ARenderOnAFullDiskKeepsThePreviousExr) {
  const std::string dir = scratch_dir("atomic-render");
  const std::string scene = source_path("scenes/cornell.gltf");
  ASSERT_EQ(run_cli("render " + scene + kRender16 + " --out " + dir + "/a.exr").status, 0);
  const std::string before = read_file_bytes(dir + "/a.exr");
  CliResult r = testing::run_cli_in_shell("ulimit -f 1;", "render " + scene + kRender16 + " --seed 7 --out " + dir + "/a.exr");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find(dir + "/a.exr: cannot write"), std::string::npos) << r.output;
  EXPECT_EQ(read_file_bytes(dir + "/a.exr"), before);
  EXPECT_TRUE(read_exr(dir + "/a.exr").width == 16);
  EXPECT_TRUE(files_besides(dir, {"a.exr", "a.png"}).empty());
}

TEST(AtomicOutputs, HitsStatsAndDiffThatCannotBeWrittenExitOneAndKeepThePreviousFiles) {
  const std::string dir = scratch_dir("atomic-files");
  const std::string scene = source_path("scenes/cornell.gltf");
  // 200 rays: 1600 bytes of hits.
  std::string rays;
  for (int i = 0; i < 200; ++i) {
    const float v[8] = {0.5f, 0.5f, 0.5f, 0.0f, 0.0f, -1.0f, 0.0f, 1e30f};
    rays.append(reinterpret_cast<const char*>(v), sizeof v);
  }
  write_bytes(dir + "/r.rays", rays);
  write_bytes(dir + "/h.hits", "previous hits");
  CliResult hits = testing::run_cli_in_shell("ulimit -f 1;", "trace-rays " + scene + " " + dir + "/r.rays " + dir + "/h.hits");
  EXPECT_EQ(hits.status, 1) << hits.output;
  EXPECT_NE(hits.output.find(dir + "/h.hits: cannot write"), std::string::npos) << hits.output;
  EXPECT_EQ(read_file_bytes(dir + "/h.hits"), "previous hits");

  // No rays: the hits file is empty and fits any limit, the --stats file does not.
  write_bytes(dir + "/none.rays", "");
  write_bytes(dir + "/s.json", "previous stats");
  CliResult stats = testing::run_cli_in_shell(
      "ulimit -f 0;", "trace-rays " + scene + " " + dir + "/none.rays " + dir + "/n.hits --stats " + dir + "/s.json");
  EXPECT_EQ(stats.status, 1) << stats.output;
  EXPECT_NE(stats.output.find(dir + "/s.json: cannot write"), std::string::npos) << stats.output;
  EXPECT_EQ(read_file_bytes(dir + "/s.json"), "previous stats");

  ASSERT_EQ(run_cli("render " + scene + kRender16 + " --out " + dir + "/a.exr").status, 0);
  ASSERT_EQ(run_cli("render " + scene + kRender16 + " --seed 2 --out " + dir + "/b.exr").status, 0);
  write_bytes(dir + "/d.exr", "previous diff");
  CliResult diff = testing::run_cli_in_shell("ulimit -f 1;", "compare " + dir + "/a.exr " + dir + "/b.exr --diff " + dir + "/d.exr");
  EXPECT_EQ(diff.status, 1) << diff.output;
  EXPECT_NE(diff.output.find(dir + "/d.exr: cannot write"), std::string::npos) << diff.output;
  EXPECT_EQ(read_file_bytes(dir + "/d.exr"), "previous diff");
  EXPECT_TRUE(files_besides(dir, {"r.rays", "h.hits", "none.rays", "n.hits", "s.json", "a.exr", "a.png", "b.exr", "b.png",
                                  "d.exr"}).empty());
}

// Defect 2 of issue 26: an EXR larger than stdio's 4 KB buffer fails
// inside writePixels; OpenEXR's destructor then asked the failed stream
// for its position outside any try, and that throw aborted the program
// ("terminate called after throwing ps::RunError", exit 134).
TEST(AtomicOutputs, AnExrLargerThanTheStdioBufferThatCannotBeWrittenFailsCleanly) {
  const std::string dir = scratch_dir("atomic-exr-large");
  const std::string target = dir + "/a.exr";
  write_bytes(target, "previous exr");
  EXPECT_EQ(under_file_size_limit(2000, target, [&] { write_exr(target, gradient(64, 64)); }), 0);
  EXPECT_EQ(read_file_bytes(target), "previous exr");
  EXPECT_TRUE(files_besides(dir, {"a.exr"}).empty());

  const std::string scene = source_path("scenes/cornell.gltf");
  const std::string eyelight = "render " + scene + " --method eyelight --width 64 --height 64 --out ";
  ASSERT_EQ(run_cli(eyelight + dir + "/b.exr").status, 0);
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 1 --width 64 --height 64 --quiet --out " + dir + "/c.exr").status,
            0);
  for (const std::string& args : {eyelight + dir + "/a.exr", "compare " + dir + "/b.exr " + dir + "/c.exr --diff " + target}) {
    const testing::StderrRun r = testing::run_for_stderr(args, "ulimit -f 4; ");  // compare's metrics go to stdout
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(target + ": cannot write EXR: File too large"), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(read_file_bytes(target), "previous exr");
  }
  EXPECT_TRUE(files_besides(dir, {"a.exr", "b.exr", "b.png", "c.exr", "c.png"}).empty());
}

// Defect 9: a dump of --dump-every that failed mid-run lost the image. A
// file-size limit of 8 KB takes the 16x16 image, its preview and the
// statistics but not a dump's hit points (about 33 KB): the run goes on to
// its last iteration, writes its outputs, and exits 1 naming --dump.
TEST(AtomicOutputs, ADumpThatFailsMidRunCostsNeitherTheRunNorItsImage) {
  const std::string dir = scratch_dir("atomic-dump-every");
  const std::string scene = source_path("scenes/cornell.gltf");
  CliResult r = testing::run_cli_in_shell(
      "ulimit -f 16;", "render " + scene + " --method ups --iterations 3 --photons 300 --width 16 --height 16 --quiet --out " +
                           dir + "/o.exr --stats " + dir + "/s.json --dump " + dir + "/dump --dump-every 1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("photonshoot render: --dump " + dir + "/dump/iter-0001: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("hit_points.csv: cannot write: File too large"), std::string::npos) << r.output;
  const Image image = read_exr(dir + "/o.exr");
  std::string iterations;
  for (const auto& [key, value] : image.metadata)
    if (key == "iterations_run") iterations = value;
  EXPECT_EQ(iterations, "3");
  EXPECT_TRUE(std::filesystem::exists(dir + "/o.png"));
  EXPECT_NE(read_file_bytes(dir + "/s.json").find("\"iterations\": 3"), std::string::npos);
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

// Defect 7 (and 9, at the library): a checkpoint, a --dump-every dump or
// the convergence CSV that cannot be written mid-run used to end the run;
// each goes into the late failures and the run goes on to its last
// iteration. The places are taken by directories, which the command's
// checks would refuse before the work: here they stand for what goes wrong
// during it.
TEST(ProgressiveRun, ACheckpointADumpOrTheCsvThatFailsMidRunCostsNothingElse) {
  const std::string dir = scratch_dir("progressive-late");
  std::filesystem::create_directories(dir + "/o.iter0002.exr");
  std::filesystem::create_directories(dir + "/dump/iter-0002/hit_points.csv");
  std::filesystem::create_directories(dir + "/o.convergence.csv");
  SppmSettings sppm;
  sppm.photons_per_pass = 300;
  SppmRenderer renderer(testing::cornell().ctx, sppm);
  const Image reference(testing::kCornellSize, testing::kCornellSize);
  LateFailures late;
  ConvergenceCsv csv(dir + "/o.convergence.csv", reference, late);
  ProgressiveRunSettings run;
  run.iterations = 4;
  run.quiet = true;
  run.convergence = &csv;
  run.checkpoint_prefix = dir + "/o";
  run.dump_every = 2;
  run.dump_dir = dir + "/dump";
  ASSERT_NO_THROW(run_progressive(renderer, run, late));
  EXPECT_EQ(renderer.iterations(), 4);
  const std::vector<std::string> expected = {
      dir + "/o.convergence.csv: cannot write: it exists and is not a regular file",
      dir + "/o.iter0002.exr: cannot write EXR: it exists and is not a regular file",
      "--dump " + dir + "/dump/iter-0002: " + dir + "/dump/iter-0002/hit_points.csv: cannot write: it exists and is not a regular file"};
  EXPECT_EQ(late.messages(), expected);
  for (const char* written : {"/o.iter0001.exr", "/o.iter0004.exr", "/dump/iter-0004/radius.exr"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir + written)) << written;
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/o.convergence.csv"));
  EXPECT_THROW(late.throw_first("the image was written"), RunError);
}

// After the image, too, a file that fails costs only itself: a rapt run
// of 300 iterations at 4x4 has 25 KB of statistics (an entry per chain
// pass) and files of at most 2 KB, so under a 4 KB file-size limit only
// --stats fails; the dump written after it is whole, and the message names
// the statistics.
TEST(AtomicOutputs, StatisticsThatFailAfterTheImageCostOnlyThemselves) {
  const std::string dir = scratch_dir("atomic-late-stats");
  CliResult r = testing::run_cli_in_shell(
      "ulimit -f 8;", "render " + source_path("scenes/cornell.gltf") +
                          " --method rapt --iterations 300 --photons 50 --width 4 --height 4 --quiet --out " + dir +
                          "/o.exr --stats " + dir + "/s.json --dump " + dir + "/dump");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("photonshoot render: " + dir + "/s.json: cannot write: File too large; ", 0), 0u) << r.output;
  EXPECT_EQ(read_exr(dir + "/o.exr").width, 4);
  EXPECT_TRUE(std::filesystem::exists(dir + "/o.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/s.json"));
  EXPECT_EQ(read_exr(dir + "/dump/flux_chain.exr").width, 4);
  EXPECT_EQ(files_besides(dir, {"o.exr", "o.png", "dump"}), std::vector<std::string>());
}

// Defect 10: a legal name of 244 to 255 bytes failed after the render,
// its temporary's name (12 bytes longer) being too long. A name the file
// system cannot hold (a checkpoint's, 9 bytes longer than --out's) is
// refused before the work.
TEST(AtomicOutputs, TheLongestLegalNamesAreWrittenAndTooLongOnesRefusedBeforeTheWork) {
  const std::string dir = scratch_dir("atomic-long-names");
  const std::string scene = source_path("scenes/cornell.gltf");
  const std::string out = dir + "/" + std::string(251, 'o') + ".exr", stats = dir + "/" + std::string(255, 's');
  CliResult r = run_cli("render " + scene + kRender16 + " --out " + out + " --stats " + stats);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(read_exr(out).width, 16);
  EXPECT_TRUE(std::filesystem::exists(preview_path_for(out)));
  EXPECT_NE(read_file_bytes(stats).find("\"method\": \"pt\""), std::string::npos);
  EXPECT_EQ(files_besides(dir, {std::filesystem::path(out).filename().string(),
                                std::filesystem::path(preview_path_for(out)).filename().string(),
                                std::filesystem::path(stats).filename().string()})
                .size(),
            0u);

  ASSERT_EQ(run_cli("render " + scene + kRender16 + " --out " + dir + "/ref.exr").status, 0);
  const std::string long_out = dir + "/" + std::string(240, 'l') + ".exr";
  r = run_cli("render " + scene + " --method ups --iterations 2 --photons 300 --width 16 --height 16 --quiet --reference " +
              dir + "/ref.exr --out " + long_out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("File name too long"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(long_out));
}

// Refused with exit 2 before any work, by file identity (a hard link, "./",
// "//", "dir/../dir"), not by spelling; the inputs are left as they were
// and nothing is written.
TEST(OutputChecks, AnOutputThatIsAnInputOrAnotherOutputIsRefusedBeforeTheWork) {
  const std::string dir = scratch_dir("output-checks");
  const std::string scene = dir + "/s.gltf";
  std::filesystem::copy_file(source_path("scenes/cornell.gltf"), scene);
  const std::string scene_bytes = read_file_bytes(scene);
  std::filesystem::create_hard_link(scene, dir + "/link.exr");
  write_bytes(dir + "/plain", "a regular file");
  struct Case {
    std::string args, named;
  };
  const std::vector<Case> cases = {
      {"render " + scene + kRender16 + " --out " + dir + "/link.exr", "the scene"},
      {"render " + scene + kRender16 + " --out " + dir + "/o.exr --stats " + dir + "/./o.exr", "--out"},
      {"render " + scene + kRender16 + " --out " + dir + "/o.png", ".exr"},
      {"render " + scene + kRender16 + " --out " + dir + "/plain/o.exr", "cannot create directory"},
      {"render " + scene + kRender16 + " --out " + dir + "/o.exr --stats " + dir + "/plain/s.json", "cannot create directory"},
      {"render " + scene + kRender16 + " --out " + dir, ".exr"},
      {"render " + scene + " --method ups --iterations 1 --width 16 --height 16 --quiet --out " + dir + "/o.exr --dump " + dir +
           "/plain",
       "--dump"},
      {"trace-rays " + scene + " " + dir + "/r.rays " + dir + "/r.rays", "the rays file"},
      {"trace-rays " + scene + " " + dir + "/r.rays " + dir + "/../" + std::filesystem::path(dir).filename().string() + "/s.gltf", "the scene"},
      {"compare " + dir + "/a.exr " + dir + "/b.exr --diff " + dir + "//b.exr", "the test image"},
      {"compare " + dir + "/a.exr " + dir + "/b.exr --diff " + dir + "/a.exr", "the reference"},
  };
  write_bytes(dir + "/r.rays", std::string(32, '\0'));
  for (const Case& c : cases) {
    CliResult r = run_cli(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_EQ(count_lines(r.output), 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.named), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_EQ(read_file_bytes(scene), scene_bytes);
  EXPECT_EQ(read_file_bytes(dir + "/r.rays"), std::string(32, '\0'));
  EXPECT_FALSE(std::filesystem::exists(dir + "/o.exr"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/o.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/o.png.png"));
}

// A dump that cannot be written (a file-size limit of 8 KB takes the
// image, not the dump's 33 KB of hit points): the render's EXR and PNG are
// written first, and the message names --dump. A place the dump cannot
// take at all (a directory where a file goes) is refused before the work
// (test OutputChecks.TheFilesOfDumpAreOutputs).
TEST(OutputChecks, AFailingDumpKeepsTheImageAndNamesTheOption) {
  const std::string dir = scratch_dir("dump-fails");
  const std::string scene = source_path("scenes/cornell.gltf");
  CliResult r = testing::run_cli_in_shell(
      "ulimit -f 16;", "render " + scene + " --method ups --iterations 2 --photons 500 --width 16 --height 16 --quiet --out " +
                           dir + "/o.exr --dump " + dir + "/dump");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("photonshoot render: --dump " + dir + "/dump: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("hit_points.csv"), std::string::npos) << r.output;
  EXPECT_EQ(read_exr(dir + "/o.exr").width, 16);
  EXPECT_TRUE(std::filesystem::exists(dir + "/o.png"));
}

}  // namespace
}  // namespace ps
