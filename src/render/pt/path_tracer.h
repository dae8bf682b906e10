// Unidirectional path tracing with next-event estimation on the emitters
// and multiple importance sampling (power heuristic) between light and BSDF
// sampling; Russian roulette; perfect mirror and smooth dielectric handled
// by sampling. It is the independent reference for every photon-mapping
// check (`--method pt`).
#pragma once

#include <cstdint>

#include "image/image.h"
#include "math/rng.h"
#include "render/render_context.h"
#include "util/option_table.h"

namespace ps {

// Defaults of the command line's options: the option table's (util/option_table.h).
struct PathTracerSettings {
  int spp = option_default<int>(option::spp);
  int max_depth = option_default<int>(option::max_depth);  // scattering events per path at most
  int roulette_start = 3;      // bounces before Russian roulette starts
  uint64_t seed = option_default<uint64_t>(option::seed);
  bool quiet = false;
};

struct PathTracerStats {
  uint64_t camera_rays = 0;
  uint64_t extension_rays = 0;
  uint64_t shadow_rays = 0;
  double seconds = 0;
};

// Radiance per pixel, the average of spp jittered paths (box filter), and
// with spp >= 2 the standard error of each pixel's mean in Image::sigma,
// from min(spp, 16) batches of its paths (render/pt/batch_standard_error.h),
// the batch count in the metadata as "sigma_batches".
Image render_path_traced(const RenderContext& ctx, const PathTracerSettings& settings, PathTracerStats* stats);

// One path's radiance estimate for the camera ray `ray`: exposed for tests.
Rgb path_radiance(const RenderContext& ctx, Ray ray, const PathTracerSettings& settings, Rng& rng,
                  PathTracerStats* stats);

}  // namespace ps
