#pragma once
// The binary files' numbers (.rays, .hits, .u, .photons; notes/formats.md):
// unsigned integers and IEEE-754 binary32 / binary64 values assembled in
// little-endian order by hand, so the host's byte order does not matter.
#include <cstdint>
#include <cstring>
#include <limits>

namespace ps {

static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4, "float must be IEEE binary32");
static_assert(std::numeric_limits<double>::is_iec559 && sizeof(double) == 8, "double must be IEEE binary64");

// The `bytes` (1-8) bytes at b, least significant first.
inline uint64_t load_le(const unsigned char* b, int bytes) {
  uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | uint64_t(b[i]);
  return v;
}

inline void store_le(uint64_t v, int bytes, unsigned char* b) {
  for (int i = 0; i < bytes; ++i) b[i] = (unsigned char)((v >> (8 * i)) & 0xffu);
}

inline uint32_t load_u32(const unsigned char* b) { return uint32_t(load_le(b, 4)); }
inline void store_u32(uint32_t v, unsigned char* b) { store_le(v, 4, b); }

inline float load_f32(const unsigned char* b) {
  const uint32_t u = load_u32(b);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

inline void store_f32(float f, unsigned char* b) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  store_u32(u, b);
}

inline double load_f64(const unsigned char* b) {
  const uint64_t u = load_le(b, 8);
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}

inline void store_f64(double d, unsigned char* b) {
  uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  store_le(u, 8, b);
}

}  // namespace ps
