// Scattering at a surface for the three materials (scene/material.h):
// Lambertian diffuse, perfect mirror, smooth dielectric. A `switch`, no
// class hierarchy. Shared by the path tracer, the SPPM eye pass and the
// photon pass, so every method scatters identically.
//
// Conventions: ng is the unit geometric normal (front side = winding), ns
// the unit shading normal (geometry/shading_normal.h; ns == ng on a flat
// triangle), wo the unit direction back along the arriving ray (towards
// the previous vertex), wi the sampled unit direction of the next ray.
// Diffuse and mirror surfaces scatter on both sides (walls are
// single-sided geometry); glass is entered from its front side.
//
// Shading normals (notes/design.md, "Shading normals"): ng decides the
// side (reflection stays on wo's side of ng, refraction crosses it: no
// light through a surface); ns gives the cosines, the mirror and Snell
// directions and Fresnel. A specular direction about ns that lands on the
// wrong side of ng is recomputed about ng (no black facets at grazing
// views); a diffuse direction on the wrong side of ng has f = 0.
#pragma once

#include <algorithm>

#include "math/rgb.h"
#include "math/vec3.h"
#include "render/shading_correction.h"
#include "scene/material.h"

namespace ps {

// Radiance: paths traced from the camera (path tracer, eye pass).
// Importance: paths traced from the lights (photons). Only refraction
// differs: radiance is scaled by (eta_o / eta_i)^2 across an interface
// (Veach 1997, section 5.2), photon flux is not.
enum class TransportMode { Radiance, Importance };

struct BsdfSample {
  Vec3 wi;
  Rgb weight;        // f * |cos(wi, ns)| / pdf: the throughput multiplier (photons: times the adjoint correction)
  Vec3 ns;           // the shading normal the event used, on wo's side (ng where it fell back)
  double pdf = 0;    // solid-angle density; for specular lobes, the lobe's discrete probability
  bool specular = false;
};

// Lambertian BRDF value rho / pi (Eq. (3)'s f_r for a diffuse hit point).
inline Rgb diffuse_brdf(const Material& m) { return m.albedo / kPiD; }

// The cosine a diffuse surface weighs light arriving along wi with, seen
// from wo: max(0, wi . ns') when wi is on wo's side of ng, else 0 (ns'
// turned to that side). Next-event estimation multiplies f by it.
// Inline: next-event estimation asks it at every diffuse hit.
inline double diffuse_cosine(const Vec3& ng, const Vec3& ns, const Vec3& wo, const Vec3& wi) {
  OrientedNormals o = orient_normals(ng, ns, wo);
  if (!(o.ns == o.ng) && !(dot(wi, o.ng) > 0)) return 0.0;  // light from behind the surface
  return std::max(0.0, double(dot(wi, o.ns)));
}

// Unpolarized Fresnel reflectance of a smooth dielectric interface;
// cos_i > 0 on the side of index eta_i. Returns 1 on total internal reflection.
double fresnel_dielectric(double cos_i, double eta_i, double eta_t);

// Mirror reflection of w about n.
inline Vec3 reflect(const Vec3& w, const Vec3& n) { return n * (2 * dot(w, n)) - w; }

// Samples the next direction from three uniform numbers (u_lobe picks the
// glass lobe; u1 u2 the diffuse direction), as the fixed photon-path layout
// of notes/equations.md requires: every number always drives the same decision.
// Returns false when no direction can be sampled (a grazing arrival exactly
// in the surface plane, a diffuse direction below ng), which ends the path.
//
// Diffuse, Radiance: cosine about ns' (the eye path's cosine). Diffuse,
// Importance: cosine about ng', weight rho |wi . ns'| / |wi . ng'|, and 0
// (false) when the photon arrives below ns' (wo . ns' <= 0): the adjoint of
// the Radiance kernel rho/pi max(0, wi . ns') (notes/equations.md); the
// caller multiplies by adjoint_shading_correction with out->ns. With
// ns == ng both modes sample exactly as without shading normals.
bool sample_bsdf(const Material& m, const Vec3& ng, const Vec3& ns, const Vec3& wo, Real u_lobe, Real u1,
                 Real u2, TransportMode mode, BsdfSample* out);

}  // namespace ps
