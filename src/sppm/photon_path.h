// A photon path as a deterministic function of a fixed-length vector of
// uniform numbers u in [0,1)^D (the primary sample space of Section 4.1,
// laid out as in notes/equations.md):
//   u[0]        the emitter, chosen by power
//   u[1] u[2]   the point on it, uniform by area
//   u[3] u[4]   the cosine-weighted direction (u[3] also picks the side of
//               a double-sided emitter)
//   then 4 per bounce k: u[5+4k] lobe choice, u[6+4k] u[7+4k] direction,
//               u[8+4k] Russian roulette
// D = 5 + 4 * max_depth. Every slot keeps its meaning whether or not it is
// used, so a mutation of u (Section 4) changes the path smoothly.
//
// Deposit rule: a photon is stored at EVERY diffuse surface it reaches, the
// first hit included (direct light is carried by photons, so the eye pass
// adds only emission). The visibility U(p) (sppm/path_targets.h) uses the
// same deposits.
//
// Shading normals (notes/equations.md, "Shading normals: the adjoint
// correction"): at every scattering the flux is multiplied by Veach's
// adjoint correction |w_o . n_s| |w_i . n_g| / (|w_o . n_g| |w_i . n_s|);
// RenderContext::photon_adjoint_correction = false (tests only) scatters
// the photon as an eye path instead, without it.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "math/rgb.h"
#include "render/render_context.h"

namespace ps {

struct PhotonDeposit {
  Vec3 p;        // x_p, where the photon landed
  Vec3 wi;       // w_p, unit direction back towards where it came from
  Rgb flux;      // phi_p(x_p, w_p), before the path weight 1/F(P)
  // max(0, w_p . n_s) / (w_p . n_g) at x_p, the normals turned to w_p's side
  // (render/shading_correction.h): photons come per geometric area, the BSDF
  // weighs light by the shading cosine. 1 on a flat triangle.
  double shading = 1.0;
  int32_t triangle = -1;  // the triangle it landed on (notes/formats.md, "Rays and hits")
  int32_t bounce = 0;     // the surface hit it is, 0 the first after the emitter (k of the loop)
};

struct PhotonPath {
  std::vector<PhotonDeposit> deposits;
  int segments = 0;  // rays traced for this path
};

inline int photon_path_dimension(int max_depth) { return 5 + 4 * max_depth; }

// How many leading numbers of u the trace of `path` may have read: the
// emission's five, then the four of each bounce that scattered, i.e. of
// every traced segment but one that max_depth ended. It depends on u only
// through those numbers, so changing u beyond them changes neither the path
// nor this count (the Markov chain's prefix, metropolis/replica_exchange_chain.h).
inline int photon_path_numbers_read(const PhotonPath& path, int max_depth) {
  if (max_depth < 1) return 0;
  return 5 + 4 * std::min(path.segments, max_depth - 1);
}

// Where a trace reads its numbers: block(first, count) gives u[first ..
// first + count - 1]. A trace asks for the emission's [0, 5) first, then
// [5 + 4k, 9 + 4k) once bounce k is to scatter, each block once and in
// this order, and reads nothing else; so a source may make the numbers
// only when asked (the Markov chain's candidates, metropolis/
// candidate_numbers.h), and the numbers never asked for are never read.
class PrimarySampleSource {
 public:
  virtual const Real* block(int first, int count) = 0;

 protected:
  ~PrimarySampleSource() = default;
};

// Traces the path of the numbers `u` gives into *path (cleared first).
// max_depth bounds the surface hits.
void trace_photon_path(const RenderContext& ctx, PrimarySampleSource& u, int max_depth, PhotonPath* path);

// The same with all photon_path_dimension(max_depth) numbers in an array.
void trace_photon_path(const RenderContext& ctx, const Real* u, int max_depth, PhotonPath* path);

// The branches a photon path's events take, counted by the counting trace
// below (trace-photons --stats; notes/formats.md, "Photon path branches",
// says what each one is). Every path ends in exactly one of escaped,
// depth_reached, diffuse_below_shading_horizon, scatter_failed and
// roulette_ended.
enum class PhotonBranch : int {
  emitted_front, emitted_back,
  escaped,
  deposited_front, deposited_back, deposited_on_emitter,
  deposited_shading_one, deposited_shading_between, deposited_shading_zero,
  depth_reached,
  diffuse_front, diffuse_back, diffuse_flat, diffuse_smooth, diffuse_below_shading_horizon,
  mirror_front, mirror_back, mirror_flat, mirror_about_ns, mirror_below_shading_horizon, mirror_redone_about_ng,
  glass_entering, glass_leaving, glass_reflected, glass_refracted, glass_total_internal_reflection,
  glass_flat, glass_about_ns, glass_below_shading_horizon, glass_redone_about_ng,
  scatter_failed,
  roulette_survived, roulette_ended, roulette_q_one, roulette_ended_q_zero, roulette_ended_u_equal_q,
  count
};
inline constexpr size_t kPhotonBranches = size_t(PhotonBranch::count);
// The names --stats writes, in the enum's order.
inline constexpr std::array<const char*, kPhotonBranches> kPhotonBranchNames = {
    "emitted_front", "emitted_back",
    "escaped",
    "deposited_front", "deposited_back", "deposited_on_emitter",
    "deposited_shading_one", "deposited_shading_between", "deposited_shading_zero",
    "depth_reached",
    "diffuse_front", "diffuse_back", "diffuse_flat", "diffuse_smooth", "diffuse_below_shading_horizon",
    "mirror_front", "mirror_back", "mirror_flat", "mirror_about_ns", "mirror_below_shading_horizon",
    "mirror_redone_about_ng",
    "glass_entering", "glass_leaving", "glass_reflected", "glass_refracted", "glass_total_internal_reflection",
    "glass_flat", "glass_about_ns", "glass_below_shading_horizon", "glass_redone_about_ng",
    "scatter_failed",
    "roulette_survived", "roulette_ended", "roulette_q_one", "roulette_ended_q_zero", "roulette_ended_u_equal_q"};

struct PhotonPathCounters {
  uint64_t paths = 0;
  std::array<uint64_t, kPhotonBranches> branch{};
  uint64_t operator[](PhotonBranch b) const { return branch[size_t(b)]; }
  void add(PhotonBranch b) { ++branch[size_t(b)]; }
};

// The same trace, the same path bit for bit, with every event's branch
// added to *counters. The renderer never calls it: its traces above are
// compiled without the counting (one body, sppm/photon_path.cpp).
void trace_photon_path(const RenderContext& ctx, const Real* u, int max_depth, PhotonPath* path,
                       PhotonPathCounters* counters);

}  // namespace ps
