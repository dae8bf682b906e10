#include "geometry/spawn.h"

namespace ps {

// A shadow ray stops this fraction of its length short of the target
// (pbrt-v3's ShadowEpsilon): both ends are already pushed off their
// surfaces by the error bounds, and the remaining relative margin keeps the
// triangle the target lies on from counting as its own occluder even when
// the ray meets it at a grazing angle, where the offsets buy little along
// the ray. Relative, so it holds at every scene scale.
constexpr Real kShadowEpsilon = Real(1e-4);

Vec3 offset_ray_origin(const Vec3& p, const Vec3& p_error, const Vec3& ng, const Vec3& w) {
  // Distance along ng that clears the error box of p (pbrt-v3 section 3.9.5).
  Real d = dot(abs(ng), p_error);
  Vec3 offset = d * ng;
  if (dot(w, ng) < 0) offset = -offset;
  Vec3 po = p + offset;
  // p + offset is itself rounded: step each coordinate one more float away
  // from the surface.
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > 0) {
      po[i] = next_up(po[i]);
    } else if (offset[i] < 0) {
      po[i] = next_down(po[i]);
    }
  }
  return po;
}

Ray spawn_ray(const Hit& from, const Vec3& d) {
  Ray ray;
  ray.o = offset_ray_origin(from.p, from.p_error, from.ng, d);
  ray.d = d;
  ray.tmin = 0;
  ray.tmax = kInfinity;
  return ray;
}

Ray spawn_ray_to(const Hit& from, const Vec3& to, const Vec3& to_error, const Vec3& to_ng) {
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
