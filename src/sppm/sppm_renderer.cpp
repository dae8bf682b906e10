#include "sppm/sppm_renderer.h"

#include <algorithm>
#include <stdexcept>

#include "math/rng.h"
#include "sppm/path_targets.h"
#include "util/error.h"
#include "util/timer.h"

namespace ps {

namespace {

// Tags that keep the eye pass's and the photon pass's random streams apart.
constexpr uint64_t kPhotonStreamTag = 0x70686f746f6e73ULL;  // "photons"
constexpr int64_t kUniformShareStride = 16;  // SppmStats::uniform_sampled

}  // namespace

SppmRenderer::SppmRenderer(const RenderContext& ctx, const SppmSettings& settings)
    : ctx_(ctx), settings_(settings) {
  const size_t pixels = size_t(ctx.width) * size_t(ctx.height);
  pixels_.assign(pixels, SppmPixelStats{});
  chain_tau_.assign(pixels, Rgb());
  emission_sum_.assign(pixels, Rgb());
  photons_per_pixel_.assign(pixels, 0.0);
  u_.assign(size_t(photon_path_dimension(settings.max_depth)), 0);
  if (settings.preprocess_passes < 0) throw std::invalid_argument("SPPM: preprocess passes must be >= 0");
  if (settings.shooting != PhotonShooting::ups)
    shooter_ = std::make_unique<MetropolisShooter>(ctx, settings.shooting, settings.metropolis, settings.max_depth,
                                                   settings.seed);
}

void SppmRenderer::run_iteration() {
  const int64_t i = ++stats_.iterations;  // 1-based, as Eq. (13) counts

  // 1. Eye pass.
  Timer t;
  eye_ = trace_eye_pass(ctx_, settings_.seed, i, settings_.max_depth);
  stats_.eye_rays += eye_.rays;
  stats_.hit_points += eye_.hit_points.size();
  for (size_t p = 0; p < emission_sum_.size(); ++p) emission_sum_[p] += eye_.emission[p];
  if (i == 1) fix_initial_radius();
  stats_.eye_seconds += t.seconds();

  // 2. Lookup structure over this iteration's hit points and radii R_i.
  t.reset();
  build_tree();
  stats_.tree_seconds += t.seconds();

  // 3. Photon pass: UPS, or (after the paper's UPS preprocessing and maps) the chain.
  const bool chain_pass = settings_.shooting == PhotonShooting::rapt ||
                          (settings_.shooting == PhotonShooting::ours && i > settings_.preprocess_passes);
  if (chain_pass && settings_.shooting == PhotonShooting::ours && !maps_) build_maps();
  t.reset();
  if (chain_pass) chain_photon_pass();
  else uniform_photon_pass();
  stats_.photon_seconds += t.seconds();
  if (chain_pass) stats_.chain_photon_seconds += t.seconds();

  // 4. Per-pixel statistics.
  t.reset();
  update_statistics(chain_pass);
  stats_.update_seconds += t.seconds();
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
    R0_ = ps::initial_radius(extent, int64_t(pixels_.size()));
  }
  R_floor_ = radius_floor(R0_);
  for (SppmPixelStats& s : pixels_) s.R = R0_;
  // r_vis = R_0 unless overridden; never below R_0, the largest radius any
  // hit point will have (both radius rules only shrink).
  r_vis_ = Real(settings_.visibility_radius > 0 ? settings_.visibility_radius : R0_);
  if (r_vis_ < Real(R0_))
    throw InputError("--visibility-radius " + std::to_string(r_vis_) + " is below the initial radius R_0 = " +
                     std::to_string(R0_) + "; Section 4.3 needs r_vis >= every gather radius");
}

void SppmRenderer::build_tree() {
  std::vector<Vec3> positions;
  positions.reserve(eye_.hit_points.size());
  radii_.clear();
  for (const HitPoint& hp : eye_.hit_points) {
    positions.push_back(hp.p);
    radii_.push_back(Real(pixels_[size_t(hp.pixel)].R));
  }
  tree_.build(positions, radii_);
  sums_.reset(eye_.hit_points.size());
}

