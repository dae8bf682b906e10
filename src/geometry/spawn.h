// New rays leaving a surface: the origin is pushed off the surface along the
// geometric normal by the hit's error bound (pbrt 3.9.5), towards the side
// the new ray leaves on, then rounded away. Never a fixed epsilon along the ray.
#pragma once

#include "geometry/hit.h"
#include "geometry/ray.h"

namespace ps {

// p offset along +/- ng (the side of w) by the error bound p_error.
Vec3 offset_ray_origin(const Vec3& p, const Vec3& p_error, const Vec3& ng, const Vec3& w);

// Ray from a hit along unit direction d, tmin = 0, tmax = inf.
Ray spawn_ray(const Hit& from, const Vec3& d);

// Shadow ray from a hit towards point `to` on another surface (with its own
// normal and error bound): both ends offset, unit direction, tmax just short
// of the target so the target's own triangle is not counted as occluder.
Ray spawn_ray_to(const Hit& from, const Vec3& to, const Vec3& to_error, const Vec3& to_ng);

}  // namespace ps
