// Bounding volume hierarchy over a scene's triangles (hand-written, pbrt
// style): binned SAH build, then a flattened node array in depth-first
// order (the near/first child follows its parent, the second child is
// found by offset), traversed with a small fixed stack, nearer child first,
// with the ray's precomputed inverse direction. Degenerate triangles are
// left out; every other triangle keeps its scene number in the hits.
//
// Left out are the triangles flagged in Scene::degenerate and those whose
// float normal is zero or not finite (no unit normal; has_unit_normal in
// geometry/triangle_intersect.h). Of two hits at the same t (a shared edge,
// coincident triangles) the lower triangle number wins, so the BVH and the
// brute force return the same hit bit for bit whatever the visiting order.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/hit.h"
#include "geometry/ray.h"
#include "scene/scene.h"

namespace ps {


class Bvh {
 public:
  // Builds over the scene's non-degenerate triangles. The scene must
  // outlive the Bvh (positions are copied; numbering refers to it).
  explicit Bvh(const Scene& scene);
  ~Bvh();
  Bvh(Bvh&&) noexcept;
  Bvh& operator=(Bvh&&) noexcept;

  // Closest hit with ray.tmin <= t <= ray.tmax; fills *hit (position,
  // error bound, unit geometric normal) and returns true, or returns false.
  bool intersect(const Ray& ray, Hit* hit) const;

  // Any hit with ray.tmin <= t <= ray.tmax (shadow rays: stops at the first).
  bool occluded(const Ray& ray) const;

  size_t node_count() const;
  size_t triangle_count() const;  // triangles in the tree (degenerate ones excluded)

 private:
  struct Impl;
  Impl* impl_ = nullptr;
};

// The same queries by testing every triangle: the tests' independent check.
bool intersect_brute_force(const Scene& scene, const Ray& ray, Hit* hit);
bool occluded_brute_force(const Scene& scene, const Ray& ray);

}  // namespace ps
