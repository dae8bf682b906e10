// Inputs that are not regular files (util/input_file.h): a directory or a
// FIFO as the scene, a buffer it names, the rays, an EXR to compare or the
// --reference is refused naming the file, exit 2, before anything is read
// (a directory used to ask for 2^63 bytes, a FIFO to block for ever). And
// running out of memory on a file says which file and how much.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "cli_stderr.h"
#include "gltf_test_files.h"
#include "util/error.h"
#include "util/input_file.h"

namespace ps {
namespace {

using testing::line_count;
using testing::replaced;
using testing::run_for_stderr;
using testing::StderrRun;
using testing::scratch_dir;
using testing::source_path;
using testing::triangle_gltf;
using testing::write_file_bytes;

void expect_refused(const StderrRun& r, const std::string& path, const std::string& problem) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(path + ": " + problem), std::string::npos) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
}

struct Specials {
  std::string dir, directory, fifo;
};

Specials make_specials(const std::string& name) {
  Specials s;
  s.dir = scratch_dir(name);
  s.directory = s.dir + "/a_directory";
  s.fifo = s.dir + "/a_fifo";
  std::filesystem::create_directory(s.directory);
  EXPECT_EQ(mkfifo(s.fifo.c_str(), 0600), 0);
  return s;
}

const char* const kIsDirectory = "is a directory, not a regular file";
const char* const kIsFifo = "is a FIFO (named pipe), not a regular file";

TEST(InputFile, ReadsARegularFileWhole) {
  std::string dir = scratch_dir("input-file-regular");
  std::string bytes("a\0b\xff", 4);
  write_file_bytes(dir + "/f", bytes);
  std::vector<unsigned char> read = read_input_file(dir + "/f");
  EXPECT_EQ(std::string(read.begin(), read.end()), bytes);
  EXPECT_EQ(input_file_problem(dir + "/f"), "");
  write_file_bytes(dir + "/empty", "");
  EXPECT_TRUE(read_input_file(dir + "/empty").empty());
}

TEST(InputFile, RefusesWhatIsNotARegularFileNamingIt) {
  Specials s = make_specials("input-file-special");
  for (const auto& [path, problem] : {std::pair{s.directory, kIsDirectory}, std::pair{s.fifo, kIsFifo},
                                      std::pair{s.dir + "/absent", "cannot open file: No such file or directory"}}) {
    EXPECT_EQ(input_file_problem(path), problem);
    for (int k = 0; k < 2; ++k) {
      try {
        if (k == 0) read_input_file(path);
        else require_regular_file(path);
        ADD_FAILURE() << path << " was accepted";
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": " + problem);
      }
    }
  }
  EXPECT_EQ(input_file_problem("/dev/null"), "is a character device, not a regular file");
}

TEST(InputFileCli, DirectoryOrFifoAsSceneIsRefused) {
  Specials s = make_specials("input-cli-scene");
  for (const char* command : {"info", "render"}) {
    expect_refused(run_for_stderr(std::string(command) + " " + s.directory), s.directory, kIsDirectory);
    expect_refused(run_for_stderr(std::string(command) + " " + s.fifo), s.fifo, kIsFifo);
  }
}

TEST(InputFileCli, DirectoryOrFifoAsRaysIsRefused) {
  Specials s = make_specials("input-cli-rays");
  std::string scene = source_path("scenes/cornell.gltf");
  expect_refused(run_for_stderr("trace-rays " + scene + " " + s.directory + " " + s.dir + "/out.hits"), s.directory,
                 kIsDirectory);
  expect_refused(run_for_stderr("trace-rays " + scene + " " + s.fifo + " " + s.dir + "/out.hits"), s.fifo, kIsFifo);
}

TEST(InputFileCli, DirectoryOrFifoAsAnExrIsRefused) {
  Specials s = make_specials("input-cli-exr");
  std::string image = s.dir + "/image.exr";
  StderrRun made = run_for_stderr("render " + source_path("scenes/cornell.gltf") +
                         " --method eyelight --width 8 --height 8 --out " + image);
  ASSERT_EQ(made.status, 0) << made.err;
  expect_refused(run_for_stderr("compare " + s.directory + " " + image), s.directory, kIsDirectory);
  expect_refused(run_for_stderr("compare " + image + " " + s.fifo), s.fifo, kIsFifo);
  expect_refused(run_for_stderr("render " + source_path("scenes/cornell.gltf") +
                             " --method ups --iterations 1 --photons 100 --width 8 --height 8 --quiet --out " +
                             s.dir + "/r.exr --reference " + s.fifo),
                 s.fifo, kIsFifo);
}

TEST(InputFileCli, ABufferFileThatIsAFifoIsRefused) {
  Specials s = make_specials("input-cli-buffer");
  std::string scene = s.dir + "/t.gltf";
  write_file_bytes(scene, replaced(triangle_gltf(),
                                   "\"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"",
                                   "\"a_fifo\""));
  StderrRun r = run_for_stderr("info " + scene);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("a_fifo : is a FIFO (named pipe), not a regular file"), std::string::npos) << r.err;
}

// Running out of memory --------------------------------------------------------

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;  // reserves terabytes of shadow memory: no ulimit -v
#else
constexpr bool kAddressSanitizer = false;
#endif

// A sparse accessor without a buffer view has no bytes in the file: its
// 2^26 zero positions (768 MiB) are made in memory, more than a 400 MiB
// address space holds.
TEST(InputFileCli, OutOfMemoryNamesTheFileAndTheSize) {
  if (kAddressSanitizer) GTEST_SKIP() << "ulimit -v cannot be used under AddressSanitizer";
  std::string dir = scratch_dir("input-cli-memory");
  std::string scene = dir + "/huge.gltf";
  std::string text = replaced(triangle_gltf(),
                              "{\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"bufferView\":0,\"byteOffset\":0}",
                              "{\"componentType\":5126,\"count\":67108864,\"type\":\"VEC3\",\"sparse\":{\"count\":1,"
                              "\"indices\":{\"bufferView\":0,\"componentType\":5121},\"values\":{\"bufferView\":0}}}");
  write_file_bytes(scene, replaced(text, "\"byteLength\":36}]", "\"byteLength\":12}]"));
  StderrRun r = run_for_stderr("info " + scene, "ulimit -v 400000; ");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(scene + ": out of memory for accessor 0's 67108864 elements (805306368 bytes)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
}

}  // namespace
}  // namespace ps
