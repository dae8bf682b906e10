// glTF materials mapped to the models of scene/material.h (README,
// "Limitations"):
//   metallicFactor >= 0.5          -> Mirror, base colour as reflectance
//   else transmissionFactor >= 0.5 -> Glass, ior from KHR_materials_ior
//   else                           -> Diffuse, base colour as albedo
// and emission = emissiveFactor * KHR_materials_emissive_strength on any of
// them. Whatever this bends (rough or partial metal, partial transmission,
// thin-walled glass, textures, alpha, other extensions) is said in a warning;
// values no model can take (ior < 1, negative emission) are errors.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/material.h"

namespace ps {

// Approximations worth one warning per file, not one per material.
struct MaterialNotes {
  bool textures_ignored = false;
  bool thin_glass_as_solid = false;
  bool alpha_ignored = false;
  std::set<std::string> ignored_extensions;
};

// The model for glTF material `index` (which must exist). Appends its
// warnings, the once-per-file ones only the first time (tracked in notes).
Material map_material(const tinygltf::Model& model, int index, const std::string& path,
                      MaterialNotes& notes, std::vector<std::string>& warnings);

// What a primitive without a material gets. glTF's default material
// (section 3.9.6) is metallic 1, roughness 1: a rough white metal, which
// would render as a white mirror; a neutral grey diffuse is what a user
// who left the material out expects.
Material default_material();

}  // namespace ps
