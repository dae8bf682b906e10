#include "scene/gltf_accessors.h"

#include <cmath>
#include <cstring>
#include <new>
#include <sstream>

#include "scene/gltf_error.h"

namespace ps {
namespace {

// The most elements one accessor may hold. A sparse accessor without a
// buffer view has no bytes in the file to bound its count, so an absurd
// count would otherwise become an absurd allocation.
constexpr size_t kMaxAccessorCount = size_t(1) << 26;

std::string accessor_name(int index) { return "accessor " + std::to_string(index); }

const char* component_type_name(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "DOUBLE";
    default: return "an unknown type";
  }
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}

// Bytes per unsigned index component, 0 for any other component type.
size_t unsigned_index_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return 4;
    default: return 0;
  }
}

// glTF buffers are little-endian (section 3.6.2.2); decoding byte by byte
// keeps the reader right on any host.
uint32_t read_unsigned_le(const unsigned char* p, size_t size) {
  uint32_t v = 0;
  for (size_t b = 0; b < size; ++b) v |= uint32_t(p[b]) << (8 * b);
  return v;
}

float read_float_le(const unsigned char* p) {
  uint32_t bits = read_unsigned_le(p, 4);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

struct ByteSpan {
  const unsigned char* data = nullptr;
  size_t size = 0;
};

// The bytes of buffer view `view_index`, once the view and its buffer exist
// and the view lies inside the buffer.
ByteSpan view_bytes(const tinygltf::Model& model, int view_index, const std::string& referrer,
                    const std::string& path) {
  if (view_index < 0 || size_t(view_index) >= model.bufferViews.size())
    throw gltf_error(path, referrer + " refers to buffer view " + std::to_string(view_index) +
                               ", which does not exist");
  const tinygltf::BufferView& view = model.bufferViews[size_t(view_index)];
  std::string view_name = "buffer view " + std::to_string(view_index);
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
    throw gltf_error(path, view_name + " refers to buffer " + std::to_string(view.buffer) +
                               ", which does not exist");
  const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    std::ostringstream s;
    s << view_name << " (bytes " << view.byteOffset << " to " << view.byteOffset << " + "
      << view.byteLength << ") lies outside buffer " << view.buffer << " (" << data.size()
      << " bytes)";
    throw gltf_error(path, s.str());
  }
  return {data.data() + view.byteOffset, view.byteLength};
}

// Whether `count` elements of `element_size` bytes, `stride` bytes apart
// from `offset`, fit in `length` bytes: offset + stride * (count - 1) +
// element_size <= length, arranged so that no term can overflow. stride is
// never 0: callers pass the view's nonzero byteStride or the element size.
bool elements_fit(size_t offset, size_t stride, size_t count, size_t element_size, size_t length) {
  if (count == 0) return true;
  if (offset > length || element_size > length - offset) return false;
  return count - 1 <= (length - offset - element_size) / stride;
}

// Section 3.6.2.4: an element lies wholly within its stride, so elements
// never overlap, and every component starts at a multiple of its size
// within its buffer, so the bytes are read as written.
void check_layout(const tinygltf::Model& model, int index, size_t element_size, size_t component_size,
                  size_t stride, const std::string& path) {
  const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
  const tinygltf::BufferView& view = model.bufferViews[size_t(accessor.bufferView)];
  std::string name = accessor_name(index);
  std::string view_name = "buffer view " + std::to_string(accessor.bufferView);
  if (stride < element_size)
    throw gltf_error(path, name + "'s elements of " + std::to_string(element_size) + " bytes do not fit in " +
                               view_name + "'s byteStride " + std::to_string(stride));
  if (accessor.byteOffset % component_size != 0)
    throw gltf_error(path, name + "'s byteOffset " + std::to_string(accessor.byteOffset) +
                               " is not a multiple of its component size " + std::to_string(component_size));
  if (view.byteOffset % component_size != 0)
    throw gltf_error(path, name + ": " + view_name + "'s byteOffset " + std::to_string(view.byteOffset) +
                               " is not a multiple of the accessor's component size " +
                               std::to_string(component_size));
}

