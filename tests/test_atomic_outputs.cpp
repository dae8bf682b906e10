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
#include <filesystem>
#include <fstream>
#include <functional>

#include "cli_runner.h"
#include "image/exr_io.h"
#include "image/png_preview.h"
#include "util/atomic_file.h"
#include "util/error.h"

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

// A dump that cannot be written: the render's EXR and PNG are written
// first, and the message names --dump.
TEST(OutputChecks, AFailingDumpKeepsTheImageAndNamesTheOption) {
  const std::string dir = scratch_dir("dump-fails");
  const std::string scene = source_path("scenes/cornell.gltf");
  std::filesystem::create_directories(dir + "/dump/radius.exr");  // the dump's file cannot replace a directory
  CliResult r = run_cli("render " + scene + " --method ups --iterations 2 --photons 500 --width 16 --height 16 --quiet --out " +
                        dir + "/o.exr --dump " + dir + "/dump");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("photonshoot render: --dump " + dir + "/dump: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("radius.exr"), std::string::npos) << r.output;
  EXPECT_EQ(read_exr(dir + "/o.exr").width, 16);
  EXPECT_TRUE(std::filesystem::exists(dir + "/o.png"));
}

}  // namespace
}  // namespace ps
