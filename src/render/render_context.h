// What every renderer reads: the scene, its BVH, its emitters and the camera.
#pragma once

#include "geometry/bvh.h"
#include "scene/camera.h"
#include "scene/emitters.h"
#include "scene/scene.h"
#include "util/tier.h"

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

  // The run's tier (util/tier.h: plain or fast twins, the same answers),
  // the one its BVH was built for, so that a run has one.
  Tier tier() const { return bvh.tier(); }
};

// The random-number stream of one pixel: independent of the order pixels
// are visited in, so a render is a pure function of (seed, pixel).
inline uint64_t pixel_stream(int x, int y, int width) { return uint64_t(y) * uint64_t(width) + uint64_t(x); }

}  // namespace ps