// The paper's maps (Sections 3.1-3.3) from this iteration's hit points and
// the statistics of the UPS passes so far; M then comes from them.
void SppmRenderer::build_maps() {
  Timer t;
  maps_ = std::make_unique<ImportanceMaps>(
      build_importance_maps(eye_.hit_points, ctx_.width, ctx_.height, R0_, pixels_, settings_.maps));
  if (maps_->scale_was_flat)
    warnings_.push_back("no photon reached a visible point in the UPS passes (rho_mid = 0): scale map S = 1, M = V");
  // A pixel without a hit point when the maps were built may have one
  // later; it gets the smallest m of the map, never 0, so F > 0 wherever a
  // photon can contribute (else that light would be lost: bias).
  ValidRange range = valid_range(maps_->scalar);
  double floor_m = range.count ? range.min : 1.0;
  if (!(floor_m > 0)) floor_m = 1.0;
  std::vector<double> m(maps_->scalar.value.size());
  for (size_t p = 0; p < m.size(); ++p) m[p] = maps_->scalar.valid[p] ? std::max(maps_->scalar.value[p], floor_m) : floor_m;
  shooter_->set_scalar_importance(std::move(m));
  stats_.map_seconds += t.seconds();
}

// UPS: every path is a fresh uniform vector u, weight 1/F = 1 (Eq. (3)).
void SppmRenderer::uniform_photon_pass() {
  Rng rng(mix_seed(settings_.seed ^ kPhotonStreamTag, uint64_t(stats_.iterations)));
  for (int64_t k = 0; k < settings_.photons_per_pass; ++k) {
    for (Real& v : u_) v = rng.uniform();
    trace_photon_path(ctx_, u_.data(), settings_.max_depth, &path_);
    size_t counted = record_photon_path(path_, 1.0, eye_.hit_points, tree_, ctx_.scene, &sums_);
    if (k % kUniformShareStride == 0) {
      ++stats_.uniform_sampled;
      stats_.uniform_sampled_visible_rvis += visible_under_radius(path_, eye_.hit_points, tree_, r_vis_);
    }
    ++stats_.photon_paths;
    ++stats_.uniform_pass_paths;
    stats_.visible_paths += counted > 0;
    stats_.uniform_pass_visible += counted > 0;
    stats_.photons_deposited += path_.deposits.size();
    stats_.photons_counted += counted;
    stats_.photon_rays += uint64_t(path_.segments);
  }
}

// RAPT or the paper's method: one chain step per path slot.
void SppmRenderer::chain_photon_pass() {
  ChainPassRecord r = shooter_->run_pass(stats_.iterations, settings_.photons_per_pass, eye_.hit_points, radii_, tree_,
                                         r_vis_, &sums_);
  stats_.photon_paths += r.steps;
  stats_.chain_paths += r.steps;
  stats_.visible_paths += r.recorded_visible;
  stats_.chain_visible += r.recorded_visible;
  stats_.chain_candidates += r.candidates;
  stats_.chain_candidates_visible += r.candidates_visible;
  stats_.chain_passes.push_back(r);
}

void SppmRenderer::update_statistics(bool chain_pass) {
  for (size_t p = 0; p < pixels_.size(); ++p) {
    int32_t j = eye_.hit_point_of_pixel[p];
    double M = j >= 0 ? sums_.M[size_t(j)] : 0.0;
    Rgb phi = j >= 0 ? sums_.phi[size_t(j)] : Rgb();
    photons_per_pixel_[p] += M;
    double R_i = pixels_[p].R;
    // Eq. (1), (13) or (2), (4); a chain pass's flux goes to its own sum,
    // shrunk by the same radius ratio (Eq. (4)).
    update_pixel_statistics(pixels_[p], M, chain_pass ? Rgb() : phi, settings_.radius_rule, stats_.iterations,
                            settings_.alpha, R_floor_);
    chain_tau_[p] = shared_flux_update(chain_tau_[p], chain_pass ? phi : Rgb(), pixels_[p].R, R_i);
  }
}

Image SppmRenderer::image() const {
  Image image(ctx_.width, ctx_.height);
  const double iterations = double(stats_.iterations);
  const double chain_scale = shooter_ ? shooter_->image_scale() : 0.0;
  for (size_t p = 0; p < pixels_.size(); ++p) {
    Rgb L = iterations > 0 ? emission_sum_[p] / iterations : Rgb();
    L += sppm_radiance(pixels_[p].tau + chain_tau_[p] * chain_scale, pixels_[p].R, double(stats_.photon_paths));
    image.rgb[3 * p] = float(L.r);
    image.rgb[3 * p + 1] = float(L.g);
    image.rgb[3 * p + 2] = float(L.b);
  }
  return image;
}

}  // namespace ps