void copy_base_elements(const tinygltf::Model& model, int index, size_t element_size, size_t component_size,
                        std::vector<unsigned char>& out, const std::string& path) {
  const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
  ByteSpan view = view_bytes(model, accessor.bufferView, accessor_name(index), path);
  // byteStride 0 (or absent) means tightly packed (section 3.6.2.4).
  size_t stride = model.bufferViews[size_t(accessor.bufferView)].byteStride;
  if (stride == 0) stride = element_size;
  check_layout(model, index, element_size, component_size, stride, path);
  if (!elements_fit(accessor.byteOffset, stride, accessor.count, element_size, view.size))
    throw gltf_error(path, accessor_name(index) + " reads past the end of buffer view " +
                               std::to_string(accessor.bufferView));
  for (size_t i = 0; i < accessor.count; ++i)
    std::memcpy(&out[i * element_size], view.data + accessor.byteOffset + i * stride, element_size);
}

// Section 3.6.2.3: `count` (index, value) pairs replace elements of the
// base data; both arrays are tightly packed in their own views.
void apply_sparse(const tinygltf::Model& model, int index, size_t element_size, size_t component_size,
                  std::vector<unsigned char>& out, const std::string& path) {
  const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
  const auto& sparse = accessor.sparse;
  std::string name = accessor_name(index);
  if (sparse.count < 1 || size_t(sparse.count) > accessor.count)
    throw gltf_error(path, name + "'s sparse count " + std::to_string(sparse.count) +
                               " is not between 1 and its count " + std::to_string(accessor.count));
  size_t index_size = unsigned_index_size(sparse.indices.componentType);
  if (index_size == 0)
    throw gltf_error(path, name + "'s sparse indices have component type " +
                               component_type_name(sparse.indices.componentType) +
                               "; they must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    throw gltf_error(path, name + "'s sparse data has a negative byteOffset");

  size_t n = size_t(sparse.count);
  size_t index_offset = size_t(sparse.indices.byteOffset);
  size_t value_offset = size_t(sparse.values.byteOffset);
  ByteSpan indices = view_bytes(model, sparse.indices.bufferView, name + "'s sparse indices", path);
  ByteSpan values = view_bytes(model, sparse.values.bufferView, name + "'s sparse values", path);
  // Section 3.6.2.3: both start at a multiple of their component size.
  auto check_aligned = [&](const char* what, int view, size_t offset, size_t size) {
    size_t start = model.bufferViews[size_t(view)].byteOffset + offset;
    if (start % size != 0)
      throw gltf_error(path, name + "'s sparse " + what + " start at byte " + std::to_string(start) +
                                 " of their buffer, not a multiple of their component size " + std::to_string(size));
  };
  check_aligned("indices", sparse.indices.bufferView, index_offset, index_size);
  check_aligned("values", sparse.values.bufferView, value_offset, component_size);
  if (!elements_fit(index_offset, index_size, n, index_size, indices.size))
    throw gltf_error(path, name + "'s sparse indices read past the end of buffer view " +
                               std::to_string(sparse.indices.bufferView));
  if (!elements_fit(value_offset, element_size, n, element_size, values.size))
    throw gltf_error(path, name + "'s sparse values read past the end of buffer view " +
                               std::to_string(sparse.values.bufferView));

  uint32_t previous = 0;
  for (size_t k = 0; k < n; ++k) {
    uint32_t target = read_unsigned_le(indices.data + index_offset + k * index_size, index_size);
    if (target >= accessor.count)
      throw gltf_error(path, name + "'s sparse index " + std::to_string(target) + " (entry " +
                                 std::to_string(k) + ") is not below its count " +
                                 std::to_string(accessor.count));
    // Section 3.6.2.3: strictly increasing, so each element is replaced once.
    if (k > 0 && target <= previous)
      throw gltf_error(path, name + "'s sparse indices must strictly increase: entry " + std::to_string(k) + " is " +
                                 std::to_string(target) + ", after " + std::to_string(previous));
    previous = target;
    std::memcpy(&out[size_t(target) * element_size], values.data + value_offset + k * element_size,
                element_size);
  }
}

// The accessor's elements, tightly packed, sparse substitutions applied; all
// zeros where it has no buffer view (section 3.6.2.3).
std::vector<unsigned char> read_elements(const tinygltf::Model& model, int index, size_t element_size,
                                         size_t component_size, const std::string& path) {
  const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
  if (accessor.count > kMaxAccessorCount)
    throw gltf_error(path, accessor_name(index) + " has count " + std::to_string(accessor.count) +
                               ", more than the " + std::to_string(kMaxAccessorCount) +
                               " elements this reader accepts");
  std::vector<unsigned char> out;
  try {
    out.resize(accessor.count * element_size, 0);
  } catch (const std::bad_alloc&) {
    throw RunError(path + ": out of memory for " + accessor_name(index) + "'s " + std::to_string(accessor.count) +
                   " elements (" + std::to_string(accessor.count * element_size) + " bytes)");
  }
  if (accessor.bufferView != -1) copy_base_elements(model, index, element_size, component_size, out, path);
  if (accessor.sparse.isSparse) apply_sparse(model, index, element_size, component_size, out, path);
  return out;
}

void check_accessor_exists(const tinygltf::Model& model, int index, const std::string& path) {
  if (index < 0 || size_t(index) >= model.accessors.size())
    throw gltf_error(path, accessor_name(index) + " does not exist");
}

// Elements of a VEC3 FLOAT accessor holding `attribute` ("POSITION" or
// "NORMAL"), unchecked values.
std::vector<Vec3> read_float_vec3(const tinygltf::Model& model, int accessor, const std::string& path,
                                  const std::string& attribute, const std::string& plural) {
  check_accessor_exists(model, accessor, path);
  const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
  if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw gltf_error(path, accessor_name(accessor) + " (" + attribute + ") is " + type_name(a.type) + " of " +
                               component_type_name(a.componentType) + "; " + plural + " must be VEC3 of FLOAT");
  constexpr size_t kComponentSize = 4, kElementSize = 3 * kComponentSize;
  std::vector<unsigned char> bytes = read_elements(model, accessor, kElementSize, kComponentSize, path);
  std::vector<Vec3> values(a.count);
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* e = &bytes[i * kElementSize];
    values[i] = Vec3(read_float_le(e), read_float_le(e + 4), read_float_le(e + 8));
  }
  return values;
}

}  // namespace

