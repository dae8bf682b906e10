// Stochastic progressive photon mapping (Section 3), one iteration at a
// time, as the paper's phases (pbrt's shape, style.md):
//   1. eye pass: hit points, emission seen directly      (sppm/eye_pass)
//   2. kd-tree over the hit points with their radii      (sppm/hit_point_kdtree)
//   3. photon pass: trace paths, record their photons    (sppm/photon_path, photon_gather)
//   4. statistics update, Eq. (1), (2) or (13), (4)      (paper/sppm_equations)
// Phase 3 shoots photons one of three ways (--method): uniform (UPS,
// F = 1), RAPT, or the paper's method (sppm/metropolis_shooter.h). The
// paper's method first runs UPS passes, builds its maps from them
// (maps/importance_maps.h) and pools those passes into the image:
// each kind of pass keeps its own flux sum tau, both shrunk by Eq. (4),
// combined over the total N_paths at display time (equations.md).
#pragma once

#include <cstdint>
#include <vector>

#include <memory>

#include "image/image.h"
#include "maps/importance_maps.h"
#include "paper/sppm_equations.h"
#include "render/render_context.h"
#include "sppm/eye_pass.h"
#include "sppm/hit_point_kdtree.h"
#include "sppm/photon_gather.h"
#include "sppm/metropolis_shooter.h"
#include "sppm/photon_path.h"
#include "util/option_table.h"

namespace ps {

// Defaults: the option table's (util/option_table.h).
struct SppmSettings {
  int64_t photons_per_pass = option_default<int64_t>(option::photons);
  double alpha = option_default<double>(option::alpha);  // paper, Section 5
  // Surface hits per photon path, specular bounces per eye path.
  int max_depth = option_default<int>(option::max_depth);
  uint64_t seed = option_default<uint64_t>(option::seed);
  double initial_radius = option_default<double>(option::radius);  // R_0; 0: four pixel footprints (equations.md)
  RadiusRule radius_rule = option_default<RadiusRule>(option::radius_rule);  // Eq. (13), as the paper renders
  PhotonShooting shooting = PhotonShooting::ups;
  MetropolisSettings metropolis;  // rapt and ours
  // ours: UPS passes before the maps (paper: 10).
  int preprocess_passes = option_default<int>(option::preprocess_passes);
  // r_vis; 0: R_0 ("a 4-pixel width", Section 4.3).
  double visibility_radius = option_default<double>(option::visibility_radius);
  ImportanceMapSettings maps;     // ours
};

// Counters of the whole run so far (doubles for sums, integers for counts).
struct SppmStats {
  int64_t iterations = 0;
  uint64_t photon_paths = 0;      // N_paths: every recorded path, those that hit nothing included
  uint64_t visible_paths = 0;     // recorded paths with a photon counted at some hit point (current radii)
  uint64_t uniform_pass_paths = 0, uniform_pass_visible = 0;  // the same, over UPS passes only
  // UPS paths visible under r_vis (Table 1's second definition), measured
  // on every 16th path so the statistic costs UPS next to nothing.
  uint64_t uniform_sampled = 0, uniform_sampled_visible_rvis = 0;
  uint64_t chain_paths = 0, chain_visible = 0;                // the same, over chain passes only
  uint64_t chain_candidates = 0, chain_candidates_visible = 0;  // traced candidates; visible under r_vis
  double map_seconds = 0;         // building the paper's maps
  double chain_photon_seconds = 0;  // the part of photon_seconds spent in chain passes
  uint64_t photons_deposited = 0; // deposits on diffuse surfaces
  uint64_t photons_counted = 0;   // (deposit, hit point) pairs within the radius
  uint64_t eye_rays = 0, photon_rays = 0;
  uint64_t hit_points = 0;        // summed over iterations
  double eye_seconds = 0, tree_seconds = 0, photon_seconds = 0, update_seconds = 0;
  double visible_share() const { return share(visible_paths, photon_paths); }
  static double share(uint64_t part, uint64_t all) { return all ? double(part) / double(all) : 0.0; }
  std::vector<ChainPassRecord> chain_passes;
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
  double visibility_radius() const { return r_vis_; }
  // The paper's maps, once built (ours, after the UPS passes); else null.
  const ImportanceMaps* maps() const { return maps_.get(); }
  // Photons counted per pixel over the whole run (the paper's Fig. 3 (c)).
  const std::vector<double>& photons_per_pixel() const { return photons_per_pixel_; }
  // Warnings for the user (e.g. a flat scale map), in the order they arose.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void fix_initial_radius();
  void build_tree();
  void uniform_photon_pass();
  void chain_photon_pass();
  void build_maps();
  void update_statistics(bool chain_pass);

  const RenderContext& ctx_;
  SppmSettings settings_;
  double R0_ = 0, R_floor_ = 0;
  Real r_vis_ = 0;
  std::vector<SppmPixelStats> pixels_;
  std::vector<Rgb> chain_tau_;  // tau of the chain passes, Eq. (4) with the same radii
  std::vector<Real> radii_;     // this iteration's gather radii, per hit point
  std::vector<double> photons_per_pixel_;
  std::unique_ptr<MetropolisShooter> shooter_;
  std::unique_ptr<ImportanceMaps> maps_;
  std::vector<std::string> warnings_;
  std::vector<Rgb> emission_sum_;
  EyePass eye_;
  HitPointKdTree tree_;
  PhotonSums sums_;
  PhotonPath path_;
  std::vector<Real> u_;
  SppmStats stats_;
};

}  // namespace ps
