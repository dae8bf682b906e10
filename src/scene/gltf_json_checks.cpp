#include "scene/gltf_json_checks.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>
#include <unordered_set>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_error.h"

namespace ps {
namespace {

// Where a value sits: member names and array positions from the root.
struct Step {
  std::string key;  // empty for an array element
  size_t index = 0;
};
using JsonPath = std::vector<Step>;

const char* singular(const std::string& top_level_array) {
  static const char* const names[][2] = {
      {"accessors", "accessor"}, {"bufferViews", "buffer view"}, {"buffers", "buffer"},
      {"materials", "material"}, {"meshes", "mesh"},             {"nodes", "node"},
      {"scenes", "scene"},       {"cameras", "camera"},         {"images", "image"},
      {"textures", "texture"},   {"samplers", "sampler"},       {"skins", "skin"},
      {"animations", "animation"}};
  for (const auto& n : names)
    if (top_level_array == n[0]) return n[1];
  return nullptr;
}

// As the reader's other messages name things: "accessor 3's sparse.count",
// "mesh 0 primitive 1's indices", "the file's extensionsRequired[2]".
std::string label(const JsonPath& path) {
  std::string owner = "the file";
  size_t k = 0;
  if (path.size() >= 2 && path[1].key.empty()) {
    if (const char* name = singular(path[0].key)) {
      owner = std::string(name) + " " + std::to_string(path[1].index);
      k = 2;
      if (path[0].key == "meshes" && path.size() >= 4 && path[2].key == "primitives" && path[3].key.empty()) {
        owner += " primitive " + std::to_string(path[3].index);
        k = 4;
      }
    }
  }
  std::string rest;
  for (; k < path.size(); ++k) {
    if (path[k].key.empty()) rest += "[" + std::to_string(path[k].index) + "]";
    else rest += (rest.empty() ? "" : ".") + path[k].key;
  }
  return rest.empty() ? owner : owner + "'s " + rest;
}

[[noreturn]] void refuse(const std::string& file, const JsonPath& path, const JsonValue& v,
                         const std::string& expectation) {
  throw gltf_error(file, label(path) + " (" + json_describe(v) + ") must be " + expectation);
}

// Schema types ---------------------------------------------------------------

enum class Expect {
  size,       // byteOffset, byteLength, byteStride, count: tinygltf's size_t
  index,      // an index or a count tinygltf stores as int
  integer,    // componentType, mode: int (their values are checked later)
  number,
  boolean,
  string,
  numbers,    // array of numbers
  indices,    // array of indices
  strings,    // array of strings
  index_map,  // object whose values are indices (attributes)
  object,
  objects     // array of objects
};

struct Rule {
  const char* property;
  Expect expect;
  const std::vector<Rule>* members = nullptr;  // for object / objects: their properties
};

constexpr int64_t kIntMax = std::numeric_limits<int32_t>::max();
constexpr int64_t kIntMin = std::numeric_limits<int32_t>::min();
constexpr int64_t kSizeMax = std::numeric_limits<int64_t>::max();

// What photonshoot reads (glTF 2.0 schema, section 5), and what decides
// which objects exist.
const std::vector<Rule> kSparseIndices = {
    {"bufferView", Expect::index}, {"byteOffset", Expect::index}, {"componentType", Expect::integer}};
const std::vector<Rule> kSparseValues = {{"bufferView", Expect::index}, {"byteOffset", Expect::index}};
const std::vector<Rule> kSparse = {{"count", Expect::index},
                                   {"indices", Expect::object, &kSparseIndices},
                                   {"values", Expect::object, &kSparseValues}};
const std::vector<Rule> kAccessor = {{"bufferView", Expect::index}, {"byteOffset", Expect::size},
                                     {"componentType", Expect::integer}, {"count", Expect::size},
                                     {"type", Expect::string},      {"normalized", Expect::boolean},
                                     {"sparse", Expect::object, &kSparse}};
const std::vector<Rule> kBufferView = {{"buffer", Expect::index}, {"byteOffset", Expect::size},
                                       {"byteLength", Expect::size}, {"byteStride", Expect::size}};
const std::vector<Rule> kBuffer = {{"byteLength", Expect::size}, {"uri", Expect::string}};
const std::vector<Rule> kPrimitive = {{"attributes", Expect::index_map}, {"indices", Expect::index},
                                      {"material", Expect::index}, {"mode", Expect::integer}};
const std::vector<Rule> kMesh = {{"primitives", Expect::objects, &kPrimitive}};
const std::vector<Rule> kNode = {{"camera", Expect::index},       {"mesh", Expect::index},
                                 {"children", Expect::indices},   {"matrix", Expect::numbers},
                                 {"translation", Expect::numbers}, {"rotation", Expect::numbers},
                                 {"scale", Expect::numbers},      {"skin", Expect::index}};
const std::vector<Rule> kScene = {{"nodes", Expect::indices}};
const std::vector<Rule> kPbr = {{"baseColorFactor", Expect::numbers}, {"metallicFactor", Expect::number},
                                {"roughnessFactor", Expect::number}};
const std::vector<Rule> kMaterial = {{"emissiveFactor", Expect::numbers}, {"doubleSided", Expect::boolean},
                                     {"alphaMode", Expect::string},
                                     {"pbrMetallicRoughness", Expect::object, &kPbr}};
const std::vector<Rule> kPerspective = {{"yfov", Expect::number}, {"aspectRatio", Expect::number},
                                        {"znear", Expect::number}, {"zfar", Expect::number}};
const std::vector<Rule> kOrthographic = {{"xmag", Expect::number}, {"ymag", Expect::number},
                                         {"znear", Expect::number}, {"zfar", Expect::number}};
const std::vector<Rule> kCamera = {{"type", Expect::string},
                                   {"perspective", Expect::object, &kPerspective},
                                   {"orthographic", Expect::object, &kOrthographic}};
const std::vector<Rule> kRoot = {
    {"scene", Expect::index},                   {"scenes", Expect::objects, &kScene},
    {"nodes", Expect::objects, &kNode},         {"meshes", Expect::objects, &kMesh},
    {"accessors", Expect::objects, &kAccessor}, {"bufferViews", Expect::objects, &kBufferView},
    {"buffers", Expect::objects, &kBuffer},     {"materials", Expect::objects, &kMaterial},
    {"cameras", Expect::objects, &kCamera},     {"extensionsUsed", Expect::strings},
    {"extensionsRequired", Expect::strings},    {"asset", Expect::object}};

const char* const kIndexExpectation = "an integer from 0 to 2147483647";

bool is(const JsonValue& v, JsonValue::Kind kind) { return v.kind == kind; }

void check_members(const JsonValue& object, const std::vector<Rule>& rules, JsonPath& path,
                   const std::string& file);

// Each element of an array of one kind, or each value of an object.
template <class CheckElement>
void check_elements(const JsonValue& v, bool object_values, JsonPath& path, CheckElement check) {
  for (size_t i = 0; i < v.items.size(); ++i) {
    path.push_back(object_values ? Step{v.keys[i], 0} : Step{"", i});
    check(v.items[i]);
    path.pop_back();
  }
}

void check_value(const JsonValue& v, const Rule& rule, JsonPath& path, const std::string& file) {
  using Kind = JsonValue::Kind;
  int64_t n = 0;
  auto index = [&](const JsonValue& e) {
    if (!json_integer_in(e, 0, kIntMax, &n)) refuse(file, path, e, kIndexExpectation);
  };
  auto array_of = [&](Kind element, const char* expectation, const char* element_expectation) {
    if (!is(v, Kind::array)) refuse(file, path, v, expectation);
    check_elements(v, false, path, [&](const JsonValue& e) {
      if (!is(e, element)) refuse(file, path, e, element_expectation);
    });
  };
  switch (rule.expect) {
    case Expect::size:
      if (!json_integer_in(v, 0, kSizeMax, &n)) refuse(file, path, v, "a non-negative integer");
      return;
    case Expect::index: index(v); return;
    case Expect::integer:
      if (!json_integer_in(v, kIntMin, kIntMax, &n)) refuse(file, path, v, "an integer that fits in 32 bits");
      return;
    case Expect::number:
      if (!is(v, Kind::number)) refuse(file, path, v, "a number");
      return;
    case Expect::boolean:
      if (!is(v, Kind::boolean)) refuse(file, path, v, "true or false");
      return;
    case Expect::string:
      if (!is(v, Kind::string)) refuse(file, path, v, "a string");
      return;
    case Expect::numbers: array_of(Kind::number, "an array of numbers", "a number"); return;
    case Expect::indices:
      if (!is(v, Kind::array)) refuse(file, path, v, "an array of indices");
      check_elements(v, false, path, index);
      return;
    case Expect::strings: array_of(Kind::string, "an array of strings", "a string"); return;
    case Expect::index_map:
      if (!is(v, Kind::object)) refuse(file, path, v, "an object of accessor indices");
      check_elements(v, true, path, index);
      return;
    case Expect::object:
      if (!is(v, Kind::object)) refuse(file, path, v, "an object");
      if (rule.members) check_members(v, *rule.members, path, file);
      return;
    case Expect::objects:
      if (!is(v, Kind::array)) refuse(file, path, v, "an array of objects");
      check_elements(v, false, path, [&](const JsonValue& e) {
        if (!is(e, Kind::object)) refuse(file, path, e, "an object");
        if (rule.members) check_members(e, *rule.members, path, file);
      });
      return;
  }
}

void check_members(const JsonValue& object, const std::vector<Rule>& rules, JsonPath& path,
                   const std::string& file) {
  for (const Rule& rule : rules) {
    const JsonValue* v = json_member(object, rule.property);
    if (!v) continue;
    path.push_back({rule.property, 0});
    check_value(*v, rule, path, file);
    path.pop_back();
  }
}

// Everywhere -------------------------------------------------------------------

// Names within an object are unique, extras included: tinygltf keeps the
// last of two, and a check reading the other would check another file.
void check_unique_names(const JsonValue& object, const JsonPath& path, const std::string& file) {
  std::unordered_set<std::string_view> names;
  for (const std::string& key : object.keys)
    if (!names.insert(key).second)
      throw gltf_error(file, label(path) + " has the member \"" + key +
                                 "\" twice; glTF requires the names in an object to be unique");
}

// Extensions (section 3.12) are objects of objects, wherever they appear
// outside extras; numbers fit in a double; names are unique. Depth is
// bounded by the parse.
void check_everywhere(const JsonValue& v, bool in_extras, JsonPath& path, const std::string& file) {
  using Kind = JsonValue::Kind;
  if (is(v, Kind::number) && !std::isfinite(v.number)) refuse(file, path, v, "a number within a double's range");
  if (is(v, Kind::array)) check_elements(v, false, path, [&](const JsonValue& e) {
      check_everywhere(e, in_extras, path, file);
    });
  if (!is(v, Kind::object)) return;
  check_unique_names(v, path, file);
  for (size_t i = 0; i < v.items.size(); ++i) {
    const std::string& key = v.keys[i];
    const JsonValue& member = v.items[i];
    path.push_back({key, 0});
    if (key == "extensions" && !in_extras) {
      if (!is(member, Kind::object)) refuse(file, path, member, "an object");
      check_elements(member, true, path, [&](const JsonValue& e) {
        if (!is(e, Kind::object)) refuse(file, path, e, "an object (glTF section 3.12)");
      });
    }
    check_everywhere(member, in_extras || key == "extras", path, file);
    path.pop_back();
  }
}

// Particular checks -------------------------------------------------------

template <class CheckObject>
void for_each_object(const JsonValue& root, const char* array, CheckObject check) {
  const JsonValue* objects = json_member(root, array);
  if (!objects) return;  // its type was checked with kRoot
  for (size_t i = 0; i < objects->items.size(); ++i) {
    JsonPath path = {{array, 0}, {"", i}};
    check(objects->items[i], path);
  }
}

// tinygltf decodes a data URI and, when its length differs from byteLength,
// reports a failed decode quoting the whole URI.
void check_data_uris(const JsonValue& root, const std::string& file) {
  for_each_object(root, "buffers", [&](const JsonValue& buffer, const JsonPath& path) {
    const JsonValue* uri = json_member(buffer, "uri");
    if (!uri || uri->text.compare(0, 5, "data:") != 0) return;
    std::vector<unsigned char> data;
    std::string mime;
    if (!tinygltf::DecodeDataURI(&data, mime, uri->text, 0, false))
      throw gltf_error(file, label(path) + "'s data URI is not base64 data of a type tinygltf reads "
                                           "(data:application/octet-stream;base64,...)");
    const JsonValue* length = json_member(buffer, "byteLength");
    int64_t n = 0;
    if (length && json_integer_in(*length, 0, kSizeMax, &n) && uint64_t(n) != data.size())
      throw gltf_error(file, label(path) + "'s byteLength " + std::to_string(n) + " differs from the " +
                                 std::to_string(data.size()) + " bytes of its data URI");
  });
}

void check_perspective_cameras(const JsonValue& root, const std::string& file) {
  for_each_object(root, "cameras", [&](const JsonValue& camera, const JsonPath& path) {
    const JsonValue* type = json_member(camera, "type");
    if (!type || type->text != "perspective") return;
    const JsonValue* perspective = json_member(camera, "perspective");
    if (!perspective) throw gltf_error(file, label(path) + " is perspective but has no perspective object");
    if (!json_member(*perspective, "yfov"))
      throw gltf_error(file, label(path) + " is perspective but has no perspective.yfov");
  });
}

// Section 3.5.3: a node's transform is its matrix or its translation,
// rotation and scale, never both (tinygltf would take the matrix and
// ignore the rest); its skin exists (tinygltf keeps a dangling index).
void check_nodes(const JsonValue& root, const std::string& file) {
  const JsonValue* skins = json_member(root, "skins");
  const size_t skin_count = skins && is(*skins, JsonValue::Kind::array) ? skins->items.size() : 0;
  for_each_object(root, "nodes", [&](const JsonValue& node, const JsonPath& path) {
    if (json_member(node, "matrix")) {
      for (const char* trs : {"translation", "rotation", "scale"})
        if (json_member(node, trs))
          throw gltf_error(file, label(path) + " has both a matrix and a " + trs + "; glTF allows one or the other");
    }
    const JsonValue* skin = json_member(node, "skin");
    int64_t index = 0;
    if (skin && json_integer_in(*skin, 0, kIntMax, &index) && uint64_t(index) >= skin_count)
      throw gltf_error(file, label(path) + " refers to skin " + std::to_string(index) + ", which does not exist (the file has " +
                                 std::to_string(skin_count) + (skin_count == 1 ? " skin)" : " skins)"));
  });
}

}  // namespace

void check_gltf_json(const JsonValue& root, const std::string& path) {
  if (!is(root, JsonValue::Kind::object)) return;  // tinygltf says so
  JsonPath at;
  check_members(root, kRoot, at, path);
  check_everywhere(root, false, at, path);
  check_data_uris(root, path);
  check_perspective_cameras(root, path);
  check_nodes(root, path);
}

}  // namespace ps
