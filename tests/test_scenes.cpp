// The committed scenes are what their generator writes, and each reads as
// a renderable scene of a few hundred triangles at most.
#include <gtest/gtest.h>

#include "cli_runner.h"
#include "scene/emitters.h"
#include "scene/gltf_reader.h"

namespace ps {
namespace {

using testing::read_file_bytes;
using testing::scratch_dir;
using testing::source_path;

TEST(Scenes, CommittedFilesAreTheGeneratorsOutput) {
  std::string dir = scratch_dir("scenes");
  std::string cmd = std::string(GENERATE_SCENES_BINARY) + " " + dir + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* name : {"door.gltf", "darkroom.gltf", "cornell.gltf"}) {
    std::string committed = read_file_bytes(source_path(std::string("scenes/") + name));
    ASSERT_FALSE(committed.empty()) << name;
    EXPECT_TRUE(committed == read_file_bytes(dir + "/" + name)) << name << " differs from the generator's output: run make scenes";
  }
}

TEST(Scenes, EachIsTinyRenderableAndWarningFree) {
  for (const char* name : {"door.gltf", "darkroom.gltf", "cornell.gltf"}) {
    Scene s = read_gltf(source_path(std::string("scenes/") + name));
    EXPECT_NO_THROW(check_renderable(s, 0)) << name;
    EXPECT_LE(s.triangles.size(), 400u) << name;
    EXPECT_TRUE(s.warnings.empty()) << name << ": " << (s.warnings.empty() ? "" : s.warnings[0]);
    EXPECT_FALSE(build_emitter_table(s).empty()) << name;
  }
  Scene cornell = read_gltf(source_path("scenes/cornell.gltf"));
  int glass = 0;
  for (uint32_t m : cornell.material_of) glass += cornell.materials[m].kind == MaterialKind::Glass;
  EXPECT_GT(glass, 0) << "the Cornell scene holds one glass object";
}

}  // namespace
}  // namespace ps
