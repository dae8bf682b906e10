// The conformance set's files as tests read them (tests/test_conformance.cpp,
// tests/test_conformance_end_to_end.cpp): a --stats JSON file, a count in
// it, and the rows of a dump's hit_points.csv (notes/formats.md, "SPPM
// dumps").
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "math/rgb.h"
#include "math/vec3.h"
#include "util/json_reader.h"

namespace ps::testing {

inline JsonValue read_json(const std::string& path) {
  const std::string text = read_file_bytes(path);
  JsonParseResult r = parse_json(text.data(), text.size(), 16);
  if (!r.ok) ADD_FAILURE() << path << ": " << r.error;
  return r.root;
}

inline uint64_t json_count(const JsonValue& object, const std::string& key) {
  const JsonValue* v = json_member(object, key);
  if (!v) {
    ADD_FAILURE() << "no " << key;
    return 0;
  }
  return uint64_t(v->number);
}

// One hit point of hit_points.csv.
struct CsvHitPoint {
  int pixel = 0;
  Vec3 p, n;
  Rgb beta;
  uint32_t material = 0;
};

inline std::vector<CsvHitPoint> read_hit_points(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "pixel,x,y,px,py,pz,nx,ny,nz,beta_r,beta_g,beta_b,material") << path;
  std::vector<CsvHitPoint> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) f.push_back(cell);
    if (f.size() != 13) {
      ADD_FAILURE() << path << ": " << line;
      continue;
    }
    CsvHitPoint h;
    h.pixel = std::atoi(f[0].c_str());
    h.p = Vec3(std::strtof(f[3].c_str(), nullptr), std::strtof(f[4].c_str(), nullptr), std::strtof(f[5].c_str(), nullptr));
    h.n = Vec3(std::strtof(f[6].c_str(), nullptr), std::strtof(f[7].c_str(), nullptr), std::strtof(f[8].c_str(), nullptr));
    h.beta = Rgb(std::strtod(f[9].c_str(), nullptr), std::strtod(f[10].c_str(), nullptr), std::strtod(f[11].c_str(), nullptr));
    h.material = uint32_t(std::strtoul(f[12].c_str(), nullptr, 10));
    out.push_back(h);
  }
  return out;
}

}  // namespace ps::testing
