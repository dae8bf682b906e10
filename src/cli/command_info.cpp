// photonshoot info SCENE.gltf: what the reader made of a scene.
#include <cstdio>

#include "cli/commands.h"
#include "scene/gltf_reader.h"
#include "scene/scene_summary.h"

namespace ps {

int run_info(const Args& args) {
  Scene scene = read_gltf(args.positional[0], uint64_t(args.integer(option::max_triangles)));
  std::fputs(describe_scene(scene).c_str(), stdout);
  return 0;
}

}  // namespace ps
