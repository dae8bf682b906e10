// Pinhole perspective camera (glTF: looks down its local -Z, +Y up).
#pragma once

#include <cmath>
#include <string>

#include "geometry/ray.h"
#include "math/vec3.h"

namespace ps {

struct Camera {
  Vec3 position;
  Vec3 forward{0, 0, -1};  // unit, world space
  Vec3 up{0, 1, 0};        // unit, orthogonal to forward
  Vec3 right{1, 0, 0};     // unit, forward x up
  Real yfov = Real(0.8);   // vertical field of view, radians
  Real aspect_ratio = 0;   // from the file; 0: use the image's width / height
  std::string name;
};

// Primary ray through the continuous image position (px, py), measured in
// pixels from the top-left corner of a width x height image (pixel (x, y)
// covers [x, x+1) x [y, y+1)). The image's own aspect ratio sets the
// horizontal extent; yfov the vertical one.
inline Ray camera_ray(const Camera& cam, int width, int height, Real px, Real py) {
  Real tan_half = std::tan(cam.yfov * Real(0.5));
  Real aspect = Real(width) / Real(height);
  Real sx = (2 * px / Real(width) - 1) * tan_half * aspect;
  Real sy = (1 - 2 * py / Real(height)) * tan_half;
  Ray r;
  r.o = cam.position;
  r.d = normalize(cam.forward + cam.right * sx + cam.up * sy);
  return r;
}

}  // namespace ps
