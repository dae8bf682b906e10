// New rays leaving a surface: the origin is pushed off the surface along the
// geometric normal by the hit's error bound (pbrt 3.9.5), towards the side
// the new ray leaves on, then rounded away. Never a fixed epsilon along the ray.
// Inline: every path vertex spawns up to two rays, and a Ray a call returns
// through memory is read back by wider loads than its stores (a stall).
#pragma once

#include "geometry/hit.h"
#include "geometry/ray.h"

namespace ps {

// A shadow ray stops this fraction of its length short of the target
// (pbrt-v3's ShadowEpsilon): both ends are already pushed off their
// surfaces by the error bounds, and the remaining relative margin keeps the
// triangle the target lies on from counting as its own occluder even when
// the ray meets it at a grazing angle, where the offsets buy little along
// the ray. Relative, so it holds at every scene scale.
constexpr Real kShadowEpsilon = Real(1e-4);

// One coordinate of p + offset, itself rounded, stepped one more float
// away from the surface (the direction of its offset; none without one).
inline Real round_away(Real po, Real offset) {
  if (offset > 0) return next_up(po);
  if (offset < 0) return next_down(po);
  return po;
}

// p offset along +/- ng (the side of w) by the error bound p_error.
inline Vec3 offset_ray_origin(const Vec3& p, const Vec3& p_error, const Vec3& ng, const Vec3& w) {
  // Distance along ng that clears the error box of p (pbrt-v3 section 3.9.5).
  Real d = dot(abs(ng), p_error);
  Vec3 offset = d * ng;
  if (dot(w, ng) < 0) offset = -offset;
  Vec3 po = p + offset;
  return {round_away(po.x, offset.x), round_away(po.y, offset.y), round_away(po.z, offset.z)};
}

// Ray from a hit along unit direction d, tmin = 0, tmax = inf, written
// into *ray field by field: a path's loop reuses its ray this way, where
// `ray = spawn_ray(...)` made a temporary in memory and copied it with
// loads wider than the stores that had just made it (a stall every bounce).
inline void spawn_ray(const Hit& from, const Vec3& d, Ray* ray) {
  ray->o = offset_ray_origin(from.p, from.p_error, from.ng, d);
  ray->d = d;
  ray->tmin = 0;
  ray->tmax = kInfinity;
}

// The same, returned.
inline Ray spawn_ray(const Hit& from, const Vec3& d) {
  Ray ray;
  spawn_ray(from, d, &ray);
  return ray;
}

// Shadow ray from a hit towards point `to` on another surface (with its own
// normal and error bound): both ends offset, unit direction, tmax just short
// of the target so the target's own triangle is not counted as occluder.
inline Ray spawn_ray_to(const Hit& from, const Vec3& to, const Vec3& to_error, const Vec3& to_ng) {
  Vec3 o = offset_ray_origin(from.p, from.p_error, from.ng, to - from.p);
  Vec3 target = offset_ray_origin(to, to_error, to_ng, o - to);
  Vec3 d = target - o;
  Real distance = length(d);
  Ray ray;
  ray.o = o;
  ray.tmin = 0;
  if (!(distance > 0)) {
    // Both ends in one place: nothing lies between them. A zero-length
    // interval with a valid direction traces to "not occluded" (t = 0 is
    // never a hit).
    ray.d = from.ng;
    ray.tmax = 0;
    return ray;
  }
  ray.d = d / distance;
  ray.tmax = distance * (1 - kShadowEpsilon);
  return ray;
}

}  // namespace ps
