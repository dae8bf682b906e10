// What is checked before any work (notes/formats.md, "Outputs"), exit 2:
// every file a run writes, named in advance (the checkpoints of --reference,
// the files of --dump, the numbered dumps of --dump-every), against every
// file it reads (the scene and each buffer or image file the scene names)
// and against one another; a write-protected output is refused; a refused
// run creates nothing. Tests run as root, where chmod stops nothing: the
// policy on write-protected files goes by the mode bits.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "gltf_test_files.h"
#include "image/exr_io.h"
#include "scene/gltf_load.h"
#include "sppm/sppm_dump.h"

namespace ps {
namespace {

using testing::CliResult;
using testing::count_lines;
using testing::read_file_bytes;
using testing::replaced;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;
using testing::write_file_bytes;
namespace fs = std::filesystem;

const std::string kSppm16 = " --width 16 --height 16 --quiet --photons 300";
const std::string kTriangleData =
    "\"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"";

void expect_refused(const CliResult& r, const std::string& args, const std::string& named) {
  EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
  EXPECT_EQ(count_lines(r.output), 1) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(named), std::string::npos) << args << "\n" << r.output;
}

void expect_refused(const std::string& args, const std::string& named) { expect_refused(run_cli(args), args, named); }

mode_t file_mode(const std::string& path) {
  struct stat st {};
  stat(path.c_str(), &st);
  return st.st_mode & 07777;
}

// The one-triangle scene as d/s.gltf and d/s.glb, its buffer in the file
// "b uf.bin" (the URI percent-encoded, as tinygltf decodes it) and an
// image "tex.png", which the reader opens too (it reads the file, then
// skips decoding it).
struct SceneFiles {
  std::string gltf, glb, buffer, image, buffer_bytes;
};

SceneFiles scene_with_files(const std::string& dir) {
  SceneFiles f{dir + "/s.gltf", dir + "/s.glb", dir + "/b uf.bin", dir + "/tex.png",
               testing::split_data_uri(testing::triangle_gltf()).bin};
  const std::string json = replaced(replaced(testing::triangle_gltf(), kTriangleData, "\"b%20uf.bin\""), "\"cameras\":",
                                    "\"images\":[{\"uri\":\"tex.png\"}],\n\"cameras\":");
  write_file_bytes(f.gltf, json);
  write_file_bytes(f.glb, testing::make_glb(json, ""));
  write_file_bytes(f.buffer, f.buffer_bytes);
  write_file_bytes(f.image, "not a PNG: the reader never decodes it");
  return f;
}

// What the reader opens besides the file itself, found before it reads
// anything: the buffer's and the image's files, percent-decoded, beside the
// scene; none for data URIs; none for a file the reader would refuse.
TEST(OutputChecks, TheFilesASceneNamesAreListedBeforeItIsRead) {
  const std::string dir = scratch_dir("checks-scene-list");
  const SceneFiles f = scene_with_files(dir);
  const std::vector<std::string> named = {f.buffer, f.image};
  EXPECT_EQ(gltf_external_files(f.gltf), named);
  EXPECT_EQ(gltf_external_files(f.glb), named);
  write_file_bytes(dir + "/data.gltf", testing::triangle_gltf());
  EXPECT_EQ(gltf_external_files(dir + "/data.gltf"), std::vector<std::string>());
  write_file_bytes(dir + "/broken.gltf", "{\"buffers\": [{\"uri\": \"b%20uf.bin\"}");
  EXPECT_EQ(gltf_external_files(dir + "/broken.gltf"), std::vector<std::string>());
  EXPECT_EQ(gltf_external_files(dir + "/absent.gltf"), std::vector<std::string>());
  fs::remove(f.image);  // a missing image is a warning: nothing is opened
  EXPECT_EQ(gltf_external_files(f.gltf), std::vector<std::string>{f.buffer});
}

// Defect 5 of issue 26: only the .gltf itself used to be an input, and
// --stats, trace-rays' hits or trace-photons' files replaced its buffer.
TEST(OutputChecks, EveryFileTheSceneReadsIsAnInput) {
  const std::string dir = scratch_dir("checks-scene-files");
  const SceneFiles f = scene_with_files(dir);
  write_file_bytes(dir + "/r.rays", std::string(32, '\0'));
  const std::string q = "'" + f.buffer + "'";
  const std::string named = "is a file the scene reads";
  for (const std::string& scene : {f.gltf, f.glb}) {
    SCOPED_TRACE(scene);
    for (const std::string& args :
         {"trace-rays " + scene + " " + dir + "/r.rays " + q, "trace-rays " + scene + " " + dir + "/r.rays " + dir +
                                                                  "/h.hits --stats " + q,
          "trace-photons " + scene + " " + dir + "/p.u " + q, "trace-photons " + scene + " " + q + " " + dir +
                                                                   "/p.photons --write-u 10",
          "render " + scene + " --method eyelight --width 8 --height 8 --out " + dir + "/o.exr --stats " + q,
          "render " + scene + " --method eyelight --width 8 --height 8 --out " + dir + "/o.exr --stats " + f.image})
      expect_refused(args, named);
  }
  EXPECT_TRUE(read_file_bytes(f.buffer) == f.buffer_bytes);
  EXPECT_EQ(read_file_bytes(f.image), "not a PNG: the reader never decodes it");
  EXPECT_FALSE(fs::exists(dir + "/o.exr"));
  // The scene is readable as it is: the files are refused as outputs, not missing.
  EXPECT_EQ(run_cli("render " + f.gltf + " --method eyelight --width 8 --height 8 --out " + dir + "/o.exr").status, 0);
}

// Defect 6: the checkpoints OUT.iterNNNN.exr were never checked:
// `--reference r.iter0001.exr` replaced the reference.
TEST(OutputChecks, TheCheckpointsOfReferenceAreOutputs) {
  const std::string dir = scratch_dir("checks-checkpoints");
  const std::string scene = source_path("scenes/cornell.gltf");
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 1 --width 16 --height 16 --quiet --out " + dir + "/r.iter0001.exr")
                .status,
            0);
  const std::string reference = read_file_bytes(dir + "/r.iter0001.exr");
  const std::string ups = "render " + scene + " --method ups" + kSppm16;
  expect_refused(ups + " --iterations 2 --reference " + dir + "/r.iter0001.exr --out " + dir + "/r.exr", "checkpoint");
  EXPECT_TRUE(read_file_bytes(dir + "/r.iter0001.exr") == reference);
  expect_refused(ups + " --iterations 2 --reference " + dir + "/r.iter0001.exr --out " + dir + "/o.exr --stats " + dir +
                     "/o.iter0002.exr",
                 "checkpoint");
  // Under a time budget the iterations have no bound, nor have the checkpoints.
  expect_refused(ups + " --iterations 0 --seconds 1 --reference " + dir + "/r.iter0001.exr --out " + dir +
                     "/o.exr --stats " + dir + "/o.iter1024.exr",
                 "checkpoint");
  EXPECT_FALSE(fs::exists(dir + "/r.exr"));
  EXPECT_FALSE(fs::exists(dir + "/o.exr"));
  // Iteration 4 is never reached in 3: that name is free.
  const CliResult free = run_cli(ups + " --iterations 3 --reference " + dir + "/r.iter0001.exr --out " + dir +
                                 "/o.exr --stats " + dir + "/o.iter0004.exr");
  EXPECT_EQ(free.status, 0) << free.output;
  EXPECT_TRUE(fs::exists(dir + "/o.iter0002.exr"));
}

