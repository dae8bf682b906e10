// The sizes at which photonshoot's float geometry renders right
// (notes/formats.md, "Scene scale", with the measurements). Scaled by a
// power of two, a scene's coordinates, R_0 and every relative error bound
// scale exactly, so its pixels must stay the same bits; they do, with every
// method, until float runs out: smaller, an emitter's |n|^2 and then the
// ray-triangle test's error bound fall to subnormals (pixels change, then
// the lamp's area is 0); larger, an emitter's |n|^2 overflows (area inf,
// NaN pixels), then the test's t (about L^3). The range below keeps a
// margin to the first scale that changed a pixel on the three scenes. An
// emitting triangle's own area is checked apart (scene/emitters.h).
#pragma once

#include <string>
#include <vector>

#include "geometry/ray.h"
#include "scene/scene.h"

namespace ps {

// No coordinate of a traced triangle, the camera or a traced ray's origin
// lies farther than this from the origin, in metres.
constexpr double kMaxCoordinate = 1e9;
// The traced triangles' bounding box is at least this long on its longest side.
constexpr double kMinSceneSize = 1e-8;

// "" when the scene's traced triangles lie within the range (or there is
// none), else the problem in one sentence, without the file's name.
std::string scene_scale_problem(const Scene& scene);

// Throws InputError("<path>: <problem>") for a scene_scale_problem.
void check_scene_scale(const Scene& scene);

// "" when no coordinate of `p` lies farther than kMaxCoordinate from the
// origin, else the problem, `what` ("camera 0's position") its subject.
std::string coordinate_problem(const std::string& what, const Vec3& p);

// Throws InputError("<rays_path>: ray i's origin ...") for the first ray
// whose origin has a coordinate_problem.
void check_ray_origins(const std::vector<Ray>& rays, const std::string& rays_path);

}  // namespace ps
