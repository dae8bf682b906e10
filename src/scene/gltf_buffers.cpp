#include "scene/gltf_buffers.h"

#include <sys/stat.h>

#include <algorithm>

#include "scene/gltf_error.h"
#include "util/input_file.h"

namespace ps {
namespace {

// What replaces an external buffer in the text tinygltf reads: one zero
// byte, decoded without touching a file.
const char* const kPlaceholderUri = "\"data:application/octet-stream;base64,AA==\"";
const char* const kPlaceholderLength = "1";

// An index member of `object` that check_gltf_json accepted, or -1.
int64_t index_member(const JsonValue& object, const char* key) {
  const JsonValue* v = json_member(object, key);
  int64_t n = -1;
  if (!v || !json_integer_in(*v, 0, INT32_MAX, &n)) return -1;
  return n;
}

const std::vector<JsonValue>* array_member(const JsonValue& root, const char* key) {
  const JsonValue* v = json_member(root, key);
  return v && v->kind == JsonValue::Kind::array ? &v->items : nullptr;
}

// Per buffer: whether an accessor reads it, through its buffer view or its
// sparse indices' or values' views.
std::vector<bool> buffers_used_by_accessors(const JsonValue& root, size_t buffer_count) {
  std::vector<bool> used(buffer_count, false);
  const std::vector<JsonValue>* views = array_member(root, "bufferViews");
  const std::vector<JsonValue>* accessors = array_member(root, "accessors");
  if (!views || !accessors) return used;
  auto use_view = [&](int64_t view) {
    if (view < 0 || size_t(view) >= views->size()) return;
    const int64_t buffer = index_member((*views)[size_t(view)], "buffer");
    if (buffer >= 0 && size_t(buffer) < buffer_count) used[size_t(buffer)] = true;
  };
  for (const JsonValue& accessor : *accessors) {
    use_view(index_member(accessor, "bufferView"));
    if (const JsonValue* sparse = json_member(accessor, "sparse")) {
      for (const char* part : {"indices", "values"})
        if (const JsonValue* p = json_member(*sparse, part)) use_view(index_member(*p, "bufferView"));
    }
  }
  return used;
}

// tinygltf's decoding of a uri (its dlib::urldecode): %XX as a byte, '+'
// as a space, so that the file found is the one tinygltf would have read.
std::string percent_decoded(const std::string& uri) {
  auto hex = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
                                                               : c >= 'A' && c <= 'F' ? c - 'A' + 10 : 0; };
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out += ' ';
    } else if (uri[i] == '%' && i + 2 < uri.size()) {
      out += char(hex(uri[i + 1]) << 4 | hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// The uri as a message quotes it: long ones cut, so the problem after it is seen.
std::string shown(const std::string& uri) {
  constexpr size_t kShown = 60;
  return uri.size() <= kShown ? uri : uri.substr(0, kShown) + "...";
}

}  // namespace

std::vector<ExternalBuffer> external_buffers(const JsonValue& root) {
  std::vector<ExternalBuffer> out;
  const std::vector<JsonValue>* buffers = array_member(root, "buffers");
  if (!buffers) return out;
  const std::vector<bool> used = buffers_used_by_accessors(root, buffers->size());
  for (size_t i = 0; i < buffers->size(); ++i) {
    const JsonValue& buffer = (*buffers)[i];
    const JsonValue* uri = json_member(buffer, "uri");
    const JsonValue* length = json_member(buffer, "byteLength");
    int64_t n = 0;
    if (!uri || uri->kind != JsonValue::Kind::string || uri->text.compare(0, 5, "data:") == 0) continue;
    if (!length || !json_integer_in(*length, 0, INT64_MAX, &n)) continue;
    out.push_back({i, uri->text, uint64_t(n), used[i], uri->begin, uri->end, length->begin, length->end});
  }
  return out;
}

std::string without_buffer_files(const std::string& json, const std::vector<ExternalBuffer>& buffers) {
  struct Replacement {
    size_t begin, end;
    const char* by;
  };
  std::vector<Replacement> replacements;
  for (const ExternalBuffer& b : buffers) {
    replacements.push_back({b.uri_begin, b.uri_end, kPlaceholderUri});
    replacements.push_back({b.length_begin, b.length_end, kPlaceholderLength});
  }
  // From the end, so that the spans not yet replaced keep their place.
  std::sort(replacements.begin(), replacements.end(),
            [](const Replacement& a, const Replacement& b) { return a.begin > b.begin; });
  std::string text = json;
  for (const Replacement& r : replacements) text.replace(r.begin, r.end - r.begin, r.by);
  return text;
}

std::string file_beside(const std::string& gltf_path, const std::string& uri) {
  const size_t slash = gltf_path.find_last_of("/\\");
  const std::string dir = slash == std::string::npos ? "" : gltf_path.substr(0, slash + 1);
  return dir + percent_decoded(uri);
}

void read_buffer_files(const std::vector<ExternalBuffer>& buffers, const std::string& gltf_path,
                       tinygltf::Model& model) {
  for (const ExternalBuffer& b : buffers) {
    tinygltf::Buffer& buffer = model.buffers[b.index];
    buffer.uri = b.uri;
    buffer.data.clear();
    if (!b.used) continue;
    const std::string file = file_beside(gltf_path, b.uri);
    const std::string name = "buffer " + std::to_string(b.index) + "'s file " + shown(b.uri);
    const std::string problem = input_file_problem(file);
    if (!problem.empty()) throw gltf_error(gltf_path, name + ": " + problem);
    struct stat st {};
    if (stat(file.c_str(), &st) != 0 || uint64_t(st.st_size) != b.byte_length)
      throw gltf_error(gltf_path, name + " holds " + std::to_string(uint64_t(st.st_size)) +
                                      " bytes, but its byteLength is " + std::to_string(b.byte_length));
    buffer.data = read_input_file(file);
    if (buffer.data.size() != b.byte_length)  // it changed since stat
      throw gltf_error(gltf_path, name + " holds " + std::to_string(buffer.data.size()) +
                                      " bytes, but its byteLength is " + std::to_string(b.byte_length));
  }
}

}  // namespace ps
