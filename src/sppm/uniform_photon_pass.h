// SPPM phase 3 under uniform photon shooting (UPS, Section 3): every path
// slot traces a fresh uniform vector u (sppm/photon_path.h) and records it
// with weight 1/F = 1 (Eq. (3)). SPPM-UPS uses it in every iteration, the
// paper's method in its preprocessing passes; its counters live here.
#pragma once

#include <cstdint>
#include <vector>

#include "render/render_context.h"
#include "hitpoints/hit_point.h"
#include "hitpoints/hit_point_kdtree.h"
#include "math/rng.h"
#include "sppm/photon_gather.h"
#include "sppm/photon_path.h"
#include "util/deadline.h"

namespace ps {

class JsonObject;

// The UPS passes' counters over a run (--stats, notes/formats.md).
struct UniformPassCounters {
  uint64_t paths = 0;             // recorded paths, those that hit nothing included
  uint64_t visible = 0;           // of those, counted at some hit point within its current radius
  // Every kVisibilitySampleStride-th path of a pass is also judged under
  // r_vis (Table 1's second definition), so the statistic costs UPS next
  // to nothing.
  uint64_t sampled = 0, sampled_visible_rvis = 0;
  uint64_t photons_deposited = 0;  // deposits on diffuse surfaces
  uint64_t photons_counted = 0;    // (deposit, hit point) pairs within the radius
  uint64_t rays = 0;
};
constexpr int64_t kVisibilitySampleStride = 16;

// Adds uniform_pass_paths, uniform_pass_visible_share,
// uniform_pass_visible_share_rvis, photons_deposited, photons_counted and
// photon_rays.
void add_counters(const UniformPassCounters& counters, JsonObject* out);

// The random numbers of UPS pass `iteration` (1-based, the SPPM iteration
// it belongs to), one source for the pass and for `trace-photons
// --write-u` (notes/formats.md, "Photon paths"): one PCG32 generator seeded
// with mix_seed(seed ^ kPhotonStreamTag, iteration), stream 0; path k takes
// the next photon_path_dimension(max_depth) numbers of Rng::uniform, u[0]
// first.
constexpr uint64_t kPhotonStreamTag = 0x70686f746f6e73ULL;  // "photons": apart from the eye pass's stream
Rng uniform_pass_rng(uint64_t seed, int64_t iteration);
void draw_uniform_path(Rng* rng, std::vector<Real>* u);  // fills all of *u

// One UPS pass of `photons` paths against this iteration's hit points and
// their kd-tree (built with the current radii), into *sums. Deterministic
// in (seed, iteration). r_vis is read by the counters only. Once the
// deadline has passed (util/deadline.h) the pass ends early; it returns the
// paths it traced, the N of Eq. (3) for this pass (each path is a fresh
// uniform sample, so the estimate stays unbiased). Test hook: when `traced`
// is given, every traced path is appended to it in order, the deposits the
// pass recorded (tests/test_trace_photons.cpp).
int64_t uniform_photon_pass(const RenderContext& ctx, uint64_t seed, int64_t iteration, int64_t photons, int max_depth,
                            const std::vector<HitPoint>& hit_points, const HitPointKdTree& tree, Real r_vis,
                            PhotonSums* sums, UniformPassCounters* counters, const Deadline& deadline = Deadline(),
                            std::vector<PhotonPath>* traced = nullptr);

}  // namespace ps
