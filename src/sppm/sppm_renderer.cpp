#include "sppm/sppm_renderer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "maps/scalar_importance_map.h"
#include "scene/emitter_gaps.h"
#include "util/error.h"
#include "util/json_writer.h"
#include "util/share.h"
#include "util/timer.h"

namespace ps {

SppmRenderer::SppmRenderer(const RenderContext& ctx, const SppmSettings& settings)
    : ctx_(ctx), settings_(settings) {
  const size_t pixels = size_t(ctx.width) * size_t(ctx.height);
  pixels_.assign(pixels, SppmPixelStats{});
  emission_sum_.assign(pixels, Rgb());
  photons_per_pixel_.assign(pixels, 0.0);
  if (settings.preprocess_passes < 0) throw std::invalid_argument("SPPM: preprocess passes must be >= 0");
  if (settings.shooting != PhotonShooting::ups)
    shooter_ = std::make_unique<MetropolisShooter>(ctx, settings.shooting, settings.metropolis, settings.max_depth,
                                                   settings.seed);
}

void SppmRenderer::run_iteration(const Deadline& deadline) {
  const int64_t i = ++iteration_;  // 1-based, as Eq. (13) counts
  SppmTimings& time = stats_.timings;

  // 1. Eye pass.
  Timer t;
  trace_eye_pass(ctx_, settings_.seed, i, settings_.max_depth, &eye_);
  for (size_t p = 0; p < emission_sum_.size(); ++p) emission_sum_[p] += eye_.emission[p];
  if (i == 1) fix_initial_radius();
  count_eye_pass(eye_, &stats_.eye);
  time.eye += t.seconds();

  // 2. Lookup structure over this iteration's hit points and radii R_i;
  //    ours' chain passes also take the radii by hit point (its grid's).
  const bool chain_pass = settings_.shooting == PhotonShooting::rapt ||
                          (settings_.shooting == PhotonShooting::ours && i > settings_.preprocess_passes);
  t.reset();
  build_tree(chain_pass && settings_.shooting == PhotonShooting::ours);
  time.tree += t.seconds();

  // 3. Photon pass: UPS, or (after the paper's UPS preprocessing and maps) the chain.
  if (chain_pass && settings_.shooting == PhotonShooting::ours && !maps_) build_maps();
  t.reset();
  if (chain_pass) {
    stats_.chain_passes.push_back(
        shooter_->run_pass(i, settings_.photons_per_pass, eye_.hit_points, gather_radii_, tree_, r_vis_, &sums_,
                           deadline));
    N_paths_ += stats_.chain_passes.back().steps;  // one recorded path per step run
    if (!shooter_->has_state())
      warnings_.push_back("iteration " + std::to_string(i) + ": no first state of the chain in " +
                          std::to_string(shooter_->counters().initialization_candidates) +
                          " uniform paths before the time budget or an interrupt ended the search: no chain path "
                          "was recorded");
  } else {
    N_paths_ += uint64_t(uniform_photon_pass(ctx_, settings_.seed, i, settings_.photons_per_pass, settings_.max_depth,
                                             eye_.hit_points, tree_, r_vis_, &sums_, &stats_.uniform, deadline));
  }
  time.photon += t.seconds();
  if (chain_pass) time.chain_photon += t.seconds();

  // 4. Per-pixel statistics.
  t.reset();
  if (chain_pass)
    update_statistics(FluxSum::chain, stats_.chain_passes.back().flux_scale);
  else
    update_statistics(FluxSum::uniform, 1.0);
  time.update += t.seconds();
}

void SppmRenderer::fix_initial_radius() {
  if (settings_.initial_radius > 0) {
    R0_ = settings_.initial_radius;
  } else {
    Vec3 lo(kInfinity, kInfinity, kInfinity), hi = -lo;
    for (const HitPoint& hp : eye_.hit_points) {
      lo = min(lo, hp.p);
      hi = max(hi, hp.p);
    }
    Vec3 extent = eye_.hit_points.empty() ? Vec3() : hi - lo;
    try {
      R0_ = ps::initial_radius(extent, int64_t(pixels_.size()));
    } catch (const InputError& e) {  // what the camera sees of the scene
      throw InputError(ctx_.scene.path + ": " + e.what());
    }
  }
  R_floor_ = radius_floor(R0_);
  for (SppmPixelStats& s : pixels_) s.R = R0_;
  const std::string gap = thin_gap_warning(ctx_.scene, nearest_emitter_gap(ctx_.scene, ctx_.emitters, ctx_.bvh), R0_);
  if (!gap.empty()) warnings_.push_back(gap);
  // r_vis = R_0 unless overridden; never below R_0, the largest radius any
  // hit point will have (both radius rules only shrink).
  r_vis_ = Real(settings_.visibility_radius > 0 ? settings_.visibility_radius : R0_);
  if (r_vis_ < Real(R0_)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "--visibility-radius %.9g is below the initial radius R_0 = %.9g m; Section 4.3 needs r_vis >= "
                  "every gather radius",
                  settings_.visibility_radius, R0_);
    throw InputError(text);
  }
}

