// pixel_hash [--with-sigma] FILE...: one line per file, "<hash>  <file>",
// where the hash covers what a render computed and nothing it merely
// records: for an EXR its size and the R, G, B floats (not the header, whose
// render_seconds differs run to run) and, with --with-sigma, then the
// floats of its sigma layer when it has one; for any other file its bytes.
// FNV-1a, 64 bits, over: width and height as int32, then the floats as
// IEEE-754 binary32, row 0 first, R G B per pixel (sigma.R sigma.G sigma.B
// likewise), all little-endian (notes/formats.md, "Golden runs").
// Used by tests/pixel_hashes.sh to show that a change moved no pixel, and by
// tests/golden/make_golden.sh (with --with-sigma).
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "image/exr_io.h"
#include "util/error.h"

namespace {

struct Fnv1a {
  std::uint64_t h = 14695981039346656037ull;
  void add(const void* data, size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::uint32_t one = 1;
    if (*reinterpret_cast<const unsigned char*>(&one) != 1)
      throw ps::InputError("the hashes are defined on little-endian bytes; this host is big-endian");
    int first = 1;
    const bool with_sigma = argc > 1 && std::string(argv[1]) == "--with-sigma";
    if (with_sigma) ++first;
    for (int i = first; i < argc; ++i) {
      const std::string path = argv[i];
      Fnv1a hash;
      if (ends_with(path, ".exr")) {
        const ps::Image image = ps::read_exr(path);
        hash.add(&image.width, sizeof image.width);
        hash.add(&image.height, sizeof image.height);
        hash.add(image.rgb.data(), image.rgb.size() * sizeof(float));
        if (with_sigma) hash.add(image.sigma.data(), image.sigma.size() * sizeof(float));
      } else {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw ps::InputError(path + ": cannot open file");
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        hash.add(bytes.data(), bytes.size());
      }
      std::printf("%016llx  %s\n", static_cast<unsigned long long>(hash.h), path.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pixel_hash: %s\n", e.what());
    return 2;
  }
  return 0;
}
