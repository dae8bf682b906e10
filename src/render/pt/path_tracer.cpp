#include "render/pt/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/spawn.h"
#include "render/pt/batch_standard_error.h"
#include "math/sampling.h"
#include "render/bsdf.h"
#include "util/progress.h"
#include "util/timer.h"

namespace ps {

namespace {

// Solid-angle density of reaching emitter point `light` from `from` by
// light sampling: (p_l / A) * distance^2 / |cos at the light|.
double light_pdf_solid_angle(double pdf_area, double distance2, double cos_light) {
  return cos_light > 0 ? pdf_area * distance2 / cos_light : 0.0;
}

// Next-event estimation at a diffuse hit: one point on the emitters, its
// contribution weighted against BSDF sampling by the power heuristic.
Rgb estimate_direct(const RenderContext& ctx, const Hit& hit, const Vec3& ns, const Material& m, const Vec3& wo,
                    Rng& rng, PathTracerStats* stats) {
  double u_pick = rng.uniform_double();
  Real u1 = rng.uniform(), u2 = rng.uniform();
  EmitterPoint light = sample_emitter_point(ctx.scene, ctx.emitters, u_pick, u1, u2);
  Vec3 to_light = light.hit.p - hit.p;
  Real dist2 = length_squared(to_light);
  if (!(dist2 > 0)) return Rgb();
  Vec3 wi = to_light / std::sqrt(dist2);
  // The shading cosine, 0 when the light is behind wo's side of the surface
  // (by ng) or below the shading horizon (render/bsdf.h).
  double cos_surface = diffuse_cosine(hit.ng, ns, wo, wi);
  if (cos_surface <= 0) return Rgb();
  const Material& light_material = ctx.scene.material(light.hit.triangle);
  Rgb Le = emitted_radiance(light_material, light.hit.ng, -wi);
  if (Le.is_black()) return Rgb();
  double pdf_light = light_pdf_solid_angle(light.pdf_area, dist2, abs_dot(light.hit.ng, wi));
  if (!(pdf_light > 0)) return Rgb();
  ++stats->shadow_rays;
  if (ctx.bvh.occluded(spawn_ray_to(hit, light.hit.p, light.hit.p_error, light.hit.ng))) return Rgb();
  double pdf_bsdf = cosine_hemisphere_pdf(Real(cos_surface));
  double weight = power_heuristic(pdf_light, pdf_bsdf);
  return diffuse_brdf(m) * Le * (cos_surface * weight / pdf_light);
}

}  // namespace

Rgb path_radiance(const RenderContext& ctx, Ray ray, const PathTracerSettings& settings, Rng& rng,
                  PathTracerStats* stats) {
  Rgb L, throughput(1.0);
  bool after_specular = true;  // the camera counts as specular: emission seen directly is not MIS-weighted
  double last_bsdf_pdf = 0;
  for (int bounces = 0;; ++bounces) {
    Hit hit;
    if (!ctx.bvh.intersect(ray, &hit)) break;
    const Material& m = ctx.scene.material(hit.triangle);
    Vec3 wo = -ray.d;
    Vec3 ns = ctx.scene.shading_normal(hit);

    // Emission reached by this segment; after a diffuse bounce it is the
    // BSDF-sampling half of MIS, weighted against light sampling.
    Rgb Le = emitted_radiance(m, hit.ng, wo);
    if (!Le.is_black()) {
      if (after_specular) {
        L += throughput * Le;
      } else {
        double pdf_light =
            light_pdf_solid_angle(emitter_pdf_area(ctx.emitters, hit.triangle), double(hit.t) * hit.t, abs_dot(hit.ng, wo));
        L += throughput * Le * power_heuristic(last_bsdf_pdf, pdf_light);
      }
    }
    if (bounces == settings.max_depth) break;

    if (!m.is_specular()) L += throughput * estimate_direct(ctx, hit, ns, m, wo, rng, stats);

    Real u_lobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    BsdfSample bs;
    if (!sample_bsdf(m, hit.ng, ns, wo, u_lobe, u1, u2, TransportMode::Radiance, &bs)) break;
    throughput *= bs.weight;
    after_specular = bs.specular;
    last_bsdf_pdf = bs.pdf;

    // Russian roulette: survive with probability q, divide by it (unbiased).
    if (bounces + 1 >= settings.roulette_start) {
      double q = std::min(0.95, throughput.max());
      if (!(rng.uniform_double() < q)) break;
      throughput *= 1.0 / q;
    }
    spawn_ray(hit, bs.wi, &ray);
    ++stats->extension_rays;
  }
  return L;
}

Image render_path_traced(const RenderContext& ctx, const PathTracerSettings& settings, PathTracerStats* stats) {
  Timer timer;
  Image image(ctx.width, ctx.height);
  // The standard error of each pixel's mean from B batches of its paths
  // (render/pt/batch_standard_error.h); none below 2 paths per pixel.
  const int batches_per_pixel = standard_error_batches(settings.spp);
  const bool with_sigma = batches_per_pixel >= 2;
  PixelBatches batches;
  if (with_sigma) {
    image.sigma.assign(image.rgb.size(), 0.0f);
    image.metadata.emplace_back("sigma_batches", std::to_string(batches_per_pixel));
  }
  Progress progress("pt", double(ctx.height), settings.quiet);
  const CameraRaster raster = camera_raster(ctx.camera, ctx.width, ctx.height);
  for (int y = 0; y < ctx.height; ++y) {
    for (int x = 0; x < ctx.width; ++x) {
      Rng rng(settings.seed, pixel_stream(x, y, ctx.width));
      Rgb sum;
      if (with_sigma) reset_batches(batches, settings.spp);
      for (int s = 0; s < settings.spp; ++s) {
        Real jx = rng.uniform(), jy = rng.uniform();
        Ray ray = camera_ray(raster, Real(x) + jx, Real(y) + jy);
        ++stats->camera_rays;
        const Rgb L = path_radiance(ctx, ray, settings, rng, stats);
        sum += L;
        if (with_sigma) add_path(batches, s, L);
      }
      Rgb mean = settings.spp > 0 ? sum / double(settings.spp) : Rgb();
      float* px = image.pixel(x, y);
      px[0] = float(mean.r);
      px[1] = float(mean.g);
      px[2] = float(mean.b);
      if (with_sigma) {
        const Rgb sigma = batch_standard_error(batches, mean);
        float* sx = &image.sigma[size_t(px - image.rgb.data())];
        sx[0] = float(sigma.r);
        sx[1] = float(sigma.g);
        sx[2] = float(sigma.b);
      }
    }
    progress.update(double(y + 1));
  }
  progress.finish();
  stats->seconds = timer.seconds();
  return image;
}

}  // namespace ps
