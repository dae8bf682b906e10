#include "scene/emitter_gaps.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "geometry/spawn.h"
#include "geometry/triangle_intersect.h"
#include "util/one_line.h"

namespace ps {

EmitterGap nearest_emitter_gap(const Scene& scene, const EmitterTable& emitters, const Bvh& bvh) {
  EmitterGap nearest;
  for (size_t e = 0; e < emitters.triangle.size(); ++e) {
    const int32_t t = emitters.triangle[e];
    const Triangle& tri = scene.triangles[size_t(t)];
    Hit centre;
    TriangleHit at_centre;
    at_centre.b0 = at_centre.b1 = at_centre.b2 = Real(1) / Real(3);
    fill_hit(tri, emitters.normal[e], t, at_centre, &centre);
    const double width = std::sqrt(2 * emitters.area[e]);
    const int sides = emitting_sides(scene.material(t));
    for (int side = 0; side < sides; ++side) {
      const Vec3 d = side == 0 ? centre.ng : -centre.ng;
      Hit hit;
      if (!bvh.intersect(spawn_ray(centre, d), &hit)) continue;
      const double gap = double(hit.t);
      if (gap < width && gap < nearest.gap) nearest = EmitterGap{t, side == 1, gap, width};
    }
  }
  return nearest;
}

std::string thin_gap_warning(const Scene& scene, const EmitterGap& gap, double R_0) {
  if (gap.triangle < 0 || !(gap.gap < R_0)) return "";
  char text[240];
  std::snprintf(text, sizeof text,
                ") faces a surface %.3g m away on its %s side, closer than R_0 = %.3g m: SPPM leaks that gap's light "
                "through it, too bright around it (notes/sppm_bias.md, \"Thin gap\"); --radius below %.3g or pt avoid it",
                gap.gap, gap.back ? "back" : "front", R_0, gap.gap);
  return "emitter \"" + one_line(scene.material(gap.triangle).name, 60) + "\" (triangle " + std::to_string(gap.triangle) +
         text;
}

}  // namespace ps
