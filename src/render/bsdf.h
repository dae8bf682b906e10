// Scattering at a surface for the three materials (scene/material.h):
// Lambertian diffuse, perfect mirror, smooth dielectric. A `switch`, no
// class hierarchy. Shared by the path tracer, the SPPM eye pass and the
// photon pass, so every method scatters identically.
//
// Conventions: ng is the unit geometric normal (front side = winding),
// wo the unit direction back along the arriving ray (towards the previous
// vertex), wi the sampled unit direction of the next ray. Diffuse and
// mirror surfaces scatter on both sides (walls are single-sided geometry);
// glass is entered from its front side.
#pragma once

#include "math/rgb.h"
#include "math/vec3.h"
#include "scene/material.h"

namespace ps {

// Radiance: paths traced from the camera (path tracer, eye pass).
// Importance: paths traced from the lights (photons). Only refraction
// differs: radiance is scaled by (eta_o / eta_i)^2 across an interface
// (Veach 1997, section 5.2), photon flux is not.
enum class TransportMode { Radiance, Importance };

struct BsdfSample {
  Vec3 wi;
  Rgb weight;        // f * |cos(wi, ng)| / pdf: the throughput multiplier
  double pdf = 0;    // solid-angle density; for specular lobes, the lobe's discrete probability
  bool specular = false;
};

// Lambertian BRDF value rho / pi (Eq. (3)'s f_r for a diffuse hit point).
inline Rgb diffuse_brdf(const Material& m) { return m.albedo / kPiD; }

// Unpolarized Fresnel reflectance of a smooth dielectric interface;
// cos_i > 0 on the side of index eta_i. Returns 1 on total internal reflection.
double fresnel_dielectric(double cos_i, double eta_i, double eta_t);

// Mirror reflection of w about n.
inline Vec3 reflect(const Vec3& w, const Vec3& n) { return n * (2 * dot(w, n)) - w; }

// Samples the next direction from three uniform numbers (u_lobe picks the
// glass lobe; u1 u2 the diffuse direction), as the fixed photon-path layout
// of notes/equations.md requires: every number always drives the same decision.
// Returns false when no direction can be sampled (a grazing arrival exactly
// in the surface plane), which ends the path.
bool sample_bsdf(const Material& m, const Vec3& ng, const Vec3& wo, Real u_lobe, Real u1, Real u2,
                 TransportMode mode, BsdfSample* out);

}  // namespace ps
