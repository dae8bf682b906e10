#include "scene/gltf_load.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <new>

#include "scene/gltf_buffers.h"
#include "scene/gltf_error.h"
#include "scene/gltf_json_checks.h"
#include "util/error.h"
#include "util/input_file.h"
#include "util/json_reader.h"
#include "util/one_line.h"

namespace ps {
namespace {

bool is_binary_gltf(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".glb";
}

// The directory tinygltf looks for buffer and image files in, as its own
// LoadASCIIFromFile computes it.
std::string base_directory(const std::string& path) {
  size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

uint32_t read_u32_le(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// The JSON tinygltf will parse: the whole .gltf, or a .glb's first chunk
// (header: magic, version, length; chunk: length, type, data; section 4.4).
// Empty for a .glb too short to hold its chunk, which tinygltf refuses
// before parsing anything.
struct JsonText {
  const char* data = nullptr;
  size_t size = 0;
};

JsonText json_text(const std::vector<unsigned char>& bytes, bool binary) {
  if (!binary) return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
  constexpr size_t kHeaderAndChunkHeader = 20;
  if (bytes.size() < kHeaderAndChunkHeader) return {};
  uint64_t length = read_u32_le(bytes.data() + 12);
  if (kHeaderAndChunkHeader + length > bytes.size()) return {};
  return {reinterpret_cast<const char*>(bytes.data() + kHeaderAndChunkHeader), size_t(length)};
}

// Textures are ignored (gltf_materials.h), so images are not even decoded:
// faster, and an image stb cannot read does not fail a scene that needs none.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

// tinygltf's file callbacks. Its default FileExists opens the file, which
// blocks on a FIFO. Buffer files never reach tinygltf (gltf_buffers.h), so
// what it asks to read is an image file, which skip_image never decodes:
// it gets one byte without the file being opened.
bool file_exists(const std::string& path, void*) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

bool skip_file(std::vector<unsigned char>* out, std::string*, const std::string&, void*) {
  out->assign(1, 0);
  return true;
}

tinygltf::FsCallbacks no_file_callbacks() {
  return {file_exists, tinygltf::ExpandFilePath, skip_file, tinygltf::WriteWholeFile, nullptr};
}

void append_u32_le(std::vector<unsigned char>& out, uint32_t v) {
  for (int b = 0; b < 4; ++b) out.push_back((unsigned char)(v >> (8 * b)));
}

// The .glb `bytes` with its JSON chunk replaced by `json` (padded with
// spaces to a multiple of 4, section 4.4.3) and every later chunk kept.
std::vector<unsigned char> glb_with_json(const std::vector<unsigned char>& bytes, const JsonText& old_json,
                                         std::string json) {
  while (json.size() % 4 != 0) json += ' ';
  const size_t rest = size_t(old_json.data - reinterpret_cast<const char*>(bytes.data())) + old_json.size;
  std::vector<unsigned char> out(bytes.begin(), bytes.begin() + 8);  // magic, version
  append_u32_le(out, uint32_t(20 + json.size() + (bytes.size() - rest)));
  append_u32_le(out, uint32_t(json.size()));
  out.insert(out.end(), bytes.begin() + 16, bytes.begin() + 20);  // the chunk type "JSON"
  out.insert(out.end(), json.begin(), json.end());
  out.insert(out.end(), bytes.begin() + long(rest), bytes.end());
  return out;
}

std::string first_line(const std::string& text) { return one_line(text.substr(0, text.find('\n'))); }

void append_lines(const std::string& text, std::vector<std::string>& out) {
  size_t start = 0;
  while (start < text.size()) {
    size_t end = std::min(text.find('\n', start), text.size());
    std::string line = one_line(text.substr(start, end - start));
    if (!line.empty()) out.push_back(line);
    start = end + 1;
  }
}

}  // namespace

tinygltf::Model load_gltf_model(const std::string& path, std::vector<std::string>& warnings) {
  // tinygltf takes the length as an unsigned int: checked before reading.
  struct stat st {};
  if (stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && uint64_t(st.st_size) > UINT32_MAX)
    throw gltf_error(path, "the file's " + std::to_string(uint64_t(st.st_size)) +
                               " bytes are more than the 4 GiB tinygltf reads");
  std::vector<unsigned char> bytes = read_input_file(path);
  if (bytes.size() > UINT32_MAX)  // it grew since stat
    throw gltf_error(path, "the file's " + std::to_string(bytes.size()) +
                               " bytes are more than the 4 GiB tinygltf reads");
  const bool binary = is_binary_gltf(path);
  JsonText text = json_text(bytes, binary);
  std::vector<ExternalBuffer> buffer_files;
  std::string ascii;  // a .gltf's text as tinygltf reads it
  if (text.data) {
    JsonParseResult json = parse_json(text.data, text.size, kMaxJsonDepth);
    if (!json.ok) throw gltf_error(path, "JSON parse error: " + json.error);
    check_gltf_json(json.root, path);
    buffer_files = external_buffers(json.root);
  }
  if (!buffer_files.empty()) {
    const std::string json = without_buffer_files(std::string(text.data, text.size), buffer_files);
    if (binary) {
      bytes = glb_with_json(bytes, text, json);
    } else {
      ascii = json;
      text = {ascii.data(), ascii.size()};
    }
  }

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  loader.SetFsCallbacks(no_file_callbacks());
  tinygltf::Model model;
  std::string err, warn;
  bool loaded = false;
  const std::string base_dir = base_directory(path);
  try {
    loaded = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), base_dir)
                    : loader.LoadASCIIFromString(&model, &err, &warn, text.data, unsigned(text.size), base_dir);
  } catch (const RunError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw gltf_error(path, std::string("tinygltf failed: ") + e.what());
  }
  // tinygltf also reports some errors while returning true: a primitive
  // without attributes is then dropped, which would renumber every triangle
  // after it. Refuse those as well.
  if (!loaded || !err.empty())
    throw gltf_error(path, err.empty() ? "tinygltf could not read the file" : first_line(err));
  append_lines(warn, warnings);
  read_buffer_files(buffer_files, path, model);
  return model;
}

namespace {

// The bytes that hold the JSON: the whole .gltf, a .glb's header and JSON
// chunk only (its BIN chunk may be large).
std::vector<unsigned char> json_bytes(const std::string& path, bool binary) {
  if (!binary) return read_input_file(path);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  std::vector<unsigned char> bytes(20);
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()))) return {};
  const uint64_t length = read_u32_le(bytes.data() + 12);
  if (std::streamoff(20 + length) > size) return {};  // json_text refuses it too
  bytes.resize(size_t(20 + length));
  in.read(reinterpret_cast<char*>(bytes.data() + 20), std::streamsize(length));
  return bytes;
}

}  // namespace

std::vector<std::string> gltf_external_files(const std::string& path) {
  std::vector<std::string> files;
  try {
    if (!input_file_problem(path).empty()) return files;
    const bool binary = is_binary_gltf(path);
    const std::vector<unsigned char> bytes = json_bytes(path, binary);
    const JsonText text = json_text(bytes, binary);
    if (!text.data) return files;
    const JsonParseResult json = parse_json(text.data, text.size, kMaxJsonDepth);
    if (!json.ok) return files;
    for (const char* kind : {"buffers", "images"}) {
      const JsonValue* list = json_member(json.root, kind);
      if (!list || list->kind != JsonValue::Kind::array) continue;
      for (const JsonValue& item : list->items) {
        const JsonValue* uri = json_member(item, "uri");
        if (!uri || uri->kind != JsonValue::Kind::string || uri->text.empty() || tinygltf::IsDataURI(uri->text)) continue;
        const std::string file = file_beside(path, uri->text);
        if (file_exists(file, nullptr)) files.push_back(file);
      }
    }
  } catch (const std::exception&) {
    files.clear();  // the reader says what is wrong with the file
  }
  return files;
}

}  // namespace ps
