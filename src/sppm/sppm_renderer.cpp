#include "sppm/sppm_renderer.h"

#include "math/rng.h"
#include "util/timer.h"

namespace ps {

namespace {

// Tags that keep the eye pass's and the photon pass's random streams apart.
constexpr uint64_t kPhotonStreamTag = 0x70686f746f6e73ULL;  // "photons"

}  // namespace

SppmRenderer::SppmRenderer(const RenderContext& ctx, const SppmSettings& settings)
    : ctx_(ctx), settings_(settings) {
  const size_t pixels = size_t(ctx.width) * size_t(ctx.height);
  pixels_.assign(pixels, SppmPixelStats{});
  emission_sum_.assign(pixels, Rgb());
  u_.assign(size_t(photon_path_dimension(settings.max_depth)), 0);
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

  // 3. Photon pass.
  t.reset();
  uniform_photon_pass();
  stats_.photon_seconds += t.seconds();

  // 4. Per-pixel statistics.
  t.reset();
  update_statistics();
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
}

void SppmRenderer::build_tree() {
  std::vector<Vec3> positions;
  std::vector<Real> radii;
  positions.reserve(eye_.hit_points.size());
  radii.reserve(eye_.hit_points.size());
  for (const HitPoint& hp : eye_.hit_points) {
    positions.push_back(hp.p);
    radii.push_back(Real(pixels_[size_t(hp.pixel)].R));
  }
  tree_.build(positions, radii);
  sums_.reset(eye_.hit_points.size());
}

// UPS: every path is a fresh uniform vector u, weight 1/F = 1 (Eq. (3)).
void SppmRenderer::uniform_photon_pass() {
  Rng rng(mix_seed(settings_.seed ^ kPhotonStreamTag, uint64_t(stats_.iterations)));
  for (int64_t k = 0; k < settings_.photons_per_pass; ++k) {
    for (Real& v : u_) v = rng.uniform();
    trace_photon_path(ctx_, u_.data(), settings_.max_depth, &path_);
    size_t counted = record_photon_path(path_, 1.0, eye_.hit_points, tree_, ctx_.scene, &sums_);
    ++stats_.photon_paths;
    stats_.visible_paths += counted > 0;
    stats_.photons_deposited += path_.deposits.size();
    stats_.photons_counted += counted;
    stats_.photon_rays += uint64_t(path_.segments);
  }
}

void SppmRenderer::update_statistics() {
  for (size_t p = 0; p < pixels_.size(); ++p) {
    int32_t j = eye_.hit_point_of_pixel[p];
    double M = j >= 0 ? sums_.M[size_t(j)] : 0.0;
    Rgb phi = j >= 0 ? sums_.phi[size_t(j)] : Rgb();
    update_pixel_statistics(pixels_[p], M, phi, settings_.radius_rule, stats_.iterations, settings_.alpha, R_floor_);
  }
}

Image SppmRenderer::image() const {
  Image image(ctx_.width, ctx_.height);
  const double iterations = double(stats_.iterations);
  for (size_t p = 0; p < pixels_.size(); ++p) {
    Rgb L = iterations > 0 ? emission_sum_[p] / iterations : Rgb();
    L += sppm_radiance(pixels_[p].tau, pixels_[p].R, double(stats_.photon_paths));
    image.rgb[3 * p] = float(L.r);
    image.rgb[3 * p + 1] = float(L.g);
    image.rgb[3 * p + 2] = float(L.b);
  }
  return image;
}

}  // namespace ps