void SppmRenderer::build_tree(bool radii_by_hit_point) {
  const std::vector<HitPoint>& hit_points = eye_.hit_points;
  auto radius = [&](size_t j) { return Real(pixels_[size_t(hit_points[j].pixel)].R); };
  tree_.build(hit_points.size(), [&](size_t j) { return hit_points[j].p; }, radius, ctx_.tier());
  // Kept apart from the tree's build: UPS never reads them.
  gather_radii_.clear();
  if (radii_by_hit_point)
    for (size_t j = 0; j < hit_points.size(); ++j) gather_radii_.push_back(radius(j));
  sums_.reset(hit_points.size());
}

// The paper's maps (Sections 3.1-3.3) from this iteration's hit points and
// the statistics of the UPS passes so far; M then comes from them.
void SppmRenderer::build_maps() {
  Timer t;
  maps_ = std::make_unique<ImportanceMaps>(
      build_importance_maps(eye_.hit_points, ctx_.width, ctx_.height, R0_, pixels_, settings_.maps));
  if (maps_->scale_was_flat)
    warnings_.push_back(settings_.preprocess_passes == 0
                            ? "--preprocess-passes 0: no UPS pass ran, so there is no photon density (rho_mid = 0): "
                              "scale map S = 1, M = V"
                            : "no photon reached a visible point in the UPS passes (rho_mid = 0): scale map S = 1, "
                              "M = V");
  shooter_->set_scalar_importance(floored_scalar_importance(maps_->scalar));
  stats_.timings.maps += t.seconds();
}

namespace {

// The guard's one test for the common case: an inf or NaN among the terms
// makes their sum inf or NaN, so a finite sum clears them all at once (a
// sum that overflows from finite terms falls through to the stage tests,
// which find nothing).
double sum_of_guarded(const Rgb& emission, const Rgb& phi, const SppmPixelStats& s) {
  const Rgb& tu = s.tau_uniform;
  const Rgb& tc = s.tau_chain;
  return ((emission.r + emission.g + emission.b) + (phi.r + phi.g + phi.b)) +
         ((s.R + s.N) + (tu.r + tu.g + tu.b)) + (tc.r + tc.g + tc.b);
}

}  // namespace

