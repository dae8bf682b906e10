// A ray o + t d accepted on [tmin, tmax].
#pragma once

#include "math/vec3.h"

namespace ps {

struct Ray {
  Vec3 o;
  Vec3 d;
  Real tmin = 0;
  Real tmax = kInfinity;
};

}  // namespace ps
