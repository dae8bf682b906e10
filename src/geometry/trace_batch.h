// Tracing a list of rays through the BVH, timed: the CLI's trace-rays
// command and bench_trace share it.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/bvh.h"
#include "geometry/hit.h"
#include "geometry/ray.h"

namespace ps {

struct TraceStats {
  size_t rays = 0;
  size_t hits = 0;
  double trace_seconds = 0;  // wall time (steady_clock) of the closest-hit queries
};

// Closest hit of every ray, in order, into *out (resized to rays.size());
// a miss leaves Hit() (found() false). The .hits file records are made from
// them in io/rays_hits.h.
TraceStats trace_batch(const Bvh& bvh, const std::vector<Ray>& rays, std::vector<Hit>* out);

}  // namespace ps
