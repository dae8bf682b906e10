// The three surface models the scenes need, plus emission (notes/design.md).
// Anything else in a glTF file is mapped to the nearest of these with a
// warning by the reader (README, "Limitations").
#pragma once

#include "math/real.h"
#include "math/rgb.h"

#include <string>

namespace ps {

enum class MaterialKind { Diffuse, Mirror, Glass };

struct Material {
  MaterialKind kind = MaterialKind::Diffuse;
  Rgb albedo{0.8};   // diffuse: Lambertian albedo rho; mirror: reflectance; glass: unused
  Real ior = Real(1.5);  // glass only: index of refraction inside the mesh
  Rgb emission;      // radiance L_e leaving the front side (black: not an emitter)
  bool double_sided = false;  // emitters: also emit from the back side
  std::string name;

  bool is_emitter() const { return !emission.is_black(); }
  bool is_specular() const { return kind != MaterialKind::Diffuse; }
};

}  // namespace ps
