#include "scene/scene_scale.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/error.h"

namespace ps {
namespace {

const char* const kWhere = "photonshoot's float geometry renders right (notes/formats.md, \"Scene scale\")";

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// The coordinate of p farthest from the origin, with its sign.
double farthest_coordinate(const Vec3& p) {
  double far = p.x;
  for (double c : {double(p.y), double(p.z)})
    if (std::abs(c) > std::abs(far)) far = c;
  return far;
}

}  // namespace

std::string scene_scale_problem(const Scene& scene) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  bool any = false;
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    if (scene.degenerate[t]) continue;
    any = true;
    for (const Vec3& p : scene.triangles[t].p)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], double(p[a])), hi[a] = std::max(hi[a], double(p[a]));
  }
  if (!any) return "";
  double reach = 0, size = 0;
  for (int a = 0; a < 3; ++a) {
    reach = std::max(reach, std::max(std::abs(lo[a]), std::abs(hi[a])));
    size = std::max(size, hi[a] - lo[a]);
  }
  if (reach > kMaxCoordinate)
    return "the scene's coordinates reach " + number(reach) + " m, more than the " + number(kMaxCoordinate) +
           " m " + kWhere + "; scale the scene down or move it to the origin";
  if (size < kMinSceneSize)
    return "the scene's triangles span only " + number(size) + " m, less than the " + number(kMinSceneSize) +
           " m " + kWhere + "; scale the scene up";
  return "";
}

void check_scene_scale(const Scene& scene) {
  const std::string problem = scene_scale_problem(scene);
  if (!problem.empty()) throw InputError(scene.path + ": " + problem);
}

std::string coordinate_problem(const std::string& what, const Vec3& p) {
  const double far = farthest_coordinate(p);
  if (std::abs(far) <= kMaxCoordinate) return "";
  return what + " has a coordinate of " + number(far) + " m, more than the " + number(kMaxCoordinate) + " m " +
         kWhere;
}

void check_ray_origins(const std::vector<Ray>& rays, const std::string& rays_path) {
  for (size_t i = 0; i < rays.size(); ++i) {
    const std::string problem = coordinate_problem("ray " + std::to_string(i) + "'s origin", rays[i].o);
    if (!problem.empty()) throw InputError(rays_path + ": " + problem);
  }
}

}  // namespace ps
