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

// The camera at one image size, as camera_ray needs it: tan(yfov / 2) and
// the aspect ratio taken once per image instead of once per ray (the same
// expressions, so the same bits).
struct CameraRaster {
  Vec3 position, forward, up, right;
  Real width = 1, height = 1;
  Real tan_half = 0, aspect = 1;
};

inline CameraRaster camera_raster(const Camera& cam, int width, int height) {
  CameraRaster r;
  r.position = cam.position;
  r.forward = cam.forward;
  r.up = cam.up;
  r.right = cam.right;
  r.width = Real(width);
  r.height = Real(height);
  r.tan_half = std::tan(cam.yfov * Real(0.5));
  r.aspect = Real(width) / Real(height);
  return r;
}

// Primary ray through the continuous image position (px, py), measured in
// pixels from the top-left corner of a width x height image (pixel (x, y)
// covers [x, x+1) x [y, y+1)). The image's own aspect ratio sets the
// horizontal extent; yfov the vertical one.
inline Ray camera_ray(const CameraRaster& c, Real px, Real py) {
  Real sx = (2 * px / c.width - 1) * c.tan_half * c.aspect;
  Real sy = (1 - 2 * py / c.height) * c.tan_half;
  Ray r;
  r.o = c.position;
  r.d = normalize(c.forward + c.right * sx + c.up * sy);
  return r;
}

// The same for one ray (tests, benchmarks): the raster made on the spot.
inline Ray camera_ray(const Camera& cam, int width, int height, Real px, Real py) {
  return camera_ray(camera_raster(cam, width, height), px, py);
}

}  // namespace ps
