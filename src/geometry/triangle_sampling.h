// Sampling a point on a triangle: the start of a photon path on an emitter
// (scene/emitters.h) and of the benchmarks' surface rays.
#pragma once

#include <cstdint>

#include "geometry/hit.h"
#include "geometry/triangle.h"

namespace ps {

// A point uniform by area on triangle `number` (barycentrics from u1 u2,
// math/sampling.h), filled like a ray hit at t = 0: position, error bound
// and front normal, so rays can be spawned from it (emitters, benchmarks).
Hit sample_point_on_triangle(const Triangle& tri, int32_t number, Real u1, Real u2);
// The same with the triangle's unit_normal computed beforehand (the
// emitter table keeps one per emitter): the same bits.
Hit sample_point_on_triangle(const Triangle& tri, const Vec3& unit_ng, int32_t number, Real u1, Real u2);

}  // namespace ps