// Defect 7: a checkpoint that cannot be written was found at its
// iteration, and the render was lost; it is found before the work.
TEST(OutputChecks, ACheckpointThatCannotBeWrittenIsFoundBeforeTheWork) {
  const std::string dir = scratch_dir("checks-checkpoint-place");
  const std::string scene = source_path("scenes/cornell.gltf");
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 1 --width 16 --height 16 --quiet --out " + dir + "/ref.exr").status,
            0);
  fs::create_directories(dir + "/o.iter0002.exr");
  expect_refused("render " + scene + " --method ups --iterations 4" + kSppm16 + " --reference " + dir + "/ref.exr --out " +
                     dir + "/o.exr",
                 "o.iter0002.exr: a checkpoint of --reference exists and is not a regular file");
  EXPECT_FALSE(fs::exists(dir + "/o.exr"));
}

// Defect 8: `--out d/radius.exr --dump d` replaced the image with the
// radius map. The dump's file names are known before the work.
TEST(OutputChecks, TheFilesOfDumpAreOutputs) {
  const std::string dir = scratch_dir("checks-dump-files");
  const std::string scene = source_path("scenes/cornell.gltf");
  const std::string ups = "render " + scene + " --method ups --iterations 2" + kSppm16;
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 1 --width 16 --height 16 --quiet --out " + dir + "/d/flux.exr")
                .status,
            0);
  const std::string flux = read_file_bytes(dir + "/d/flux.exr");
  expect_refused(ups + " --out " + dir + "/d/radius.exr --dump " + dir + "/d", "a file of --dump");
  expect_refused(ups + " --out " + dir + "/o.exr --stats " + dir + "/d/hit_points.csv --dump " + dir + "/d",
                 "a file of --dump");
  expect_refused(ups + " --out " + dir + "/o.exr --reference " + dir + "/d/flux.exr --dump " + dir + "/d",
                 "a file of --dump");
  expect_refused("render " + scene + " --method rapt --iterations 1" + kSppm16 + " --out " + dir + "/o.exr --stats " + dir +
                     "/d/flux_chain.exr --dump " + dir + "/d",
                 "a file of --dump");
  expect_refused("render " + scene + " --method ours --iterations 1 --preprocess-passes 1" + kSppm16 + " --out " + dir +
                     "/o.exr --stats " + dir + "/d/scalar.png --dump " + dir + "/d",
                 "a file of --dump");
  // --dump-every K: DIR/iter-NNNN/ for every K-th iteration, whatever the bound.
  expect_refused(ups + " --out " + dir + "/o.exr --stats " + dir + "/d/iter-0002/radius.exr --dump " + dir +
                     "/d --dump-every 2",
                 "a file of --dump-every");
  expect_refused("render " + scene + " --method ups --iterations 0 --seconds 1" + kSppm16 + " --out " + dir +
                     "/o.exr --stats " + dir + "/d/iter-12345/flux.exr --dump " + dir + "/d --dump-every 5",
                 "a file of --dump-every");
  fs::create_directories(dir + "/d/photon_count.exr");  // a dump's file cannot replace a directory
  expect_refused(ups + " --out " + dir + "/o.exr --dump " + dir + "/d",
                 "d/photon_count.exr: a file of --dump exists and is not a regular file");
  fs::remove(dir + "/d/photon_count.exr");
  write_file_bytes(dir + "/d/iter-0002", "a regular file where the dump of iteration 2 goes");
  expect_refused(ups + " --out " + dir + "/o.exr --dump " + dir + "/d --dump-every 1", "iter-0002");
  EXPECT_TRUE(read_file_bytes(dir + "/d/flux.exr") == flux);
  EXPECT_FALSE(fs::exists(dir + "/o.exr"));
  EXPECT_FALSE(fs::exists(dir + "/d/radius.exr"));
  // What the run does not write is free: ups writes no maps, and
  // --dump-every 2 no iteration 1 or 3.
  fs::remove(dir + "/d/iter-0002");
  const CliResult free = run_cli(ups + " --out " + dir + "/o.exr --stats " + dir + "/d/scalar.png --dump " + dir +
                                 "/d --dump-every 2");
  EXPECT_EQ(free.status, 0) << free.output;
  const CliResult odd = run_cli(ups + " --out " + dir + "/o.exr --stats " + dir + "/d/iter-0001/radius.exr --dump " + dir +
                                "/d --dump-every 2");
  EXPECT_EQ(odd.status, 0) << odd.output;
}

