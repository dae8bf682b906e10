#include "scene/scene_summary.h"

#include <sstream>
#include <vector>

#include "scene/emitters.h"

namespace ps {
namespace {

const char* kind_name(MaterialKind kind) {
  switch (kind) {
    case MaterialKind::Diffuse: return "diffuse";
    case MaterialKind::Mirror: return "mirror";
    case MaterialKind::Glass: return "glass";
  }
  return "unknown";
}

std::string triple(double a, double b, double c) {
  std::ostringstream s;
  s << a << " " << b << " " << c;
  return s.str();
}

std::string triple(const Vec3& v) { return triple(v.x, v.y, v.z); }
std::string triple(const Rgb& c) { return triple(c.r, c.g, c.b); }

void describe_triangles(const Scene& scene, std::ostream& out) {
  size_t degenerate = 0;
  Vec3 lo(kInfinity, kInfinity, kInfinity), hi(-kInfinity, -kInfinity, -kInfinity);
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    if (scene.degenerate[t]) {
      ++degenerate;
      continue;
    }
    for (const Vec3& p : scene.triangles[t].p) lo = min(lo, p), hi = max(hi, p);
  }
  out << "triangles: " << scene.triangles.size() << "\n";
  out << "triangles traced: " << scene.triangles.size() - degenerate << "\n";
  out << "triangles degenerate: " << degenerate << "\n";
  if (degenerate == scene.triangles.size()) {
    out << "bounds: none\n";
  } else {
    out << "bounds min: " << triple(lo) << "\n";
    out << "bounds max: " << triple(hi) << "\n";
  }
  // glTF NORMAL: those primitives are smooth-shaded, the others flat.
  out << "shading normals: " << scene.meshes_with_normals.size() << " primitive"
      << (scene.meshes_with_normals.size() == 1 ? "" : "s") << " with NORMAL, the rest flat\n";
  for (const std::string& name : scene.meshes_with_normals) out << "normals: " << name << "\n";
}

void describe_materials(const Scene& scene, std::ostream& out) {
  std::vector<size_t> used(scene.materials.size(), 0);
  for (uint32_t m : scene.material_of) ++used[m];
  out << "materials: " << scene.materials.size() << "\n";
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    out << "material " << i << ": \"" << m.name << "\" " << kind_name(m.kind);
    if (m.kind == MaterialKind::Diffuse) out << ", albedo " << triple(m.albedo);
    if (m.kind == MaterialKind::Mirror) out << ", reflectance " << triple(m.albedo);
    if (m.kind == MaterialKind::Glass) out << ", ior " << m.ior;
    if (m.is_emitter()) out << ", emission " << triple(m.emission);
    out << ", " << (m.double_sided ? "double-sided" : "single-sided") << ", triangles " << used[i] << "\n";
  }
}

void describe_emitters(const Scene& scene, std::ostream& out) {
  EmitterTable table = build_emitter_table(scene);
  out << "emitting triangles: " << table.triangle.size() << "\n";
  out << "emitted power: " << table.total_power << "\n";
}

void describe_cameras(const Scene& scene, std::ostream& out) {
  out << "cameras: " << scene.cameras.size() << " perspective, " << scene.orthographic_cameras
      << " orthographic" << (scene.orthographic_cameras > 0 ? " (not supported)" : "") << "\n";
  for (size_t i = 0; i < scene.cameras.size(); ++i) {
    const Camera& c = scene.cameras[i];
    out << "camera " << i << ": \"" << c.name << "\", position " << triple(c.position) << ", forward "
        << triple(c.forward) << ", up " << triple(c.up) << ", yfov " << c.yfov * 180.0 / kPiD << " deg";
    if (c.aspect_ratio > 0)
      out << ", aspect ratio " << c.aspect_ratio << "\n";
    else
      out << ", aspect ratio from the image\n";
  }
}

}  // namespace

std::string describe_scene(const Scene& scene) {
  std::ostringstream out;
  out << "file: " << scene.path << "\n";
  describe_triangles(scene, out);
  describe_materials(scene, out);
  describe_emitters(scene, out);
  describe_cameras(scene, out);
  out << "warnings: " << scene.warnings.size() << "\n";
  for (const std::string& w : scene.warnings) out << "warning: " << w << "\n";
  return out.str();
}

}  // namespace ps
