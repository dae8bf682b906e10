// Stochastic progressive photon mapping (Section 3), one iteration at a
// time, as the paper's phases (pbrt's shape, style.md):
//   1. eye pass: hit points, emission seen directly      (sppm/eye_pass)
//   2. kd-tree over the hit points with their radii      (sppm/hit_point_kdtree)
//   3. photon pass: trace paths, record their photons    (sppm/photon_path, photon_gather)
//   4. statistics update, Eq. (1), (2) or (13), (4)      (paper/sppm_equations)
// Photon shooting here is uniform (UPS, F = 1); the Metropolis methods
// replace phase 3's path source and weights.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"
#include "paper/sppm_equations.h"
#include "render/render_context.h"
#include "sppm/eye_pass.h"
#include "sppm/hit_point_kdtree.h"
#include "sppm/photon_gather.h"
#include "sppm/photon_path.h"

namespace ps {

struct SppmSettings {
  int64_t photons_per_pass = 50000;
  double alpha = 0.7;            // paper, Section 5
  int max_depth = 16;            // surface hits per photon path, specular bounces per eye path
  uint64_t seed = 1;
  double initial_radius = 0;     // R_0; 0: four pixel footprints (equations.md)
  RadiusRule radius_rule = RadiusRule::kz;  // Eq. (13), as the paper renders
};

// Counters of the whole run so far (doubles for sums, integers for counts).
struct SppmStats {
  int64_t iterations = 0;
  uint64_t photon_paths = 0;      // N_paths: every emitted path, those that hit nothing included
  uint64_t visible_paths = 0;     // paths with a photon counted at some hit point
  uint64_t photons_deposited = 0; // deposits on diffuse surfaces
  uint64_t photons_counted = 0;   // (deposit, hit point) pairs within the radius
  uint64_t eye_rays = 0, photon_rays = 0;
  uint64_t hit_points = 0;        // summed over iterations
  double eye_seconds = 0, tree_seconds = 0, photon_seconds = 0, update_seconds = 0;
  double visible_share() const { return photon_paths ? double(visible_paths) / double(photon_paths) : 0.0; }
};

class SppmRenderer {
 public:
  SppmRenderer(const RenderContext& ctx, const SppmSettings& settings);

  // One whole iteration, phases 1-4; the first also fixes R_0.
  void run_iteration();

  // The current estimate: emission seen directly (averaged over iterations)
  // plus tau / (pi R^2 N_paths) per pixel.
  Image image() const;

  double initial_radius() const { return R0_; }
  const SppmStats& stats() const { return stats_; }
  const std::vector<SppmPixelStats>& pixel_stats() const { return pixels_; }
  const EyePass& last_eye_pass() const { return eye_; }

 private:
  void fix_initial_radius();
  void build_tree();
  void uniform_photon_pass();
  void update_statistics();

  const RenderContext& ctx_;
  SppmSettings settings_;
  double R0_ = 0, R_floor_ = 0;
  std::vector<SppmPixelStats> pixels_;
  std::vector<Rgb> emission_sum_;
  EyePass eye_;
  HitPointKdTree tree_;
  PhotonSums sums_;
  PhotonPath path_;
  std::vector<Real> u_;
  SppmStats stats_;
};

}  // namespace ps
