#include "geometry/trace_batch.h"

#include <chrono>

namespace ps {

TraceStats trace_batch(const Bvh& bvh, const std::vector<Ray>& rays, std::vector<Hit>* out) {
  out->assign(rays.size(), Hit());
  TraceStats stats;
  stats.rays = rays.size();
  auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < rays.size(); ++i) {
    bool found = bvh.intersect(rays[i], &(*out)[i]);
    stats.hits += found ? 1 : 0;
  }
  auto stop = std::chrono::steady_clock::now();
  stats.trace_seconds = std::chrono::duration<double>(stop - start).count();
  return stats;
}

}  // namespace ps
