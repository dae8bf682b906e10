// A seeded fuzz test of the inputs: the project's scenes and Khronos'
// sparse-accessor sample as .gltf and as .glb (made here, the buffer in the
// BIN chunk), a .rays file and EXR images of every compression, mutated by
// byte changes, truncations, and JSON values swapped for huge, negative,
// NaN, wrong-typed and deeply nested ones, for another value of the file,
// for the values issue 26 found wrong (scales of 1e-19 and 1e13, an
// emission of 5e-324, a yfov that is pi as a float), or members given
// twice, a matrix beside TRS, a skin that does not exist. Every case must
// be read (and then render finite pixels, or trace rays to sane hits) or
// be refused with an InputError or RunError of one line; a crash, a hang,
// another exception or a non-finite pixel fails. A smaller set goes
// through the program itself: exit 0, 1 or 2, never a signal, at most one
// line on stderr that is not a warning. It runs in `make asan-inputs` (CI)
// in seconds.
//
// Case k draws from PCG32 (math/rng.h) with seed kSeed and stream k, so
// every case is reproducible alone; a failure names its case, and the
// case being run is kept in the scratch directory (current.* and
// current.txt), so a crash can be replayed with `photonshoot info`.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <ImfHeader.h>
#include <ImfRgbaFile.h>
#include <ImfStringAttribute.h>

#include "cli_runner.h"
#include "cli_stderr.h"
#include "geometry/bvh.h"
#include "gltf_test_files.h"
#include "image/exr_io.h"
#include "io/rays_hits.h"
#include "math/rng.h"
#include "render/eyelight.h"
#include "render/pt/path_tracer.h"
#include "scene/emitters.h"
#include "scene/gltf_reader.h"
#include "util/error.h"
#include "util/one_line.h"