std::vector<Vec3> read_positions(const tinygltf::Model& model, int accessor,
                                 const std::string& path) {
  std::vector<Vec3> positions = read_float_vec3(model, accessor, path, "POSITION", "positions");
  for (size_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    if (!is_finite(p)) {
      std::ostringstream s;
      s << accessor_name(accessor) << ", element " << i << ": position (" << p.x << ", " << p.y
        << ", " << p.z << ") is not finite";
      throw gltf_error(path, s.str());
    }
  }
  return positions;
}

std::vector<Vec3> read_normals(const tinygltf::Model& model, int accessor, const std::string& path) {
  std::vector<Vec3> normals = read_float_vec3(model, accessor, path, "NORMAL", "normals");
  for (size_t i = 0; i < normals.size(); ++i) {
    const Vec3 n = normals[i];
    double len = std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z);
    if (!is_finite(n) || !(len > 0)) {
      std::ostringstream s;
      s << accessor_name(accessor) << ", element " << i << ": normal (" << n.x << ", " << n.y << ", " << n.z
        << ") is " << (is_finite(n) ? "of zero length" : "not finite");
      throw gltf_error(path, s.str());
    }
    normals[i] = Vec3(Real(n.x / len), Real(n.y / len), Real(n.z / len));
  }
  return normals;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor,
                                   size_t vertex_count, const std::string& path) {
  check_accessor_exists(model, accessor, path);
  const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
  if (a.type != TINYGLTF_TYPE_SCALAR)
    throw gltf_error(path, accessor_name(accessor) + " (indices) is " + type_name(a.type) +
                               "; indices must be SCALAR");
  size_t size = unsigned_index_size(a.componentType);
  if (size == 0)
    throw gltf_error(path, accessor_name(accessor) + " (indices) has component type " +
                               component_type_name(a.componentType) +
                               "; indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  std::vector<unsigned char> bytes = read_elements(model, accessor, size, size, path);
  std::vector<uint32_t> indices(a.count);
  for (size_t i = 0; i < a.count; ++i) {
    uint32_t v = read_unsigned_le(&bytes[i * size], size);
    if (v >= vertex_count)
      throw gltf_error(path, accessor_name(accessor) + ", element " + std::to_string(i) +
                                 ": index " + std::to_string(v) + " is not below the vertex count " +
                                 std::to_string(vertex_count));
    indices[i] = v;
  }
  return indices;
}

}  // namespace ps
