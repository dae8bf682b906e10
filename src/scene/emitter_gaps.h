// The thin gap of SPPM's bias (notes/sppm_bias.md, "Thin gap"): a surface
// that an emitter's emitting side faces from closer than the gather radius.
// The gap's photons then land within R of hit points on the emitter's
// other side and on the surface's far side, which gather them through the
// emitter: a double-sided lamp 2 cm under a ceiling renders the lamp and
// its surroundings up to twice too bright, and R shrinks too slowly for
// any practical run to get below the gap. The test is one ray per
// emitting side of each emitting triangle, from its centre along its
// normal: as cheap as building the emitter table, and it names the case
// the bias notes measure. A gap is thin when it is narrower than R_0 and
// than the emitter itself (sqrt(2 A), the side of the square lamp two such
// triangles make): a surface farther away than the emitter is wide is seen
// around the emitter, so the photons it receives belong to hit points on
// it (a small image's R_0 can exceed a whole room, which is blur, not this
// leak).
#pragma once

#include <cstdint>
#include <limits>

#include "geometry/bvh.h"
#include "scene/emitters.h"
#include "scene/scene.h"

namespace ps {

struct EmitterGap {
  int32_t triangle = -1;  // the emitting triangle, -1: no surface faces any emitter
  bool back = false;      // the surface faces its back side (a double-sided emitter)
  double gap = std::numeric_limits<double>::infinity();  // metres to that surface
  double width = 0;       // sqrt(2 A) of the emitting triangle, metres
};

// The smallest gap over the table's emitters and their emitting sides
// whose gap is narrower than the emitter (gap < width); none: triangle -1.
EmitterGap nearest_emitter_gap(const Scene& scene, const EmitterTable& emitters, const Bvh& bvh);

// The warning line when gap.gap < R_0 (the first iteration's radius), else "".
std::string thin_gap_warning(const Scene& scene, const EmitterGap& gap, double R_0);

}  // namespace ps
