#include "geometry/bvh_plain.h"

#include <cmath>

#include "geometry/aabb.h"

namespace ps {

namespace {

// Calls visit_leaf(node) for every leaf whose box the ray's [tmin, tmax]
// overlaps (pruned with kPruneMargin), depth first, first child first,
// until it returns true ("stop"). `tmax` may shrink during the walk: a
// node is tested against its value when the node is taken up. The order
// changes no answer (the tie rule), only the time.
template <class VisitLeaf>
void walk(const BvhTree& tree, const Ray& ray, const Real& tmax, VisitLeaf visit_leaf) {
  if (tree.nodes.empty()) return;
  const SlabRay slab(ray);
  const Real tmin = pruning_tmin(ray.tmin);
  // The build bounds the depth by kBvhStackSize (bvh_build.h); only second
  // children wait here.
  uint32_t waiting[kBvhStackSize];
  int size = 0;
  uint32_t current = 0;
  for (;;) {
    const BvhNode& node = tree.nodes[current];
    if (slab_test(node.bounds, slab, tmin, pruning_tmax(tmax))) {
      if (node.count == 0) {
        waiting[size++] = node.offset + 1;
        current = node.offset;
        continue;
      }
      if (visit_leaf(node)) return;
    }
    if (size == 0) return;
    current = waiting[--size];
  }
}

}  // namespace

bool intersect_binary_bvh(const BvhTree& tree, const std::vector<Triangle>& triangles, const Ray& ray, Hit* hit) {
  WatertightRay wr;
  if (!make_watertight_ray(ray, &wr)) return false;
  TriangleHit best;
  int32_t best_number = -1;
  Real tmax = ray.tmax;
  walk(tree, ray, tmax, [&](const BvhNode& leaf) {
    for (uint32_t i = leaf.offset; i < leaf.offset + leaf.count; ++i) {
      const int32_t number = int32_t(tree.triangles[i]);
      TriangleHit h;
      if (intersect_triangle(wr, ray.tmin, tmax, triangles[size_t(number)], &h) &&
          closer_hit(h, number, best, best_number)) {
        best = h;
        best_number = number;
        tmax = h.t;
      }
    }
    return false;
  });
  if (best_number < 0) return false;
  fill_hit(triangles[size_t(best_number)], best_number, best, hit);
  return true;
}

bool occluded_binary_bvh(const BvhTree& tree, const std::vector<Triangle>& triangles, const Ray& ray) {
  WatertightRay wr;
  if (!make_watertight_ray(ray, &wr)) return false;
  bool found = false;
  walk(tree, ray, ray.tmax, [&](const BvhNode& leaf) {
    for (uint32_t i = leaf.offset; i < leaf.offset + leaf.count; ++i) {
      TriangleHit h;
      if (intersect_triangle(wr, ray.tmin, ray.tmax, triangles[tree.triangles[i]], &h)) return found = true;
    }
    return false;
  });
  return found;
}

}  // namespace ps
