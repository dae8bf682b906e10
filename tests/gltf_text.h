// Writes small glTF files for tests: float VEC3 accessors in one embedded
// base64 buffer, triangles without indices, optional NORMAL, a node
// matrix, materials and a camera. Plain text, so each test states its file.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "math/vec3.h"

namespace ps::testing {

inline std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = uint32_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= uint32_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= uint32_t(bytes[i + 2]);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

struct GltfPrimitive {
  std::vector<Vec3> positions;  // three per triangle
  std::vector<Vec3> normals;    // none, or one per position
  int material = 0;
};

struct GltfText {
  std::vector<GltfPrimitive> primitives;  // one mesh and one root node each
  std::string materials = R"({"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.5,0.5,1],"metallicFactor":0}})";
  std::string node_extra;  // e.g. "\"matrix\":[...]," for every mesh node
  std::string camera_node = R"({"camera":0,"translation":[0,0,3]})";

  std::string json() const {
    std::vector<unsigned char> buffer;
    std::ostringstream views, accessors, meshes, nodes, roots;
    int accessor = 0;
    auto add_vec3 = [&](const std::vector<Vec3>& v) {
      size_t offset = buffer.size();
      for (const Vec3& p : v)
        for (int a = 0; a < 3; ++a) {
          float f = p[a];
          unsigned char b[4];
          std::memcpy(b, &f, 4);
          buffer.insert(buffer.end(), b, b + 4);
        }
      if (accessor > 0) views << ",", accessors << ",";
      views << "{\"buffer\":0,\"byteOffset\":" << offset << ",\"byteLength\":" << v.size() * 12 << "}";
      accessors << "{\"bufferView\":" << accessor << ",\"componentType\":5126,\"count\":" << v.size()
                << ",\"type\":\"VEC3\"}";
      return accessor++;
    };
    for (size_t i = 0; i < primitives.size(); ++i) {
      const GltfPrimitive& p = primitives[i];
      int pos = add_vec3(p.positions);
      std::string attributes = "\"POSITION\":" + std::to_string(pos);
      if (!p.normals.empty()) attributes += ",\"NORMAL\":" + std::to_string(add_vec3(p.normals));
      if (i > 0) meshes << ",", nodes << ",", roots << ",";
      meshes << "{\"primitives\":[{\"attributes\":{" << attributes << "},\"material\":" << p.material << "}]}";
      nodes << "{" << node_extra << "\"mesh\":" << i << "}";
      roots << i;
    }
    std::ostringstream s;
    s << "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[" << roots.str() << ","
      << primitives.size() << "]}],\"nodes\":[" << nodes.str() << "," << camera_node << "],"
      << "\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.8,\"znear\":0.01}}],"
      << "\"materials\":[" << materials << "],\"meshes\":[" << meshes.str() << "],\"accessors\":["
      << accessors.str() << "],\"bufferViews\":[" << views.str() << "],\"buffers\":[{\"byteLength\":"
      << buffer.size() << ",\"uri\":\"data:application/octet-stream;base64," << base64(buffer) << "\"}]}";
    return s.str();
  }

  void write(const std::string& path) const {
    std::ofstream out(path);
    out << json();
  }
};

}  // namespace ps::testing
