// The two normals of a surface hit and the factors they bring into light
// transport (notes/equations.md, "Shading normals: the adjoint
// correction"; notes/design.md, "Shading normals").
//
// ng: unit geometric normal (the triangle's plane); ns: unit shading normal
// (interpolated vertex normals). Every direction points away from the hit.
#pragma once

#include "math/vec3.h"

namespace ps {

// ng and ns turned to the side of w: ng' = face_forward(ng, w) is the side
// w lies on; ns' = ns turned to ng' (vertex normals may be wound against
// the triangle). With ns == ng both are ng' bit for bit.
struct OrientedNormals {
  Vec3 ng;
  Vec3 ns;
};
// Inline: every diffuse hit of every eye path orients its normals twice.
inline OrientedNormals orient_normals(const Vec3& ng, const Vec3& ns, const Vec3& w) {
  Vec3 g = face_forward(ng, w);
  return OrientedNormals{g, face_forward(ns, g)};
}

// Veach's adjoint correction for a photon scattered at a surface with
// shading normals (Veach 1997, section 5.3):
//   |w_o . n_s| |w_i . n_g| / (|w_o . n_g| |w_i . n_s|),
// w_o back along the arriving photon, w_i the sampled new direction. A
// photon's throughput is multiplied by it at every scattering; an eye
// path's is not. 0 when a denominator is 0 (a direction in the geometric
// plane or on the shading horizon: a set of measure zero, whose photon ends).
// Exactly 1 when ns == ng.
double adjoint_shading_correction(const Vec3& wo, const Vec3& wi, const Vec3& ns, const Vec3& ng);

// max(0, w . n_s) / |w . n_g|: converts flux per geometric area arriving
// along w into the shading cosine of the BSDF. It weighs a photon at a hit
// point (Eq. (3)'s f_r, render to the eye side: n_s and n_g turned there);
// 0 when w lies in the geometric plane. Exactly 1 when ns == ng and w is on ng's side.
double shading_cosine_ratio(const Vec3& w, const Vec3& ns, const Vec3& ng);

}  // namespace ps
