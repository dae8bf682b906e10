#include "sppm/photon_path.h"

#include <algorithm>

#include "geometry/spawn.h"
#include "math/sampling.h"
#include "render/bsdf.h"
#include "render/shading_correction.h"

namespace ps {

namespace {

struct ArraySource final : PrimarySampleSource {
  const Real* u;
  explicit ArraySource(const Real* numbers) : u(numbers) {}
  const Real* block(int first, int) override { return u + first; }
};

}  // namespace

void trace_photon_path(const RenderContext& ctx, const Real* u, int max_depth, PhotonPath* path) {
  ArraySource source(u);
  trace_photon_path(ctx, source, max_depth, path);
}

void trace_photon_path(const RenderContext& ctx, PrimarySampleSource& numbers, int max_depth, PhotonPath* path) {
  path->deposits.clear();
  path->segments = 0;
  if (ctx.emitters.empty() || max_depth < 1) return;
  const Real* u = numbers.block(0, 5);

  // Emission: a diffuse emitter of radiance L_e and area A, chosen with
  // probability p_l, starts the photon with flux L_e * pi * A * sides / p_l
  // (cosine / (pdf_area * pdf_direction), notes/equations.md).
  EmitterPoint e = sample_emitter_point(ctx.scene, ctx.emitters, double(u[0]), u[1], u[2]);
  const Material& light = ctx.scene.material(e.hit.triangle);
  Real u_dir = u[3];
  Vec3 n = e.hit.ng;
  if (emitting_sides(light) == 2) {  // the side by u[3]'s half, rescaled to [0,1)
    n = u_dir < Real(0.5) ? n : -n;
    u_dir = u_dir < Real(0.5) ? 2 * u_dir : 2 * u_dir - 1;
  }
  Vec3 d = Frame(n).to_world(sample_cosine_hemisphere(u_dir, u[4]));
  Rgb flux = light.emission * (kPiD * ctx.emitters.area[e.entry] * emitting_sides(light) / ctx.emitters.pdf[e.entry]);
  Ray ray = spawn_ray(e.hit, d);

  for (int k = 0; k < max_depth; ++k) {
    Hit hit;
    ++path->segments;
    if (!ctx.bvh.intersect(ray, &hit)) return;
    const Material& m = ctx.scene.material(hit.triangle);
    Vec3 wo = -ray.d;
    Vec3 ns = ctx.scene.shading_normal(hit);
    if (!m.is_specular()) {
      OrientedNormals o = orient_normals(hit.ng, ns, wo);
      path->deposits.push_back(
          PhotonDeposit{hit.p, wo, flux, shading_cosine_ratio(wo, o.ns, o.ng), hit.triangle, int32_t(k)});
    }
    if (k + 1 == max_depth) return;

    const Real* v = numbers.block(5 + 4 * k, 4);
    BsdfSample bs;
    if (!ctx.photon_adjoint_correction && !m.is_specular()) {
      // Test-only: the photon scattered as an eye path would be (render_context.h).
      if (!sample_bsdf(m, hit.ng, ns, wo, v[0], v[1], v[2], TransportMode::Radiance, &bs)) return;
    } else {
      if (!sample_bsdf(m, hit.ng, ns, wo, v[0], v[1], v[2], TransportMode::Importance, &bs)) return;
      // Veach's adjoint correction (notes/equations.md), about the normals the event used.
      bs.weight *= adjoint_shading_correction(wo, bs.wi, bs.ns, hit.ng);
    }
    // Russian roulette with its own number: survive with the ratio of the
    // new flux to the old (the albedo for a grey surface), so surviving
    // photons keep their flux and the estimate stays unbiased.
    Rgb next = flux * bs.weight;
    double q = flux.max() > 0 ? std::min(1.0, next.max() / flux.max()) : 0.0;
    if (!(double(v[3]) < q)) return;
    flux = next / q;
    spawn_ray(hit, bs.wi, &ray);
  }
}

}  // namespace ps
