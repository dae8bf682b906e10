#include "sppm/eye_pass.h"

#include <algorithm>

#include "geometry/spawn.h"
#include "math/rng.h"
#include "paper/importance_equations.h"
#include "render/bsdf.h"
#include "util/json_writer.h"

namespace ps {

namespace {

// Russian roulette on the eye path starts after this many specular bounces
// (a ray trapped inside glass would otherwise bounce to max_depth).
constexpr int kEyeRouletteStart = 3;

// Camera rays made ahead of tracing, per batch (trace_pixels_in_batches).
constexpr int kRayBatch = 64;

// Follows pixel `pixel`'s camera ray (rng already past the pixel's jitter)
// to its hit point, adding the emission met on the way. Both loops below
// call it; always inlined, so that the fast loop keeps the body it had
// when it was the only caller (a call per pixel would cost what its
// batches save).
[[gnu::always_inline]] inline void trace_eye_path(const RenderContext& ctx, uint64_t pixel, int max_depth, Rng* rng_in, Ray* ray_in,
                    EyePass* out) {
  EyePass& pass = *out;
  Rng& rng = *rng_in;
  Ray& ray = *ray_in;
  pass.hit_point_of_pixel[pixel] = -1;
  pass.emission[pixel] = Rgb();
  Rgb beta(1.0);  // T of Eq. (7), the empty product; W_e = 1 per eye ray (Section 3.1)
  for (int bounce = 0; bounce <= max_depth; ++bounce) {
    Hit hit;
    ++pass.rays;
    if (!ctx.bvh.intersect(ray, &hit)) break;
    const Material& m = ctx.scene.material(hit.triangle);
    Vec3 wo = -ray.d;
    pass.emission[pixel] += beta * emitted_radiance(m, hit.ng, wo);
    if (!m.is_specular()) {
      pass.hit_point_of_pixel[pixel] = int32_t(pass.hit_points.size());
      // n_g: the gather's facing test (photon_gather.h); the shading
      // cosine comes with each photon, from where it landed (photon_path.h).
      // Filled in place: a HitPoint made on the stack and copied was
      // read back by loads wider than its stores (a stall per pixel).
      HitPoint& hp = pass.hit_points.emplace_back();
      hp.p = hit.p;
      hp.n = face_forward(hit.ng, wo);
      hp.beta = beta;
      hp.material = ctx.scene.material_of[size_t(hit.triangle)];
      hp.pixel = int32_t(pixel);
      return;
    }
    if (bounce == max_depth) return;
    Real u_lobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    Vec3 ns = ctx.scene.shading_normal(hit);  // only a specular bounce reads it
    BsdfSample bs;
    if (!sample_bsdf(m, hit.ng, ns, wo, u_lobe, u1, u2, TransportMode::Radiance, &bs)) return;
    beta = eye_path_throughput_scattered(beta, bs.weight);  // Eq. (7)
    if (bounce + 1 >= kEyeRouletteStart) {
      double q = std::min(0.95, beta.max());
      if (!(rng.uniform_double() < q)) return;
      beta = eye_path_throughput_survived(beta, q);  // Eq. (7), roulette
    }
    spawn_ray(hit, bs.wi, &ray);
  }
}

}  // namespace

EyePass trace_eye_pass(const RenderContext& ctx, uint64_t seed, int64_t iteration, int max_depth) {
  EyePass pass;
  trace_eye_pass(ctx, seed, iteration, max_depth, &pass);
  return pass;
}

namespace {

// Pixel (x, y)'s camera ray: its own stream, jittered within the pixel
// (always inlined, as trace_eye_path).
[[gnu::always_inline]] inline Ray jittered_camera_ray(const CameraRaster& raster, uint64_t iteration_seed, int x, int y, int width, Rng* rng) {
  *rng = Rng(iteration_seed, pixel_stream(x, y, width));
  Real jx = rng->uniform(), jy = rng->uniform();
  return camera_ray(raster, Real(x) + jx, Real(y) + jy);
}

// The raster comes by value to both loops: a local copy, which no store
// into the pass can alias, so its numbers stay in registers.

// The plain tier's eye pass: one pixel at a time, in pixel order.
void trace_pixels_one_at_a_time(const RenderContext& ctx, uint64_t iteration_seed, const CameraRaster raster,
                                int max_depth, EyePass* pass) {
  for (int y = 0; y < ctx.height; ++y) {
    for (int x = 0; x < ctx.width; ++x) {
      Rng rng;
      Ray ray = jittered_camera_ray(raster, iteration_seed, x, y, ctx.width, &rng);
      trace_eye_path(ctx, pixel_stream(x, y, ctx.width), max_depth, &rng, &ray, pass);
    }
  }
}

// The fast tier's: the same pixels in the same order, each with the same
// stream, but per batch of pixels along a row every camera ray is made
// before any is traced, so that a ray's divides and square root overlap
// the other rays' instead of waiting behind the previous pixel's BVH walk
// (notes/speed.md, "Eye pass").
void trace_pixels_in_batches(const RenderContext& ctx, uint64_t iteration_seed, const CameraRaster raster,
                             int max_depth, EyePass* pass) {
  Rng rngs[kRayBatch];
  Ray rays[kRayBatch];
  for (int y = 0; y < ctx.height; ++y) {
    for (int x0 = 0; x0 < ctx.width; x0 += kRayBatch) {
      const int count = std::min(kRayBatch, ctx.width - x0);
      for (int i = 0; i < count; ++i)
        rays[i] = jittered_camera_ray(raster, iteration_seed, x0 + i, y, ctx.width, &rngs[i]);
      for (int i = 0; i < count; ++i)
        trace_eye_path(ctx, pixel_stream(x0 + i, y, ctx.width), max_depth, &rngs[i], &rays[i], pass);
    }
  }
}

}  // namespace

void trace_eye_pass(const RenderContext& ctx, uint64_t seed, int64_t iteration, int max_depth, EyePass* out) {
  EyePass& pass = *out;
  const size_t pixels = size_t(ctx.width) * size_t(ctx.height);
  // Every pixel sets its own entries: no separate filling pass.
  pass.hit_point_of_pixel.resize(pixels);
  pass.emission.resize(pixels);
  pass.hit_points.clear();
  pass.hit_points.reserve(pixels);
  pass.rays = 0;
  const uint64_t iteration_seed = mix_seed(seed, uint64_t(iteration));
  const CameraRaster raster = camera_raster(ctx.camera, ctx.width, ctx.height);
  if (ctx.tier() == Tier::plain)
    trace_pixels_one_at_a_time(ctx, iteration_seed, raster, max_depth, &pass);
  else
    trace_pixels_in_batches(ctx, iteration_seed, raster, max_depth, &pass);
}

void count_eye_pass(const EyePass& pass, EyePassCounters* counters) {
  counters->rays += pass.rays;
  counters->hit_points += pass.hit_points.size();
}

void add_counters(const EyePassCounters& counters, JsonObject* out) {
  out->add("hit_points", counters.hit_points).add("eye_rays", counters.rays);
}

}  // namespace ps