// The names the checks reserve are the files a dump holds, for each method
// (sppm/sppm_dump.h), at its end and in each --dump-every directory.
TEST(OutputChecks, TheDumpNamesAreTheFilesADumpHolds) {
  const std::string dir = scratch_dir("checks-dump-names");
  const std::string scene = source_path("scenes/cornell.gltf");
  for (const std::string method : {"ups", "rapt", "ours"}) {
    SCOPED_TRACE(method);
    const std::string dump = dir + "/" + method;
    const CliResult r = run_cli("render " + scene + " --method " + method + " --iterations 2" +
                                (method == "ours" ? " --preprocess-passes 1" : "") + kSppm16 + " --out " + dir +
                                "/o.exr --dump " + dump + " --dump-every 2");
    ASSERT_EQ(r.status, 0) << r.output;
    std::vector<std::string> expected = sppm_dump_names(method != "ups", method == "ours");
    std::sort(expected.begin(), expected.end());
    for (const std::string& where : {dump, dump + "/iter-0002"}) {
      std::vector<std::string> held;
      for (const auto& e : fs::directory_iterator(where))
        if (e.is_regular_file()) held.push_back(e.path().filename().string());
      std::sort(held.begin(), held.end());
      EXPECT_EQ(held, expected) << where;
    }
  }
}

