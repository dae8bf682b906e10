#pragma once
// The binary file tests' helpers (test_rays_hits, test_trace_photons): a
// file's bytes, bytes written to a file, and the message of an InputError.
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "util/error.h"

namespace ps::testing {

inline std::vector<unsigned char> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// The InputError message of f(), or "" when it does not throw one.
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace ps::testing
