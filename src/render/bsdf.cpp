#include "render/bsdf.h"

#include <cmath>

#include "math/sampling.h"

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

bool sample_diffuse(const Material& m, const Vec3& ng, const Vec3& wo, Real u1, Real u2, BsdfSample* out) {
  Vec3 n = face_forward(ng, wo);  // two-sided: scatter back to wo's side
  Vec3 local = sample_cosine_hemisphere(u1, u2);
  if (!(local.z > 0)) return false;
  out->wi = Frame(n).to_world(local);
  out->pdf = cosine_hemisphere_pdf(local.z);
  out->weight = m.albedo;  // (rho/pi) cos / (cos/pi)
  out->specular = false;
  return true;
}

bool sample_mirror(const Material& m, const Vec3& ng, const Vec3& wo, BsdfSample* out) {
  Vec3 n = face_forward(ng, wo);
  out->wi = normalize(reflect(wo, n));
  out->pdf = 1;
  out->weight = m.albedo;
  out->specular = true;
  return dot(out->wi, n) > 0;
}

bool sample_glass(const Material& m, const Vec3& ng, const Vec3& wo, Real u_lobe, TransportMode mode,
                  BsdfSample* out) {
  double cos_o = dot(wo, ng);
  if (cos_o == 0) return false;
  bool entering = cos_o > 0;  // wo on the front (outside) side
  double eta_o = entering ? 1.0 : double(m.ior);  // index on wo's side
  double eta_t = entering ? double(m.ior) : 1.0;  // index on the far side
  Vec3 n = entering ? ng : -ng;
  double cos_i = std::abs(cos_o);
  double F = fresnel_dielectric(cos_i, eta_o, eta_t);
  out->specular = true;
  if (double(u_lobe) < F) {
    out->wi = normalize(reflect(wo, n));
    out->pdf = F;
    out->weight = Rgb(1.0);  // F / F
    return true;
  }
  // Refraction (Snell) about n, which points to wo's side.
  double eta = eta_o / eta_t;
  double sin2_t = eta * eta * (1 - cos_i * cos_i);
  double cos_t = std::sqrt(std::max(0.0, 1 - sin2_t));
  Vec3 wi = -wo * Real(eta) + n * Real(eta * cos_i - cos_t);
  out->wi = normalize(wi);
  out->pdf = 1 - F;
  out->weight = Rgb(mode == TransportMode::Radiance ? eta * eta : 1.0);  // (1-F)/(1-F), radiance scaled
  return true;
}

}  // namespace

bool sample_bsdf(const Material& m, const Vec3& ng, const Vec3& wo, Real u_lobe, Real u1, Real u2,
                 TransportMode mode, BsdfSample* out) {
  switch (m.kind) {
    case MaterialKind::Diffuse: return sample_diffuse(m, ng, wo, u1, u2, out);
    case MaterialKind::Mirror: return sample_mirror(m, ng, wo, out);
    case MaterialKind::Glass: return sample_glass(m, ng, wo, u_lobe, mode, out);
  }
  return false;
}

}  // namespace ps