// Defect 12: a run refused with exit 2 had already made its output and
// dump directories. Nothing is made before every check has passed, nor
// before the render's own exit-2 checks (R_0 against --visibility-radius,
// after the first eye pass).
TEST(OutputChecks, ARefusedRunCreatesNothing) {
  const std::string dir = scratch_dir("checks-create-nothing");
  const std::string scene = source_path("scenes/cornell.gltf");
  write_file_bytes(dir + "/plain", "a regular file");
  ASSERT_EQ(run_cli("render " + scene + " --method pt --spp 1 --width 16 --height 16 --quiet --out " + dir + "/ref.exr").status,
            0);
  expect_refused("render " + scene + " --method ups --iterations 1" + kSppm16 + " --out " + dir + "/new1/o.exr --dump " +
                     dir + "/new2 --stats " + dir + "/plain/s.json",
                 "cannot create directory");
  expect_refused("render " + dir + "/absent.gltf --method ups --iterations 1" + kSppm16 + " --out " + dir +
                     "/new1/o.exr --dump " + dir + "/new2",
                 "absent.gltf");
  expect_refused("render " + scene + " --method ups --iterations 1 --visibility-radius 1e-30" + kSppm16 + " --reference " +
                     dir + "/ref.exr --out " + dir + "/new1/o.exr --dump " + dir + "/new2",
                 "--visibility-radius");
  for (const char* made : {"/new1", "/new2"}) EXPECT_FALSE(fs::exists(dir + made)) << made;
}

// Defect 13: a write-protected output was replaced by a 0644 file. The
// policy: it is refused (exit 2) and left as it is; a writable output
// that is replaced keeps its mode.
TEST(OutputChecks, AWriteProtectedOutputIsRefusedAndAReplacedOneKeepsItsMode) {
  const std::string dir = scratch_dir("checks-write-protected");
  const std::string scene = source_path("scenes/cornell.gltf");
  const std::string eyelight = "render " + scene + " --method eyelight --width 8 --height 8 --out ";
  ASSERT_EQ(run_cli(eyelight + dir + "/o.exr").status, 0);
  const std::string before = read_file_bytes(dir + "/o.exr");
  fs::permissions(dir + "/o.exr", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  expect_refused(eyelight + dir + "/o.exr", "write-protected");
  EXPECT_TRUE(read_file_bytes(dir + "/o.exr") == before);
  EXPECT_EQ(file_mode(dir + "/o.exr"), 0444u);
  write_file_bytes(dir + "/s.json", "protected statistics");
  fs::permissions(dir + "/s.json", fs::perms::owner_read);
  expect_refused(eyelight + dir + "/p.exr --stats " + dir + "/s.json", "write-protected");
  EXPECT_EQ(read_file_bytes(dir + "/s.json"), "protected statistics");
  EXPECT_FALSE(fs::exists(dir + "/p.exr"));

  ASSERT_EQ(run_cli(eyelight + dir + "/q.exr").status, 0);
  fs::permissions(dir + "/q.exr", fs::perms::owner_read | fs::perms::owner_write);
  ASSERT_EQ(run_cli(eyelight + dir + "/q.exr").status, 0);
  EXPECT_EQ(file_mode(dir + "/q.exr"), 0600u);
}

}  // namespace
}  // namespace ps
