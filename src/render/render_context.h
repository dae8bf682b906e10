// What every renderer reads: the scene, its BVH, its emitters and the camera.
#pragma once

#include "geometry/bvh.h"
#include "scene/camera.h"
#include "scene/emitters.h"
#include "scene/scene.h"

namespace ps {

struct RenderContext {
  const Scene& scene;
  const Bvh& bvh;
  const EmitterTable& emitters;
  const Camera& camera;
  int width;
  int height;
  // Test-only switch (tests/test_shading_normals.cpp): false scatters
  // photons as eye paths do, without Veach's adjoint correction
  // (sppm/photon_path.h), to show that the comparison with pt then fails.
  bool photon_adjoint_correction = true;
};

// The random-number stream of one pixel: independent of the order pixels
// are visited in, so a render is a pure function of (seed, pixel).
inline uint64_t pixel_stream(int x, int y, int width) { return uint64_t(y) * uint64_t(width) + uint64_t(x); }

}  // namespace ps
