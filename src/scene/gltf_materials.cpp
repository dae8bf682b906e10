#include "scene/gltf_materials.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "scene/gltf_error.h"

namespace ps {
namespace {

const char* const kEmissiveStrength = "KHR_materials_emissive_strength";
const char* const kTransmission = "KHR_materials_transmission";
const char* const kIor = "KHR_materials_ior";
const char* const kVolume = "KHR_materials_volume";
const char* const kSpecular = "KHR_materials_specular";

// Read (emissive strength, transmission, ior) or accepted as harmless
// (volume: its thickness only matters for thin-walled rendering; specular:
// Blender's glTF exporter writes it on every diffuse material).
bool is_handled_extension(const std::string& name) {
  return name == kEmissiveStrength || name == kTransmission || name == kIor || name == kVolume ||
         name == kSpecular;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string format_triple(double a, double b, double c) {
  return "(" + format_number(a) + ", " + format_number(b) + ", " + format_number(c) + ")";
}

// What one material's mapping needs to name it in messages.
struct MaterialSource {
  const tinygltf::Material& gltf;
  std::string label;  // "material 3 \"Glass\""
  const std::string& path;
  std::vector<std::string>& warnings;

  void warn(const std::string& text) const { warnings.push_back(label + ": " + text); }
  InputError error(const std::string& text) const { return gltf_error(path, label + ": " + text); }
};

// A number property of one of the material's extensions; `fallback` when
// the extension or the property is absent (the extension's default).
double extension_number(const MaterialSource& src, const char* extension, const char* property,
                        double fallback) {
  auto it = src.gltf.extensions.find(extension);
  if (it == src.gltf.extensions.end()) return fallback;
  const tinygltf::Value& object = it->second;
  if (!object.IsObject()) throw src.error(std::string(extension) + " is not an object");
  if (!object.Has(property)) return fallback;
  const tinygltf::Value& value = object.Get(property);
  if (!value.IsNumber())
    throw src.error(std::string(extension) + "." + property + " is not a number");
  return value.GetNumberAsDouble();
}

// A factor the glTF schema limits to [0, 1]; outside it no mapping means
// anything, so it is refused.
double unit_factor(const MaterialSource& src, const char* name, double v) {
  if (!(v >= 0 && v <= 1)) throw src.error(std::string(name) + " " + format_number(v) + " is outside [0, 1]");
  return v;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool uses_texture(const tinygltf::Material& m) {
  const auto& pbr = m.pbrMetallicRoughness;
  if (pbr.baseColorTexture.index >= 0 || pbr.metallicRoughnessTexture.index >= 0 ||
      m.normalTexture.index >= 0 || m.occlusionTexture.index >= 0 || m.emissiveTexture.index >= 0)
    return true;
  // Extension textures (transmissionTexture, specularColorTexture, ...).
  for (const auto& extension : m.extensions)
    for (const std::string& key : extension.second.Keys())
      if (ends_with(key, "Texture")) return true;
  return false;
}

void warn_once(bool& said, const std::string& text, std::vector<std::string>& warnings) {
  if (said) return;
  said = true;
  warnings.push_back(text);
}

void note_file_level_approximations(const tinygltf::Material& m, MaterialNotes& notes,
                                    std::vector<std::string>& warnings) {
  if (uses_texture(m))
    warn_once(notes.textures_ignored, "textures are ignored: materials use their constant factors",
              warnings);
  if (m.alphaMode != "OPAQUE")
    warn_once(notes.alpha_ignored, "alphaMode " + m.alphaMode + " is ignored: every material is opaque",
              warnings);
  for (const auto& extension : m.extensions) {
    if (is_handled_extension(extension.first)) continue;
    if (notes.ignored_extensions.insert(extension.first).second)
      warnings.push_back("material extension " + extension.first + " is ignored");
  }
}

// baseColorFactor rgb (alpha ignored: materials are opaque), clamped into
// [0, 1] because an albedo or reflectance above 1 would create energy.
Rgb base_colour(const MaterialSource& src) {
  const std::vector<double>& f = src.gltf.pbrMetallicRoughness.baseColorFactor;
  if (f.size() < 3) throw src.error("baseColorFactor has fewer than 3 components");
  if (!std::isfinite(f[0]) || !std::isfinite(f[1]) || !std::isfinite(f[2]))
    throw src.error("baseColorFactor is not finite");
  Rgb c(std::clamp(f[0], 0.0, 1.0), std::clamp(f[1], 0.0, 1.0), std::clamp(f[2], 0.0, 1.0));
  if (!(c == Rgb(f[0], f[1], f[2])))
    src.warn("baseColorFactor " + format_triple(f[0], f[1], f[2]) + " clamped to [0, 1]");
  return c;
}

// Radiance L_e = emissiveFactor * emissiveStrength (only the product is
// meaningful: exporters split it between the two as they like).
Rgb emission(const MaterialSource& src) {
  const std::vector<double>& f = src.gltf.emissiveFactor;
  if (f.size() != 3) throw src.error("emissiveFactor does not have 3 components");
  for (double v : f)
    if (!(std::isfinite(v) && v >= 0))
      throw src.error("emissiveFactor " + format_triple(f[0], f[1], f[2]) +
                      " must be finite and non-negative");
  double strength = extension_number(src, kEmissiveStrength, "emissiveStrength", 1.0);
  if (!(std::isfinite(strength) && strength >= 0))
    throw src.error("emissiveStrength " + format_number(strength) + " must be finite and non-negative");
  // Radiance is carried in floats on its way to the image (Real, the EXR).
  Rgb radiance = Rgb(f[0], f[1], f[2]) * strength;
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  if (!(radiance.r <= kFloatMax && radiance.g <= kFloatMax && radiance.b <= kFloatMax))
    throw src.error("emissiveFactor " + format_triple(f[0], f[1], f[2]) + " x emissiveStrength " +
                    format_number(strength) + " = " + format_triple(radiance.r, radiance.g, radiance.b) +
                    " overflows a float");
  return radiance;
}

// Glass: KHR_materials_ior's ior (default 1.5). Without KHR_materials_volume
// the glTF spec makes the surface thin-walled; we refract into the mesh.
Material glass(const MaterialSource& src, double transmission, MaterialNotes& notes) {
  Material m;
  m.kind = MaterialKind::Glass;
  double ior = extension_number(src, kIor, "ior", 1.5);
  if (!(std::isfinite(ior) && ior >= 1))
    throw src.error("ior " + format_number(ior) + " must be finite and at least 1");
  m.ior = Real(ior);
  if (transmission < 1)
    src.warn("transmissionFactor " + format_number(transmission) + " rendered as full transmission");
  if (src.gltf.extensions.count(kVolume) == 0)
    warn_once(notes.thin_glass_as_solid,
              "glass without KHR_materials_volume is thin-walled by the glTF spec; "
              "it is rendered as solid glass refracting into the mesh",
              src.warnings);
  return m;
}

}  // namespace

Material map_material(const tinygltf::Model& model, int index, const std::string& path,
                      MaterialNotes& notes, std::vector<std::string>& warnings) {
  const tinygltf::Material& gm = model.materials[size_t(index)];
  std::string label = "material " + std::to_string(index);
  if (!gm.name.empty()) label += " \"" + gm.name + "\"";
  MaterialSource src{gm, label, path, warnings};
  note_file_level_approximations(gm, notes, warnings);

  // tinygltf keeps the spec's defaults (metallic 1, roughness 1) when the
  // file omits them: a bare baseColorFactor is a rough metal.
  double metallic = unit_factor(src, "metallicFactor", gm.pbrMetallicRoughness.metallicFactor);
  double roughness = unit_factor(src, "roughnessFactor", gm.pbrMetallicRoughness.roughnessFactor);
  double transmission =
      unit_factor(src, "transmissionFactor", extension_number(src, kTransmission, "transmissionFactor", 0.0));

  Material m;
  if (metallic >= 0.5) {
    // Metal wins over transmission: the glTF BRDF transmits only through
    // its dielectric part.
    m.kind = MaterialKind::Mirror;
    m.albedo = base_colour(src);
    if (roughness > 0)
      src.warn("rough metal rendered as a perfect mirror (roughnessFactor " + format_number(roughness) + ")");
    if (metallic < 1)
      src.warn("metallicFactor " + format_number(metallic) + " rendered as a perfect mirror");
    if (transmission > 0) src.warn("transmission ignored on a metal");
  } else {
    if (metallic > 0)
      src.warn("metallicFactor " + format_number(metallic) + " below 0.5 rendered as diffuse");
    if (transmission >= 0.5) {
      m = glass(src, transmission, notes);
    } else {
      m.kind = MaterialKind::Diffuse;
      m.albedo = base_colour(src);
      if (transmission > 0)
        src.warn("transmissionFactor " + format_number(transmission) + " below 0.5 ignored (rendered as diffuse)");
    }
  }
  m.emission = emission(src);
  m.double_sided = gm.doubleSided;
  m.name = gm.name.empty() ? label : gm.name;
  return m;
}

Material default_material() {
  Material m;
  m.kind = MaterialKind::Diffuse;
  m.albedo = Rgb(0.8);
  m.name = "default";
  return m;
}

}  // namespace ps
