// Pinhole perspective camera (glTF: looks down its local -Z, +Y up).
#pragma once

#include <string>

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

}  // namespace ps
