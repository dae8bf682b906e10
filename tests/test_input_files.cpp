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
using testing::read_file_bytes;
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
  EXPECT_NE(r.err.find("buffer 0's file a_fifo: is a FIFO (named pipe), not a regular file"), std::string::npos) << r.err;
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
  // 2^26 positions are 22369621 triangles, more than the default --max-triangles.
  StderrRun r = run_for_stderr("info " + scene + " --max-triangles 30000000", "ulimit -v 400000; ");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(scene + ": out of memory for accessor 0's 67108864 elements (805306368 bytes)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
}

// Memory bounds (issue 26, defect 23) -------------------------------------------

// A scene of `nodes` nodes placing one mesh whose POSITION accessor has
// `count` elements and no buffer view (zeros, section 3.6.2.3), and a camera.
std::string nodes_placing_one_zero_mesh(int nodes, uint64_t count) {
  std::string list, placed;
  for (int i = 0; i < nodes; ++i) {
    list += (i ? "," : "") + std::to_string(i);
    placed += std::string(i ? "," : "") + "{\"mesh\":0}";
  }
  return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[" + list + "," + std::to_string(nodes) +
         "]}],\"nodes\":[" + placed + ",{\"camera\":0,\"translation\":[0,0,2]}],"
         "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"material\":0}]}],"
         "\"accessors\":[{\"componentType\":5126,\"count\":" + std::to_string(count) + ",\"type\":\"VEC3\"}],"
         "\"materials\":[{\"emissiveFactor\":[1,1,1]}],"
         "\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.8,\"znear\":0.01}}]}";
}

// One zero accessor of 2^26 - 1 positions placed by 64 nodes: 1,431,655,744
// triangles from a 2.7 KB file, about 44 GB to build. The triangles are
// now counted before any accessor is read and the scene refused, exit 2,
// with the number; the old reader set out to build them (under a 2 GB
// address space: out of memory, exit 1).
TEST(SceneMemory, ASceneOfMoreTrianglesThanTheLimitIsRefusedBeforeItIsRead) {
  if (kAddressSanitizer) GTEST_SKIP() << "ulimit -v cannot be used under AddressSanitizer";
  std::string dir = scratch_dir("memory-triangles");
  std::string scene = dir + "/many.gltf";
  write_file_bytes(scene, nodes_placing_one_zero_mesh(64, 67108863));
  EXPECT_LT(std::filesystem::file_size(scene), 2800u);
  for (const std::string& command : {"info " + scene, "render " + scene + " --method eyelight --out " + dir + "/x.exr",
                                     "render " + scene + " --method pt --max-triangles 1431655743 --out " + dir + "/x.exr"}) {
    StderrRun r = run_for_stderr(command, "ulimit -v 2000000; ");
    EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(scene + ": the scene has 1431655744 triangles, more than --max-triangles "), std::string::npos)
        << r.err;
    EXPECT_EQ(line_count(r.err), 1) << r.err;
  }
}

// The limit is exact, and every command that reads a scene takes it.
TEST(SceneMemory, TheTriangleLimitIsExactAndEveryCommandTakesIt) {
  std::string dir = scratch_dir("memory-limit");
  std::string scene = dir + "/sixty_four.gltf";
  write_file_bytes(scene, nodes_placing_one_zero_mesh(64, 3));  // 64 degenerate triangles
  write_file_bytes(dir + "/in.rays", "");
  StderrRun fits = run_for_stderr("info " + scene + " --max-triangles 64");
  EXPECT_EQ(fits.status, 0) << fits.err;
  const std::string more = scene + ": the scene has 64 triangles, more than --max-triangles 63";
  expect_refused(run_for_stderr("info " + scene + " --max-triangles 63"), scene, "the scene has 64 triangles");
  for (const std::string& command :
       {"render " + scene + " --method eyelight --max-triangles 63 --out " + dir + "/x.exr",
        "trace-rays " + scene + " " + dir + "/in.rays " + dir + "/out.hits --max-triangles 63",
        "trace-photons " + scene + " " + dir + "/in.u " + dir + "/out.photons --write-u 1 --max-triangles 63"}) {
    StderrRun r = run_for_stderr(command);
    EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(more), std::string::npos) << command << "\n" << r.err;
  }
}

// A buffer naming a 2 GB file (sparse on disk) whose byteLength says 36:
// the old reader read the 2 GB whole before tinygltf compared the sizes
// (under a 1 GB address space: out of memory). The size is checked first.
TEST(SceneMemory, ABufferFileOfAnotherSizeIsRefusedBeforeItIsRead) {
  if (kAddressSanitizer) GTEST_SKIP() << "ulimit -v cannot be used under AddressSanitizer";
  std::string dir = scratch_dir("memory-buffer-size");
  write_file_bytes(dir + "/big.bin", "");
  std::filesystem::resize_file(dir + "/big.bin", uint64_t(1) << 31);
  std::string scene = dir + "/t.gltf";
  write_file_bytes(scene, replaced(triangle_gltf(),
                                   "\"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"",
                                   "\"big.bin\""));
  expect_refused(run_for_stderr("info " + scene, "ulimit -v 1000000; "), scene,
                 "buffer 0's file big.bin holds 2147483648 bytes, but its byteLength is 36");
}

// 200 buffers no accessor uses, each naming one 20 MB file: the old reader
// read the file 200 times and kept each copy (4 GB; under a 1 GB address
// space, out of memory). Only the buffers accessors use are read now.
TEST(SceneMemory, BuffersNoAccessorUsesAreNotRead) {
  if (kAddressSanitizer) GTEST_SKIP() << "ulimit -v cannot be used under AddressSanitizer";
  std::string dir = scratch_dir("memory-unused-buffers");
  write_file_bytes(dir + "/unused.bin", "");
  std::filesystem::resize_file(dir + "/unused.bin", 20u << 20);
  std::string buffers = "{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64,"
                        "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"}";
  for (int i = 0; i < 200; ++i) buffers += ",{\"byteLength\":20971520,\"uri\":\"unused.bin\"}";
  std::string scene = dir + "/t.gltf";
  write_file_bytes(scene, replaced(triangle_gltf(),
                                   "{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64,"
                                   "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"}",
                                   buffers));
  StderrRun r = run_for_stderr("info " + scene, "ulimit -v 1000000; ");
  EXPECT_EQ(r.status, 0) << r.err;
  // A used buffer in a file is read, and its bytes are the triangle's.
  write_file_bytes(dir + "/used.bin", std::string("\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0", 36));
  write_file_bytes(dir + "/u.gltf", replaced(replaced(read_file_bytes(scene), "\"uri\":\"data:application/octet-stream;base64,"
                                                                              "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"",
                                                      "\"uri\":\"used.bin\""),
                                             "{\"byteLength\":20971520,\"uri\":\"unused.bin\"}", "{\"byteLength\":5,\"uri\":\"nowhere.bin\"}"));
  testing::CliResult info = testing::run_cli("info " + dir + "/u.gltf");
  EXPECT_EQ(info.status, 0) << info.output;
  EXPECT_NE(info.output.find("bounds max: 1 1 0\n"), std::string::npos) << info.output;
}

}  // namespace
}  // namespace ps