namespace ps {
namespace {

using testing::line_count;
using testing::make_glb;
using testing::read_file_bytes;
using testing::run_for_stderr;
using testing::scratch_dir;
using testing::source_path;
using testing::split_data_uri;
using testing::write_file_bytes;

constexpr uint64_t kSeed = 0x5eed10;
const char* const kScenes[] = {"cornell", "darkroom", "door"};

// Mutations ---------------------------------------------------------------

uint32_t below(Rng& rng, size_t n) { return n == 0 ? 0 : uint32_t(rng.next_u32() % uint32_t(n)); }

std::string nested(size_t depth) { return std::string(depth, '[') + "1" + std::string(depth, ']'); }

// What a JSON value is swapped for: beyond float and int, negative, NaN
// (not JSON at all), other types, nested around the depth limit of 64.
std::string special_value(Rng& rng) {
  static const char* const values[] = {
      "1e39", "3.4028235e38", "1e308", "1e400", "-1e400", "4294967296", "2147483648", "2147483647",
      "18446744073709551616", "9223372036854775807", "67108864", "-1", "-2147483649", "-1e39", "-0", "0",
      "1e-320", "NaN", "nan", "\"NaN\"", "Infinity", "\"x\"", "\"\"", "true", "false", "null", "[]", "{}",
      "[1,2]", "{\"a\":1}", "0.5", "[-1]", "[1e39,1e39,1e39]", "{\"emissiveStrength\":1e39}",
      // issue 26: float's range (scales, emission, yfov as float)
      "1e-19", "1e-12", "1e13", "5e-324", "3.14159263", "1e-46", "[5e-324,0,0]", "[1e-19,1e-19,1e-19]",
      "[1e13,1e13,1e13]", "[1e-12,1e-12,1e-12]"};
  size_t n = sizeof values / sizeof values[0];
  uint32_t pick = below(rng, n + 3);
  if (pick < n) return values[pick];
  static const size_t depths[] = {40, 70, 20000};
  return nested(depths[pick - n]);
}

// A value in a JSON text: [start, end), and the member name before it
// ("" for an array element).
struct Span {
  size_t start, end;
  std::string key;
};

// Every value in a JSON text (members' values and array elements, at any
// depth), found without parsing: strings are skipped, brackets matched.
std::vector<Span> value_spans(const std::string& t) {
  auto skip_string = [&](size_t i) {  // i at the opening quote; returns past the closing one
    for (++i; i < t.size(); ++i) {
      if (t[i] == '\\') ++i;
      else if (t[i] == '"') return i + 1;
    }
    return t.size();
  };
  auto value_end = [&](size_t i) {
    if (t[i] == '"') return skip_string(i);
    if (t[i] == '[' || t[i] == '{') {
      int depth = 0;
      for (; i < t.size(); ++i) {
        if (t[i] == '"') {
          i = skip_string(i) - 1;
          continue;
        }
        if (t[i] == '[' || t[i] == '{') ++depth;
        if ((t[i] == ']' || t[i] == '}') && --depth == 0) return i + 1;
      }
      return t.size();
    }
    while (i < t.size() && t[i] != ',' && t[i] != ']' && t[i] != '}' && !std::isspace((unsigned char)t[i])) ++i;
    return i;
  };
  std::vector<Span> spans;
  std::vector<char> open;  // the containers around position i
  std::string key;         // the last string read: a member name when ':' follows
  for (size_t i = 0; i < t.size(); ++i) {
    char c = t[i];
    if (c == '"') {
      size_t end = skip_string(i);
      key = t.substr(i + 1, end - i - 2 < t.size() ? end - i - 2 : 0);
      i = end - 1;
      continue;
    }
    bool member = c == ':';
    bool element = c == '[' || (c == ',' && !open.empty() && open.back() == '[');
    if (c == '[' || c == '{') open.push_back(c);
    if ((c == ']' || c == '}') && !open.empty()) open.pop_back();
    if (!member && !element) continue;
    size_t v = i + 1;
    while (v < t.size() && std::isspace((unsigned char)t[v])) ++v;
    if (v < t.size() && t[v] != ']') spans.push_back({v, value_end(v), member ? key : ""});
  }
  return spans;
}

// The member names the reader acts on: their values are swapped most.
bool read_by_the_reader(const std::string& key) {
  static const char* const keys[] = {
      "byteOffset", "byteStride", "byteLength", "count", "bufferView", "buffer", "componentType", "type",
      "indices", "material", "mode", "mesh", "camera", "children", "nodes", "scene", "attributes", "POSITION",
      "emissiveFactor", "emissiveStrength", "baseColorFactor", "metallicFactor", "roughnessFactor", "ior",
      "transmissionFactor", "doubleSided", "yfov", "aspectRatio", "znear", "zfar", "matrix", "translation",
      "rotation", "scale", "extensions", "extensionsUsed", "extensionsRequired", "uri", "sparse", "primitives"};
  for (const char* k : keys)
    if (key == k) return true;
  return false;
}

// A truncation or a few bytes changed.
std::string mutate_bytes(const std::string& bytes, Rng& rng, std::string& what) {
  std::string b = bytes;
  if (below(rng, 4) == 0) {
    size_t at = below(rng, b.size());
    what = "cut at byte " + std::to_string(at);
    return b.substr(0, at);
  }
  uint32_t n = 1 + below(rng, 4);
  what = std::to_string(n) + " byte(s) changed:";
  for (uint32_t k = 0; k < n; ++k) {
    size_t at = below(rng, b.size());
    b[at] = char(rng.next_u32() & 0xff);
    what += " " + std::to_string(at);
  }
  return b;
}

// One mutation of a JSON text; `what` says which, to reproduce it.
std::string mutate_json(const std::string& text, Rng& rng, std::string& what) {
  std::string t = text;
  uint32_t kind = below(rng, 14);
  if (kind <= 2) return mutate_bytes(t, rng, what);  // in the base64 too: random floats and indices
  std::vector<Span> spans = value_spans(t);
  std::string by = special_value(rng);
  if (kind == 12) {  // a member given twice: its name again before it, with another value
    std::vector<Span> members;
    for (const Span& sp : spans)
      if (!sp.key.empty()) members.push_back(sp);
    const Span m = members[below(rng, members.size())];
    const size_t at = t.rfind('"', t.rfind('"', t.rfind(':', m.start) - 1) - 1);  // the name's opening quote
    what = "\"" + m.key + "\" given twice at byte " + std::to_string(at) + ", first as " + by.substr(0, 40);
    return t.insert(at, "\"" + m.key + "\":" + by + ",");
  }
  if (kind == 13) {  // a member the MUST rules or the float ranges concern, in some object
    static const char* const members[] = {
        "\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]", "\"skin\":0", "\"scale\":[1e-19,1e-19,1e-19]",
        "\"scale\":[1e13,1e13,1e13]", "\"scale\":[1e-12,1e-12,1e-12]", "\"translation\":[1e13,0,0]"};
    std::vector<size_t> objects;
    for (const Span& sp : spans)
      if (t[sp.start] == '{') objects.push_back(sp.start + 1);
    const size_t at = objects[below(rng, objects.size())];
    const std::string member = members[below(rng, sizeof members / sizeof members[0])];
    const size_t next = t.find_first_not_of(" \t\r\n", at);
    what = "inserted at byte " + std::to_string(at) + ": " + member;
    return t.insert(at, member + (next != std::string::npos && t[next] == '}' ? "" : ","));
  }
  if (kind >= 10) {  // a new member in some object: extras or an extension, with that value
    std::vector<size_t> objects;
    for (const Span& s : spans)
      if (t[s.start] == '{') objects.push_back(s.start + 1);
    size_t at = objects[below(rng, objects.size())];
    size_t next = t.find_first_not_of(" \t\r\n", at);
    std::string member = kind == 10 ? "\"extras\":" + by : "\"extensions\":{\"KHR_materials_emissive_strength\":" + by + "}";
    what = "inserted at byte " + std::to_string(at) + ": " + (member.size() > 60 ? member.substr(0, 60) + "..." : member);
    return t.insert(at, member + (next != std::string::npos && t[next] == '}' ? "" : ","));
  }
  std::vector<Span> chosen;
  if (kind >= 6 && kind <= 8) {
    for (const Span& s : spans)
      if (read_by_the_reader(s.key)) chosen.push_back(s);
  }
  if (chosen.empty()) chosen = spans;
  Span target = chosen[below(rng, chosen.size())];
  if (kind == 9) {  // another value of the file, in the wrong place
    Span other = spans[below(rng, spans.size())];
    by = t.substr(other.start, other.end - other.start);
  }
  what = (target.key.empty() ? std::string("element") : "\"" + target.key + "\"") + " at bytes " +
         std::to_string(target.start) + ".." + std::to_string(target.end) + " -> " +
         (by.size() > 40 ? by.substr(0, 40) + "... (" + std::to_string(by.size()) + " chars)" : by);
  return t.replace(target.start, target.end - target.start, by);
}

// The sources -------------------------------------------------------------

struct Source {
  std::string name;  // "cornell.gltf", "cornell.glb"
  std::string gltf;  // the .gltf text
  testing::GlbParts glb;
};

std::vector<Source> sources() {
  std::vector<Source> out;
  std::vector<std::pair<std::string, std::string>> files;
  for (const char* scene : kScenes) files.push_back({scene, std::string("scenes/") + scene + ".gltf"});
  // Its sparse indices and values are in the buffer: byte changes reorder them.
  files.push_back({"sparse", "tests/data/gltf-samples/SimpleSparseAccessor.gltf"});
  for (const auto& [name, file] : files) {
    std::string text = read_file_bytes(source_path(file));
    out.push_back({name + ".gltf", text, split_data_uri(text)});
    out.push_back({name + ".glb", text, split_data_uri(text)});
  }
  return out;
}

bool is_glb(const Source& s) { return s.name.size() > 4 && s.name.substr(s.name.size() - 4) == ".glb"; }

struct Case {
  std::string description;  // "case 12 (cornell.glb): value at bytes ... -> 1e39"
  std::string file;         // extension as the source's
  std::string bytes;
};

Case scene_case(const Source& source, uint64_t k) {
  Rng rng(kSeed, k);
  Case c;
  c.file = is_glb(source) ? "case.glb" : "case.gltf";
  std::string what;
  if (!is_glb(source)) {
    c.bytes = mutate_json(source.gltf, rng, what);
  } else {
    uint32_t kind = below(rng, 3);
    if (kind == 0) {  // the JSON chunk's values, the container kept valid
      c.bytes = make_glb(mutate_json(source.glb.json, rng, what), source.glb.bin);
    } else if (kind == 1) {  // the BIN chunk: geometry and indices
      c.bytes = make_glb(source.glb.json, mutate_bytes(source.glb.bin, rng, what));
      what = "BIN chunk: " + what;
    } else {  // anywhere, the header and chunk lengths included
      c.bytes = mutate_bytes(make_glb(source.glb.json, source.glb.bin), rng, what);
      what = "whole file: " + what;
    }
  }
  c.description = "case " + std::to_string(k) + " (" + source.name + "): " + what;
  return c;
}

// A few hundred rays from inside the Cornell box, directions normalized,
// made through `dir` (the test's own: tests run in parallel).
std::string rays_source(const std::string& dir) {
  std::vector<Ray> rays;
  Rng rng(kSeed, 1u << 20);
  for (int i = 0; i < 200; ++i) {
    Ray r;
    r.o = Vec3(0.05f + 0.45f * rng.uniform(), 0.05f + 0.45f * rng.uniform(), 0.05f + 0.45f * rng.uniform());
    Vec3 d(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f);
    r.d = normalize(d);
    r.tmin = 0;
    r.tmax = i % 2 ? kInfinity : 0.3f;
    rays.push_back(r);
  }
  write_rays(dir + "/source.rays", rays);
  return read_file_bytes(dir + "/source.rays");
}

Case rays_case(const std::string& source, uint64_t k) {
  Rng rng(kSeed + 1, k);
  Case c;
  c.file = "case.rays";
  std::string what;
  if (below(rng, 2) == 0) {
    c.bytes = mutate_bytes(source, rng, what);
  } else {  // a float of one record set to an extreme
    static const float values[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                   -std::numeric_limits<float>::infinity(), 0.0f, -0.0f,
                                   std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                                   std::numeric_limits<float>::denorm_min(), 1e-30f, 2.0f, 1.00009f, 0.99989f, -1e30f};
    c.bytes = source;
    size_t at = 4 * below(rng, source.size() / 4);
    float v = values[below(rng, sizeof values / sizeof values[0])];
    std::memcpy(&c.bytes[at], &v, 4);  // little-endian hosts, as the format
    what = "float at byte " + std::to_string(at) + " -> " + std::to_string(v);
  }
  c.description = "case " + std::to_string(k) + " (rays): " + what;
  return c;
}

// EXR images: a small image with every compression OpenEXR writes (HALF
// RGBA, the photonshoot/ attributes) and one of ours (FLOAT, ZIP, a sigma
// layer), each file's bytes changed or cut.
std::vector<std::pair<std::string, std::string>> exr_sources(const std::string& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  const int w = 9, h = 7;
  std::vector<Imf::Rgba> pixels(size_t(w * h));
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = Imf::Rgba(float(i) * 0.01f, 0.5f, float(i % 5), 1.0f);
  const Imf::Compression compressions[] = {Imf::NO_COMPRESSION,    Imf::RLE_COMPRESSION,  Imf::ZIPS_COMPRESSION,
                                           Imf::ZIP_COMPRESSION,   Imf::PIZ_COMPRESSION,  Imf::PXR24_COMPRESSION,
                                           Imf::B44_COMPRESSION,   Imf::B44A_COMPRESSION, Imf::DWAA_COMPRESSION,
                                           Imf::DWAB_COMPRESSION};
  for (Imf::Compression c : compressions) {
    const std::string path = dir + "/source" + std::to_string(int(c)) + ".exr";
    Imf::Header header(w, h, 1, Imath::V2f(0, 0), 1, Imf::INCREASING_Y, c);
    header.insert("photonshoot/seed", Imf::StringAttribute("1"));
    {
      Imf::RgbaOutputFile file(path.c_str(), header, Imf::WRITE_RGBA);
      file.setFrameBuffer(pixels.data(), 1, size_t(w));
      file.writePixels(h);
    }
    out.push_back({"compression " + std::to_string(int(c)), read_file_bytes(path)});
  }
  Image ours(w, h);
  ours.sigma.assign(ours.rgb.size(), 0.25f);
  ours.metadata = {{"method", "pt"}, {"seed", "3"}};
  write_exr(dir + "/ours.exr", ours);
  out.push_back({"photonshoot's", read_file_bytes(dir + "/ours.exr")});
  return out;
}

Case exr_case(const std::pair<std::string, std::string>& source, uint64_t k) {
  Rng rng(kSeed + 2, k);
  Case c;
  c.file = "case.exr";
  std::string what;
  c.bytes = mutate_bytes(source.second, rng, what);
  c.description = "case " + std::to_string(k) + " (EXR, " + source.first + "): " + what;
  return c;
}

// In-process checks -------------------------------------------------------

// "" when the case is fine, else what is wrong with it.
std::string error_problem(const std::string& message, const std::string& path) {
  std::string start = message.substr(0, 300);
  if (message.find('\n') != std::string::npos) return "a message of more than one line: " + start;
  if (message.rfind(path + ": ", 0) != 0) return "a message not naming the file first: " + start;
  if (message.size() > path.size() + 2 + kMaxMessageChars + 3)
    return "a message of " + std::to_string(message.size()) + " characters: " + start + "...";
  return "";
}

std::string non_finite(const Image& image, const char* renderer) {
  for (size_t i = 0; i < image.rgb.size(); ++i)
    if (!std::isfinite(image.rgb[i])) return std::string(renderer) + " wrote a non-finite value at float " + std::to_string(i);
  return "";
}

// The scene as the commands use it, then a tiny render of each kind.
std::string render_problem(const Scene& scene) {
  for (const std::string& w : scene.warnings)
    if (w.find('\n') != std::string::npos) return "a warning of more than one line: " + w;
  check_renderable(scene, 0);
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, scene.cameras[0], 6, 4};
  PathTracerSettings pt;
  pt.spp = 2;
  pt.max_depth = 4;
  pt.quiet = true;
  PathTracerStats stats;
  std::string problem = non_finite(render_path_traced(ctx, pt, &stats), "pt");
  return problem.empty() ? non_finite(render_eye_light(ctx), "eyelight") : problem;
}

std::string scene_case_problem(const std::string& path) {
  try {
    Scene scene = read_gltf(path);
    return render_problem(scene);
  } catch (const InputError& e) {
    return error_problem(e.what(), path);
  } catch (const RunError& e) {
    return error_problem(e.what(), path);
  } catch (const std::exception& e) {
    return std::string("an exception other than InputError or RunError: ") + e.what();
  }
}

std::string rays_case_problem(const std::string& path, const Scene& scene, const Bvh& bvh) {
  try {
    std::vector<Ray> rays = read_rays(path);
    for (size_t i = 0; i < rays.size(); ++i) {
      // notes/formats.md, "Rays and hits": t is in units of a normalized direction.
      if (!(std::abs(double(length(rays[i].d)) - 1) <= 1e-4))
        return "ray " + std::to_string(i) + " was read with a direction of length " + std::to_string(length(rays[i].d));
      Hit hit;
      if (!bvh.intersect(rays[i], &hit)) continue;
      if (!(hit.t >= rays[i].tmin && hit.t <= rays[i].tmax) || !std::isfinite(hit.t))
        return "ray " + std::to_string(i) + ": hit at t " + std::to_string(hit.t) + " outside its interval";
      if (hit.triangle < 0 || size_t(hit.triangle) >= scene.triangles.size())
        return "ray " + std::to_string(i) + ": hit triangle " + std::to_string(hit.triangle);
    }
    return "";
  } catch (const InputError& e) {
    return error_problem(e.what(), path);
  } catch (const std::exception& e) {
    return std::string("an exception other than InputError: ") + e.what();
  }
}

std::string exr_case_problem(const std::string& path) {
  try {
    const Image image = read_exr(path);
    if (image.rgb.size() != 3 * size_t(image.width) * size_t(image.height)) return "an image of the wrong size";
    return "";
  } catch (const InputError& e) {
    return error_problem(e.what(), path);
  } catch (const std::exception& e) {
    return std::string("an exception other than InputError: ") + e.what();
  }
}

// Writes the case as the file to read, and says which it is, so that a
// crash leaves both behind.
std::string stage(const std::string& dir, const Case& c) {
  std::string path = dir + "/current." + c.file.substr(c.file.find('.') + 1);
  write_file_bytes(path, c.bytes);
  write_file_bytes(dir + "/current.txt", c.description + "\n");
  return path;
}

constexpr uint64_t kCasesPerSource = 300;  // 8 sources: 2400 scene cases
constexpr uint64_t kRaysCases = 1000;
constexpr uint64_t kExrCasesPerSource = 16;  // 11 sources: 176 EXR cases (a cut header can ask for the largest image)

TEST(FuzzInputs, MutatedScenesAreReadAndRenderedOrRefusedInOneLine) {
  std::string dir = scratch_dir("fuzz-scenes");
  int failures = 0;
  for (const Source& source : sources()) {
    for (uint64_t k = 0; k < kCasesPerSource; ++k) {
      Case c = scene_case(source, k);
      std::string problem = scene_case_problem(stage(dir, c));
      if (problem.empty()) continue;
      ADD_FAILURE() << c.description << ": " << problem;
      write_file_bytes(dir + "/failed_" + std::to_string(k) + "_" + source.name, c.bytes);
      if (++failures >= 10) return;
    }
  }
}

// The value classes issue 26 found, each put where it matters instead of
// left to the draws above: every node of every scene scaled to the edges
// of float (1e-19, 1e-12, 1e13, 1e18), every emissiveFactor 5e-324, every
// yfov 3.14159263 (pi as a float) and 1e-46 (0 as a float). The old reader
// crashed on some (an empty emitter table) and rendered non-finite pixels
// on others.
std::vector<Case> edge_of_float_cases() {
  std::vector<Case> cases;
  for (const char* scene : kScenes) {
    const std::string text = read_file_bytes(source_path(std::string("scenes/") + scene + ".gltf"));
    tinygltf::TinyGLTF gltf;
    tinygltf::Model model;
    std::string err, warn;
    if (!gltf.LoadASCIIFromString(&model, &err, &warn, text.data(), unsigned(text.size()), "")) continue;
    for (size_t n = 0; n < model.nodes.size(); ++n) {
      if (!model.nodes[n].matrix.empty()) continue;
      for (double s : {1e-19, 1e-12, 1e13, 1e18}) {
        tinygltf::Model scaled = model;
        scaled.nodes[n].scale = {s, s, s};
        std::ostringstream out;
        gltf.WriteGltfSceneToStream(&scaled, out, false, false);
        cases.push_back({std::string(scene) + ": node " + std::to_string(n) + " scaled by " + std::to_string(s), "case.gltf",
                         out.str()});
      }
    }
    for (const Span& sp : value_spans(text)) {
      const char* by = sp.key == "emissiveFactor" ? "[5e-324,0,0]" : nullptr;
      for (const char* yfov : {"3.14159263", "1e-46"})
        if (sp.key == "yfov") cases.push_back({std::string(scene) + ": yfov " + yfov, "case.gltf",
                                               std::string(text).replace(sp.start, sp.end - sp.start, yfov)});
      if (by) cases.push_back({std::string(scene) + ": emissiveFactor " + by, "case.gltf",
                               std::string(text).replace(sp.start, sp.end - sp.start, by)});
    }
  }
  return cases;
}

TEST(FuzzInputs, TheEdgesOfFloatAreReadAndRenderedOrRefusedInOneLine) {
  std::string dir = scratch_dir("fuzz-edges");
  int failures = 0;
  const std::vector<Case> cases = edge_of_float_cases();
  EXPECT_GT(cases.size(), 60u);
  for (const Case& c : cases) {
    std::string problem = scene_case_problem(stage(dir, c));
    if (problem.empty()) continue;
    ADD_FAILURE() << c.description << ": " << problem;
    if (++failures >= 10) return;
  }
}

TEST(FuzzInputs, MutatedRaysAreTracedOrRefusedInOneLine) {
  std::string dir = scratch_dir("fuzz-rays");
  Scene scene = read_gltf(source_path("scenes/cornell.gltf"));
  Bvh bvh(scene.triangles, scene.degenerate);
  std::string source = rays_source(dir);
  int failures = 0;
  for (uint64_t k = 0; k < kRaysCases; ++k) {
    Case c = rays_case(source, k);
    std::string problem = rays_case_problem(stage(dir, c), scene, bvh);
    if (problem.empty()) continue;
    ADD_FAILURE() << c.description << ": " << problem;
    write_file_bytes(dir + "/failed_" + std::to_string(k) + ".rays", c.bytes);
    if (++failures >= 10) return;
  }
}

TEST(FuzzInputs, MutatedExrImagesAreReadOrRefusedInOneLine) {
  std::string dir = scratch_dir("fuzz-exr");
  int failures = 0;
  for (const auto& source : exr_sources(dir)) {
    for (uint64_t k = 0; k < kExrCasesPerSource; ++k) {
      Case c = exr_case(source, k);
      std::string problem = exr_case_problem(stage(dir, c));
      if (problem.empty()) continue;
      ADD_FAILURE() << c.description << ": " << problem;
      write_file_bytes(dir + "/failed_" + std::to_string(k) + ".exr", c.bytes);
      if (++failures >= 10) return;
    }
  }
}

// Through the program ------------------------------------------------------

// The lines of stderr that are not the reader's warnings.
long error_lines(const std::string& err) {
  long n = 0;
  size_t start = 0;
  while (start < err.size()) {
    size_t end = err.find('\n', start);
    if (end == std::string::npos) end = err.size();
    if (end > start && err.substr(start, end - start).find(": warning: ") == std::string::npos) ++n;
    start = end + 1;
  }
  return n;
}

// Every 24th scene case (100), every 50th rays case (20) and every 8th EXR
// case (22), each run as a user would: render with pt, ups or eyelight,
// trace-rays, compare, render --reference.
TEST(FuzzInputs, MutatedInputsThroughTheProgramExitCleanly) {
  std::string dir = scratch_dir("fuzz-cli");
  std::vector<Source> all = sources();
  std::string rays = rays_source(dir);
  const char* const methods[] = {"--method pt --spp 2 --max-depth 4", "--method ups --iterations 2 --photons 300",
                                 "--method eyelight"};
  int failures = 0;
  auto check = [&](const Case& c, const std::string& arguments, const std::string& out) {
    testing::StderrRun r = run_for_stderr(arguments);
    std::string problem;
    if (r.status != 0 && r.status != 1 && r.status != 2) problem = "exit status " + std::to_string(r.status);
    else if (error_lines(r.err) != (r.status == 0 ? 0 : 1))
      problem = std::to_string(error_lines(r.err)) + " error lines on stderr";
    else if (r.err.size() > 3 * kMaxMessageChars * (1 + size_t(testing::line_count(r.err))))
      problem = "a stderr of " + std::to_string(r.err.size()) + " characters";
    else if (r.status == 0 && !out.empty()) problem = non_finite(read_exr(out), "the program");
    if (problem.empty()) return;
    ADD_FAILURE() << c.description << ": photonshoot " << arguments << ": " << problem << "\n" << r.err;
    write_file_bytes(dir + "/failed_" + std::to_string(failures) + "_" + c.file, c.bytes);
    ++failures;
  };
  for (uint64_t k = 0; k < all.size() * kCasesPerSource && failures < 10; k += 24) {
    const Source& source = all[k / kCasesPerSource];
    Case c = scene_case(source, k % kCasesPerSource);
    std::string path = stage(dir, c);
    std::string out = dir + "/out.exr";
    std::remove(out.c_str());
    check(c, "render " + path + " " + methods[(k / 24) % 3] + " --width 6 --height 4 --quiet --out " + out, out);
  }
  std::string scene = source_path("scenes/cornell.gltf");
  for (uint64_t k = 0; k < kRaysCases && failures < 10; k += 50) {
    Case c = rays_case(rays, k);
    check(c, "trace-rays " + scene + " " + stage(dir, c) + " " + dir + "/out.hits", "");
  }
  // Every 8th EXR case (22), as compare's test image and as --reference.
  const auto exr = exr_sources(dir);
  const std::string reference = dir + "/ours.exr";
  for (uint64_t k = 0; k < exr.size() * kExrCasesPerSource && failures < 10; k += 8) {
    Case c = exr_case(exr[k / kExrCasesPerSource], k % kExrCasesPerSource);
    const std::string path = stage(dir, c);
    if (k % 16 == 0)
      check(c, "compare " + reference + " " + path, "");
    else
      check(c, "render " + scene + " --method pt --spp 1 --width 9 --height 7 --quiet --reference " + path + " --out " +
                   dir + "/ref_out.exr", "");
  }
}

}  // namespace
}  // namespace ps
