#include "render/bsdf.h"

#include <cmath>

#include "math/sampling.h"
#include "render/shading_correction.h"

namespace ps {

double fresnel_dielectric(double cos_i, double eta_i, double eta_t) {
  cos_i = std::min(1.0, std::max(0.0, cos_i));
  double sin_t = eta_i / eta_t * std::sqrt(std::max(0.0, 1 - cos_i * cos_i));
  if (sin_t >= 1) return 1.0;
  double cos_t = std::sqrt(std::max(0.0, 1 - sin_t * sin_t));
  double r_par = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
  double r_perp = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
  return 0.5 * (r_par * r_par + r_perp * r_perp);
}

namespace {

// Where ns' == ng' (bitwise: a flat triangle) every shading-normal branch
// below reduces to the geometric-normal code exactly (bit-identical images).

bool sample_diffuse(const Material& m, const Vec3& ng, const Vec3& ns, const Vec3& wo, Real u1, Real u2,
                    TransportMode mode, BsdfSample* out) {
  OrientedNormals o = orient_normals(ng, ns, wo);  // two-sided: scatter back to wo's side
  const bool flat = o.ns == o.ng;
  // A photon arriving below the shading horizon meets the kernel's zero:
  // an eye path would weigh that light by max(0, wi . ns') = 0.
  if (mode == TransportMode::Importance && !flat && !(dot(wo, o.ns) > 0)) return false;
  Vec3 local = sample_cosine_hemisphere(u1, u2);
  if (!(local.z > 0)) return false;
  out->ns = o.ns;
  out->specular = false;
  out->pdf = cosine_hemisphere_pdf(local.z);
  if (mode == TransportMode::Radiance) {
    out->wi = Frame(o.ns).to_world(local);
    if (!flat && !(dot(out->wi, o.ng) > 0)) return false;  // below the surface: f = 0, no leak
    out->weight = m.albedo;  // (rho/pi) cos_s / (cos_s/pi)
    return true;
  }
  // Importance: every direction on wo's side of ng carries the adjoint
  // kernel, which is proportional to |wi . ng|: drawn about ng', so that
  // directions below the shading horizon are reached too.
  out->wi = Frame(o.ng).to_world(local);
  double ratio = 1.0;
  if (!flat) {
    double cos_g = double(dot(out->wi, o.ng));
    ratio = cos_g > 0 ? std::abs(double(dot(out->wi, o.ns))) / cos_g : 0.0;
  }
  out->weight = m.albedo * ratio;  // (rho/pi) |cos_s| / (cos_g/pi)
  return true;
}

bool sample_mirror(const Material& m, const Vec3& ng, const Vec3& ns, const Vec3& wo, BsdfSample* out) {
  OrientedNormals o = orient_normals(ng, ns, wo);
  Vec3 n = dot(wo, o.ns) > 0 ? o.ns : o.ng;  // wo below the shading horizon: about ng
  out->wi = normalize(reflect(wo, n));
  if (!(n == o.ng) && !(dot(out->wi, o.ng) > 0)) {
    n = o.ng;  // the reflection about ns' would enter the surface
    out->wi = normalize(reflect(wo, n));
  }
  out->ns = n;
  out->pdf = 1;
  out->weight = m.albedo;
  out->specular = true;
  return dot(out->wi, o.ng) > 0;
}

// One glass event about normal n (on wo's side, index eta_o there); g the
// geometric normal on wo's side. When check is set, false if the direction
// lands on the wrong side of g (reflection must stay, refraction cross).
bool glass_event(const Vec3& wo, const Vec3& n, const Vec3& g, double eta_o, double eta_t, Real u_lobe,
                 TransportMode mode, bool check, BsdfSample* out) {
  double cos_i = dot(wo, n);
  double F = fresnel_dielectric(cos_i, eta_o, eta_t);
  out->ns = n;
  out->specular = true;
  if (double(u_lobe) < F) {
    out->wi = normalize(reflect(wo, n));
    out->pdf = F;
    out->weight = Rgb(1.0);  // F / F
    return !check || dot(out->wi, g) > 0;
  }
  // Refraction (Snell) about n, which points to wo's side.
  double eta = eta_o / eta_t;
  double sin2_t = eta * eta * (1 - cos_i * cos_i);
  double cos_t = std::sqrt(std::max(0.0, 1 - sin2_t));
  Vec3 wi = -wo * Real(eta) + n * Real(eta * cos_i - cos_t);
  out->wi = normalize(wi);
  out->pdf = 1 - F;
  out->weight = Rgb(mode == TransportMode::Radiance ? eta * eta : 1.0);  // (1-F)/(1-F), radiance scaled
  return !check || dot(out->wi, g) < 0;
}

bool sample_glass(const Material& m, const Vec3& ng, const Vec3& ns, const Vec3& wo, Real u_lobe,
                  TransportMode mode, BsdfSample* out) {
  double cos_o = dot(wo, ng);
  if (cos_o == 0) return false;
  bool entering = cos_o > 0;  // wo on the front (outside) side, by the geometric normal
  double eta_o = entering ? 1.0 : double(m.ior);  // index on wo's side
  double eta_t = entering ? double(m.ior) : 1.0;  // index on the far side
  Vec3 g = entering ? ng : -ng;
  Vec3 n = face_forward(ns, g);
  if (!(dot(wo, n) > 0)) n = g;  // wo below the shading horizon: about ng
  if (n == g) return glass_event(wo, g, g, eta_o, eta_t, u_lobe, mode, false, out);
  if (glass_event(wo, n, g, eta_o, eta_t, u_lobe, mode, true, out)) return true;
  // About ns' the chosen direction would cross (or not cross) the surface
  // against its lobe: the event is redone about ng with the same number.
  return glass_event(wo, g, g, eta_o, eta_t, u_lobe, mode, false, out);
}

}  // namespace

bool sample_bsdf(const Material& m, const Vec3& ng, const Vec3& ns, const Vec3& wo, Real u_lobe, Real u1,
                 Real u2, TransportMode mode, BsdfSample* out) {
  switch (m.kind) {
    case MaterialKind::Diffuse: return sample_diffuse(m, ng, ns, wo, u1, u2, mode, out);
    case MaterialKind::Mirror: return sample_mirror(m, ng, ns, wo, out);
    case MaterialKind::Glass: return sample_glass(m, ng, ns, wo, u_lobe, mode, out);
  }
  return false;
}

}  // namespace ps
