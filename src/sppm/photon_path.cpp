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

using B = PhotonBranch;

// The branch a scattering took, read off what sample_bsdf returned and the
// normals it was given, case by case as render/bsdf.cpp decides them.
// Counting only: the renderer's traces never call it.
void count_scattering(const Material& m, const Vec3& ng, const Vec3& ns, const Vec3& wo, bool sampled,
                      const BsdfSample& bs, PhotonPathCounters* c) {
  const bool front = dot(wo, ng) > 0;
  const OrientedNormals o = orient_normals(ng, ns, wo);
  switch (m.kind) {
    case MaterialKind::Diffuse:
      if (!sampled) {
        c->add(!(o.ns == o.ng) && !(dot(wo, o.ns) > 0) ? B::diffuse_below_shading_horizon : B::scatter_failed);
        return;
      }
      c->add(front ? B::diffuse_front : B::diffuse_back);
      c->add(o.ns == o.ng ? B::diffuse_flat : B::diffuse_smooth);
      return;
    case MaterialKind::Mirror:
      if (!sampled) {
        c->add(B::scatter_failed);
        return;
      }
      c->add(front ? B::mirror_front : B::mirror_back);
      if (o.ns == o.ng)
        c->add(B::mirror_flat);
      else if (!(dot(wo, o.ns) > 0))
        c->add(B::mirror_below_shading_horizon);
      else
        c->add(bs.ns == o.ng ? B::mirror_redone_about_ng : B::mirror_about_ns);
      return;
    case MaterialKind::Glass: {
      if (!sampled) {
        c->add(B::scatter_failed);
        return;
      }
      const Vec3 n = face_forward(ns, o.ng);  // o.ng: ng on wo's side, the glass's g
      const bool reflected = dot(bs.wi, o.ng) > 0;
      c->add(front ? B::glass_entering : B::glass_leaving);
      c->add(reflected ? B::glass_reflected : B::glass_refracted);
      if (reflected && bs.pdf == 1) c->add(B::glass_total_internal_reflection);  // F = 1
      if (n == o.ng)
        c->add(B::glass_flat);
      else if (!(dot(wo, n) > 0))
        c->add(B::glass_below_shading_horizon);
      else
        c->add(bs.ns == o.ng ? B::glass_redone_about_ng : B::glass_about_ns);
      return;
    }
  }
}

void count_deposit(const Material& m, const Hit& hit, const PhotonDeposit& d, PhotonPathCounters* c) {
  c->add(dot(d.wi, hit.ng) > 0 ? B::deposited_front : B::deposited_back);
  if (m.is_emitter()) c->add(B::deposited_on_emitter);
  c->add(d.shading == 1 ? B::deposited_shading_one : d.shading == 0 ? B::deposited_shading_zero
                                                                     : B::deposited_shading_between);
}

void count_roulette(bool survived, double u, double q, PhotonPathCounters* c) {
  if (q == 1) c->add(B::roulette_q_one);
  if (survived) {
    c->add(B::roulette_survived);
    return;
  }
  c->add(B::roulette_ended);
  if (q == 0) c->add(B::roulette_ended_q_zero);
  if (u == q) c->add(B::roulette_ended_u_equal_q);
}

// The one body of every trace. kCounting false (the renderer's) compiles
// every counter away, so its code and bits are the trace without them.
template <bool kCounting>
void trace(const RenderContext& ctx, PrimarySampleSource& numbers, int max_depth, PhotonPath* path,
           PhotonPathCounters* counters) {
  path->deposits.clear();
  path->segments = 0;
  if (ctx.emitters.empty() || max_depth < 1) return;
  if constexpr (kCounting) ++counters->paths;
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
  if constexpr (kCounting) counters->add(n == e.hit.ng ? B::emitted_front : B::emitted_back);
  Vec3 d = Frame(n).to_world(sample_cosine_hemisphere(u_dir, u[4]));
  Rgb flux = light.emission * (kPiD * ctx.emitters.area[e.entry] * emitting_sides(light) / ctx.emitters.pdf[e.entry]);
  Ray ray = spawn_ray(e.hit, d);

  for (int k = 0; k < max_depth; ++k) {
    Hit hit;
    ++path->segments;
    if (!ctx.bvh.intersect(ray, &hit)) {
      if constexpr (kCounting) counters->add(B::escaped);
      return;
    }
    const Material& m = ctx.scene.material(hit.triangle);
    Vec3 wo = -ray.d;
    Vec3 ns = ctx.scene.shading_normal(hit);
    if (!m.is_specular()) {
      OrientedNormals o = orient_normals(hit.ng, ns, wo);
      path->deposits.push_back(
          PhotonDeposit{hit.p, wo, flux, shading_cosine_ratio(wo, o.ns, o.ng), hit.triangle, int32_t(k)});
      if constexpr (kCounting) count_deposit(m, hit, path->deposits.back(), counters);
    }
    if (k + 1 == max_depth) {
      if constexpr (kCounting) counters->add(B::depth_reached);
      return;
    }

    const Real* v = numbers.block(5 + 4 * k, 4);
    BsdfSample bs;
    if (!ctx.photon_adjoint_correction && !m.is_specular()) {
      // Test-only: the photon scattered as an eye path would be (render_context.h).
      const bool sampled = sample_bsdf(m, hit.ng, ns, wo, v[0], v[1], v[2], TransportMode::Radiance, &bs);
      if constexpr (kCounting) count_scattering(m, hit.ng, ns, wo, sampled, bs, counters);
      if (!sampled) return;
    } else {
      const bool sampled = sample_bsdf(m, hit.ng, ns, wo, v[0], v[1], v[2], TransportMode::Importance, &bs);
      if constexpr (kCounting) count_scattering(m, hit.ng, ns, wo, sampled, bs, counters);
      if (!sampled) return;
      // Veach's adjoint correction (notes/equations.md), about the normals the event used.
      bs.weight *= adjoint_shading_correction(wo, bs.wi, bs.ns, hit.ng);
    }
    // Russian roulette with its own number: survive with the ratio of the
    // new flux to the old (the albedo for a grey surface), so surviving
    // photons keep their flux and the estimate stays unbiased.
    Rgb next = flux * bs.weight;
    double q = flux.max() > 0 ? std::min(1.0, next.max() / flux.max()) : 0.0;
    const bool survived = double(v[3]) < q;
    if constexpr (kCounting) count_roulette(survived, double(v[3]), q, counters);
    if (!survived) return;
    flux = next / q;
    spawn_ray(hit, bs.wi, &ray);
  }
}

}  // namespace

void trace_photon_path(const RenderContext& ctx, const Real* u, int max_depth, PhotonPath* path) {
  ArraySource source(u);
  trace<false>(ctx, source, max_depth, path, nullptr);
}

void trace_photon_path(const RenderContext& ctx, PrimarySampleSource& numbers, int max_depth, PhotonPath* path) {
  trace<false>(ctx, numbers, max_depth, path, nullptr);
}

void trace_photon_path(const RenderContext& ctx, const Real* u, int max_depth, PhotonPath* path,
                       PhotonPathCounters* counters) {
  ArraySource source(u);
  trace<true>(ctx, source, max_depth, path, counters);
}

}  // namespace ps
