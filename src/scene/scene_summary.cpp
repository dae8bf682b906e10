#include "scene/scene_summary.h"

#include <sstream>
#include <vector>

#include "scene/emitters.h"
#include "scene/scene_scale.h"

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

// Bytes of the UTF-8 character starting at text[i], 0 when it is not one
// (a stray continuation byte, a cut sequence, an overlong two-byte one).
size_t utf8_length(const std::string& text, size_t i) {
  const unsigned char c = (unsigned char)text[i];
  const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || i + n > text.size() || (n == 2 && c < 0xc2)) return 0;
  for (size_t k = 1; k < n; ++k)
    if (((unsigned char)text[i + k] & 0xc0) != 0x80) return 0;
  return n;
}

// Text from the file as it can be printed: control characters (ESC, BEL, CR,
// LF, ...), DEL, C1 controls (U+0080-U+009F, which some terminals obey too)
// and bytes that are not UTF-8 written C style, so that a name cannot
// colour, ring or forge a line of the terminal; inside quotes, the quote and
// the backslash too. Other UTF-8 stays as it is.
std::string printable(const std::string& text, bool in_quotes) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = (unsigned char)text[i];
    const size_t n = utf8_length(text, i);
    if (n == 2 && c == 0xc2 && (unsigned char)text[i + 1] < 0xa0) {  // U+0080-U+009F
      out += "\\u00";
      out += kHex[((unsigned char)text[i + 1] >> 4) & 0xf];
      out += kHex[(unsigned char)text[i + 1] & 0xf];
      i += 2;
      continue;
    }
    if (n > 1) {
      out.append(text, i, n);
      i += n;
      continue;
    }
    const char* named = c == '\n' ? "\\n" : c == '\r' ? "\\r" : c == '\t' ? "\\t" : nullptr;
    if (in_quotes && (c == '"' || c == '\\')) {
      out += '\\';
      out += char(c);
    } else if (named) {
      out += named;
    } else if (n == 0 || c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    } else {
      out += char(c);
    }
    ++i;
  }
  return out;
}

std::string quoted(const std::string& name) { return "\"" + printable(name, true) + "\""; }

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
    out << "material " << i << ": " << quoted(m.name) << " " << kind_name(m.kind);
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
    out << "camera " << i << ": " << quoted(c.name) << ", position " << triple(c.position) << ", forward "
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
  out << "file: " << printable(scene.path, false) << "\n";
  describe_triangles(scene, out);
  describe_materials(scene, out);
  describe_emitters(scene, out);
  describe_cameras(scene, out);
  // A scale beyond the range is a warning here: info reads what render refuses.
  std::vector<std::string> warnings = scene.warnings;
  const std::string scale = scene_scale_problem(scene);
  if (!scale.empty()) warnings.push_back(scale);
  out << "warnings: " << warnings.size() << "\n";
  for (const std::string& w : warnings) out << "warning: " << printable(w, false) << "\n";
  return out.str();
}

}  // namespace ps
