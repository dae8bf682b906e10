// glTF files made by tests: a one-triangle file to vary, files written byte
// for byte, and the .glb form of a .gltf (section 4.4: header, JSON chunk,
// BIN chunk).
#pragma once

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace ps::testing {

// One triangle (0,0,0) (1,0,0) (0,1,0) with a lamp material and a camera
// looking at it from +z: readable and renderable. Tests replace parts of it.
inline std::string triangle_gltf() {
  return R"({
"asset":{"version":"2.0","generator":"photonshoot tests"},
"scene":0,
"scenes":[{"nodes":[0,1]}],
"nodes":[{"mesh":0},{"camera":0,"translation":[0.25,0.25,2]}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],
"accessors":[{"componentType":5126,"count":3,"type":"VEC3","bufferView":0,"byteOffset":0}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],
"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
"materials":[{"name":"lamp","pbrMetallicRoughness":{"metallicFactor":0},"emissiveFactor":[1,1,1]}],
"cameras":[{"type":"perspective","perspective":{"yfov":0.8,"znear":0.01}}]
}
)";
}

// `text` with its first `from` replaced by `to`; throws when absent, so a
// test cannot silently vary nothing.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("replaced: '" + from + "' not in the text");
  return text.replace(at, from.size(), to);
}

inline void write_file_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

inline void append_u32_le(std::string& out, uint32_t v) {
  for (int b = 0; b < 4; ++b) out += char((v >> (8 * b)) & 0xffu);
}

// A .glb of `json` (padded with spaces) and, when not empty, `bin` (padded
// with zeros) as its BIN chunk.
inline std::string make_glb(std::string json, std::string bin) {
  while (json.size() % 4 != 0) json += ' ';
  while (bin.size() % 4 != 0) bin += '\0';
  std::string glb = "glTF";
  append_u32_le(glb, 2);
  append_u32_le(glb, uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  append_u32_le(glb, uint32_t(json.size()));
  append_u32_le(glb, 0x4e4f534a);  // "JSON"
  glb += json;
  if (!bin.empty()) {
    append_u32_le(glb, uint32_t(bin.size()));
    append_u32_le(glb, 0x004e4942);  // "BIN\0"
    glb += bin;
  }
  return glb;
}

// A .gltf text holding one buffer as a data URI, split into the JSON of
// its .glb (the buffer's "uri" member dropped, wherever it stands) and the
// buffer's bytes.
struct GlbParts {
  std::string json, bin;
};

inline GlbParts split_data_uri(std::string gltf) {
  size_t key = gltf.find("\"uri\"");
  if (key == std::string::npos) throw std::logic_error("split_data_uri: no data URI buffer");
  size_t open = gltf.find('"', gltf.find(':', key) + 1);
  size_t close = open == std::string::npos ? open : gltf.find('"', open + 1);
  size_t comma = gltf.rfind(',', key);
  if (close == std::string::npos || comma == std::string::npos)
    throw std::logic_error("split_data_uri: no data URI buffer");
  std::vector<unsigned char> data;
  std::string mime;
  if (!tinygltf::DecodeDataURI(&data, mime, gltf.substr(open + 1, close - open - 1), 0, false))
    throw std::logic_error("split_data_uri: the URI does not decode");
  const size_t after = gltf.find_first_not_of(" \t\r\n", close + 1);
  if (after != std::string::npos && gltf[after] == ',')
    gltf.erase(key, after + 1 - key);  // "uri" first: the member and the comma after it
  else
    gltf.erase(comma, close + 1 - comma);
  return {gltf, std::string(data.begin(), data.end())};
}

inline std::string glb_from_gltf(const std::string& gltf) {
  GlbParts parts = split_data_uri(gltf);
  return make_glb(parts.json, parts.bin);
}

}  // namespace ps::testing
