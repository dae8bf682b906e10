// Stochastic progressive photon mapping (Section 3), one iteration at a
// time, as the paper's phases (pbrt's shape):
//   1. eye pass: hit points, emission seen directly      (sppm/eye_pass)
//   2. kd-tree over the hit points with their radii      (hitpoints/hit_point_kdtree)
//   3. photon pass: trace paths, record their photons    (sppm/photon_path, photon_gather)
//   4. statistics update, Eq. (1), (2) or (13), (4)      (paper/sppm_equations)
// Phase 3 shoots photons one of three ways (--method): uniform (UPS,
// F = 1, sppm/uniform_photon_pass.h), RAPT, or the paper's method
// (sppm/metropolis_shooter.h). The paper's method first runs UPS passes,
// builds its maps from them (maps/importance_maps.h) and pools those passes
// into the image: each kind of pass keeps its own flux sum tau in the
// pixel's statistics, both shrunk by Eq. (4), combined over the total
// N_paths at display time (paper/sppm_equations.h, pooled_flux).
#pragma once

#include <cstdint>
#include <vector>

#include <memory>

#include "hitpoints/hit_point_kdtree.h"
#include "image/image.h"
#include "maps/importance_maps.h"
#include "paper/sppm_equations.h"
#include "render/render_context.h"
#include "sppm/eye_pass.h"
#include "sppm/photon_gather.h"
#include "sppm/metropolis_shooter.h"
#include "sppm/uniform_photon_pass.h"
#include "util/deadline.h"
#include "util/option_table.h"

namespace ps {

class JsonObject;

// Defaults: the option table's (util/option_table.h).
struct SppmSettings {
  int64_t photons_per_pass = option_default<int64_t>(option::photons);
  double alpha = option_default<double>(option::alpha);  // paper, Section 5
  // Surface hits per photon path, specular bounces per eye path.
  int max_depth = option_default<int>(option::max_depth);
  uint64_t seed = option_default<uint64_t>(option::seed);
  double initial_radius = option_default<double>(option::radius);  // R_0; 0: four pixel footprints (notes/equations.md)
  RadiusRule radius_rule = option_default<RadiusRule>(option::radius_rule);  // Eq. (13), as the paper renders
  PhotonShooting shooting = PhotonShooting::ups;
  MetropolisSettings metropolis;  // rapt and ours
  // ours: UPS passes before the maps (paper: 10).
  int preprocess_passes = option_default<int>(option::preprocess_passes);
  // r_vis; 0: R_0 ("a 4-pixel width", Section 4.3).
  double visibility_radius = option_default<double>(option::visibility_radius);
  ImportanceMapSettings maps;     // ours
};

// Wall-clock seconds per phase, summed over iterations.
struct SppmTimings {
  double eye = 0, tree = 0, photon = 0, update = 0, maps = 0;
  double chain_photon = 0;  // the part of photon spent in chain passes (make bench; not in --stats)
};

// The run's counters, one struct per stage, each beside its stage's code.
struct SppmStats {
  EyePassCounters eye;                        // sppm/eye_pass.h
  UniformPassCounters uniform;                // sppm/uniform_photon_pass.h
  std::vector<ChainPassRecord> chain_passes;  // sppm/metropolis_shooter.h, one per chain pass
  SppmTimings timings;
};

// Recorded paths with a photon counted at some hit point within its
// current radius, over both kinds of pass.
uint64_t visible_paths(const SppmStats& stats);

// The first stage that made one of a pixel's numbers inf or NaN (its
// directly seen emission, this pass's phi, N and R, the two tau sums), or
// nullptr when all are finite. SppmRenderer ends the run with it (exit 1).
const char* non_finite_stage(const Rgb& emission, const Rgb& phi, const SppmPixelStats& s);

class SppmRenderer {
 public:
  SppmRenderer(const RenderContext& ctx, const SppmSettings& settings);

  // One whole iteration, phases 1-4; the first also fixes R_0. A photon
  // pass still running when the deadline passes ends early, and N_paths
  // counts only the paths it traced (README, "Time budget").
  void run_iteration(const Deadline& deadline = Deadline());

  // The current estimate: emission seen directly (averaged over iterations)
  // plus pooled_flux / (pi R^2 N_paths) per pixel.
  Image image() const;

  int64_t iterations() const { return iteration_; }
  int width() const { return ctx_.width; }
  int height() const { return ctx_.height; }
  // N_paths: every recorded photon path, those that hit nothing included.
  uint64_t photon_paths() const { return N_paths_; }
  double initial_radius() const { return R0_; }
  const SppmStats& stats() const { return stats_; }
  const std::vector<SppmPixelStats>& pixel_stats() const { return pixels_; }
  // Whether the run has chain passes (rapt, ours), and what their flux sum
  // tau_chain is multiplied by at display time (pooled_flux): f for ours,
  // RAPT's running share or 1 with its per-pass share; 0 until known.
  bool has_chain() const { return shooter_ != nullptr; }
  double chain_image_scale() const { return shooter_ ? shooter_->image_scale() : 0.0; }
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
  void build_tree(bool radii_by_hit_point);
  void build_maps();
  // flux_scale multiplies the pass's phi before Eq. (4) (RAPT's per-pass
  // share, ChainPassRecord::flux_scale; 1 otherwise).
  void update_statistics(FluxSum sum, double flux_scale);
  void check_finite(size_t pixel, const Rgb& phi) const;

  const RenderContext& ctx_;
  SppmSettings settings_;
  int64_t iteration_ = 0;  // i, 1-based once the first iteration runs
  uint64_t N_paths_ = 0;
  double R0_ = 0, R_floor_ = 0;
  Real r_vis_ = 0;
  std::vector<SppmPixelStats> pixels_;
  std::vector<double> photons_per_pixel_;
  std::unique_ptr<MetropolisShooter> shooter_;
  std::unique_ptr<ImportanceMaps> maps_;
  std::vector<std::string> warnings_;
  std::vector<Rgb> emission_sum_;
  EyePass eye_;
  HitPointKdTree tree_;
  std::vector<Real> gather_radii_;  // R_i of each hit point as the tree has it (Real); ours' chain passes only
  PhotonSums sums_;
  SppmStats stats_;
};

// The run's counters for --stats (notes/formats.md): iterations,
// initial_radius, visibility_radius, photon_paths, visible_paths,
// visible_share, then each stage's (add_counters of EyePassCounters,
// UniformPassCounters and the chain passes).
void add_counters(const SppmRenderer& renderer, JsonObject* out);
// eye_pass_seconds, kdtree_seconds, photon_pass_seconds,
// statistics_seconds, map_seconds.
void add_timings(const SppmTimings& timings, JsonObject* out);

}  // namespace ps