void SppmRenderer::update_statistics(FluxSum sum, double flux_scale) {
  auto phi_of = [&](size_t p) {
    int32_t j = eye_.hit_point_of_pixel[p];
    return j >= 0 ? sums_.phi[size_t(j)] * flux_scale : Rgb();
  };
  // The guard's sums of every pixel added up: a finite total clears the
  // whole iteration (a call per pixel cost more than the updates it
  // guarded: notes/speed.md, "UPS overhead"); else
  // the first pixel that fails its own test ends the run, as if tested
  // right after its update (no pixel's update reads another's numbers).
  double all = 0;
  for (size_t p = 0; p < pixels_.size(); ++p) {
    int32_t j = eye_.hit_point_of_pixel[p];
    double M = j >= 0 ? sums_.M[size_t(j)] : 0.0;
    Rgb phi = phi_of(p);
    photons_per_pixel_[p] += M;
    // Eq. (1), (13) or (2), (4).
    update_pixel_statistics(pixels_[p], M, phi, sum, settings_.radius_rule, iteration_, settings_.alpha, R_floor_);
    all += sum_of_guarded(emission_sum_[p], phi, pixels_[p]);
  }
  if (std::isfinite(all)) return;
  for (size_t p = 0; p < pixels_.size(); ++p) check_finite(p, phi_of(p));
}

// No render writes a non-finite pixel: the first stage that makes one ends
// the run (exit 1), naming the pixel and the stage.
const char* non_finite_stage(const Rgb& emission, const Rgb& phi, const SppmPixelStats& s) {
  // The sum first: one test clears a pixel whose numbers are all finite,
  // the common case (notes/speed.md, "UPS overhead").
  if (std::isfinite(sum_of_guarded(emission, phi, s))) return nullptr;
  const Rgb& tu = s.tau_uniform;
  const Rgb& tc = s.tau_chain;
  return !emission.is_finite()                                ? "the eye pass (emission seen directly)"
         : !phi.is_finite()                                   ? "the photon pass (phi, Eq. (3)/(5))"
         : !(std::isfinite(s.R) && std::isfinite(s.N))        ? "the statistics update (N, R: Eq. (1), (2)/(13))"
         : !(tu.is_finite() && tc.is_finite())                ? "the statistics update (tau, Eq. (4))"
                                                              : nullptr;
}

void SppmRenderer::check_finite(size_t p, const Rgb& phi) const {
  const char* stage = non_finite_stage(emission_sum_[p], phi, pixels_[p]);
  if (stage == nullptr) return;
  const size_t w = size_t(ctx_.width);
  throw RunError(ctx_.scene.path + ": pixel (" + std::to_string(p % w) + ", " + std::to_string(p / w) +
                 ") became non-finite in " + stage + " of iteration " + std::to_string(iteration_) +
                 "; nothing written");
}

Image SppmRenderer::image() const {
  Image image(ctx_.width, ctx_.height);
  const double iterations = double(iteration_);
  const double chain_scale = chain_image_scale();
  for (size_t p = 0; p < pixels_.size(); ++p) {
    Rgb L = iterations > 0 ? emission_sum_[p] / iterations : Rgb();
    L += sppm_radiance(pooled_flux(pixels_[p], chain_scale), pixels_[p].R, double(N_paths_));
    image.rgb[3 * p] = float(L.r);
    image.rgb[3 * p + 1] = float(L.g);
    image.rgb[3 * p + 2] = float(L.b);
  }
  return image;
}

uint64_t visible_paths(const SppmStats& stats) {
  return stats.uniform.visible + sum_of_chain_passes(stats.chain_passes).recorded_visible;
}

void add_counters(const SppmRenderer& renderer, JsonObject* out) {
  const SppmStats& s = renderer.stats();
  const uint64_t visible = visible_paths(s);
  out->add("iterations", renderer.iterations())
      .add("initial_radius", renderer.initial_radius())
      .add("visibility_radius", double(renderer.visibility_radius()))
      .add("photon_paths", renderer.photon_paths())
      .add("visible_paths", visible)
      .add("visible_share", share(visible, renderer.photon_paths()));
  add_counters(s.eye, out);
  add_counters(s.uniform, out);
  add_counters(s.chain_passes, out);
}

void add_timings(const SppmTimings& t, JsonObject* out) {
  out->add("eye_pass_seconds", t.eye)
      .add("kdtree_seconds", t.tree)
      .add("photon_pass_seconds", t.photon)
      .add("statistics_seconds", t.update)
      .add("map_seconds", t.maps);
}

}  // namespace ps
