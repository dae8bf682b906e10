// The .rays / .hits files: exact bytes, round trips and every refusal.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "binary_files.h"
#include "io/rays_hits.h"
#include "util/error.h"
#include "ray_helpers.h"

namespace ps {
namespace {

using test::make_ray;

using testing::file_bytes;
using testing::input_error;
using testing::write_bytes;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "photonshoot_rays_hits_" + name; }

TEST(RaysHits, RayRecordBytesAreLittleEndianFloat32) {
  std::string path = temp_path("one.rays");
  write_rays(path, {make_ray({1, -2, 0.5f}, {0, 0, 1}, 0, kInfinity)});
  // 1.0f = 0x3f800000, -2.0f = 0xc0000000, 0.5f = 0x3f000000, +inf = 0x7f800000.
  const std::vector<unsigned char> expected = {
      0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x00, 0xc0, 0x00, 0x00, 0x00, 0x3f,  // origin
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3f,  // direction
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x7f,                          // tmin, tmax
  };
  EXPECT_EQ(file_bytes(path), expected);
  std::remove(path.c_str());
}

TEST(RaysHits, HitRecordBytesAreLittleEndian) {
  std::string path = temp_path("two.hits");
  HitRecord hit{2.5f, 258};
  write_hits(path, {hit, HitRecord()});
  // 2.5f = 0x40200000, 258 = 0x00000102; a miss: +inf, -1 = 0xffffffff.
  const std::vector<unsigned char> expected = {0x00, 0x00, 0x20, 0x40, 0x02, 0x01, 0x00, 0x00,
                                               0x00, 0x00, 0x80, 0x7f, 0xff, 0xff, 0xff, 0xff};
  EXPECT_EQ(file_bytes(path), expected);
  std::remove(path.c_str());
}

TEST(RaysHits, RoundTrips) {
  std::vector<Ray> rays = {make_ray({1e-30f, -3.25f, 1e30f}, {0.6f, -0.8f, 0}, 0.125f, 7),
                           make_ray({0, 0, 0}, {0, -1, 0}, 0, kInfinity),
                           make_ray({-1, 2, -3}, {0.36f, 0.48f, 0.8f}, 1e-6f, 1e-5f)};
  std::string rpath = temp_path("trip.rays");
  write_rays(rpath, rays);
  std::vector<Ray> back = read_rays(rpath);
  ASSERT_EQ(back.size(), rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    EXPECT_EQ(back[i].o, rays[i].o);
    EXPECT_EQ(back[i].d, rays[i].d);
    EXPECT_EQ(back[i].tmin, rays[i].tmin);
    EXPECT_EQ(back[i].tmax, rays[i].tmax);
  }
  std::vector<HitRecord> hits = {{1.5f, 0}, {kInfinity, -1}, {3e-7f, 2147483647}};
  std::string hpath = temp_path("trip.hits");
  write_hits(hpath, hits);
  std::vector<HitRecord> hback = read_hits(hpath);
  ASSERT_EQ(hback.size(), hits.size());
  for (size_t i = 0; i < hits.size(); ++i) {
    EXPECT_EQ(hback[i].t, hits[i].t);
    EXPECT_EQ(hback[i].triangle, hits[i].triangle);
  }
  // Empty files are valid: zero records.
  write_rays(rpath, {});
  EXPECT_TRUE(read_rays(rpath).empty());
  std::remove(rpath.c_str());
  std::remove(hpath.c_str());
}

TEST(RaysHits, SizeNotAMultipleOfTheRecordIsRefused) {
  std::string path = temp_path("short.rays");
  write_bytes(path, std::vector<unsigned char>(33, 0));
  EXPECT_EQ(input_error([&] { read_rays(path); }),
            path + ": size 33 is not a multiple of 32 bytes (8 float32 per ray)");
  write_bytes(path, std::vector<unsigned char>(12, 0));
  EXPECT_EQ(input_error([&] { read_hits(path); }),
            path + ": size 12 is not a multiple of 8 bytes (float32 t and int32 triangle per hit)");
  std::remove(path.c_str());
}

TEST(RaysHits, BadRaysAreRefusedByIndex) {
  std::string path = temp_path("bad.rays");
  Ray good = make_ray({0, 0, 0}, {1, 0, 0}, 0, kInfinity);
  write_rays(path, {good, make_ray({0, kInfinity, 0}, {1, 0, 0}, 0, 1)});
  EXPECT_EQ(input_error([&] { read_rays(path); }), path + ": ray 1 has a non-finite origin");
  write_rays(path, {good, good, make_ray({0, 0, 0}, {0, 0, 0}, 0, 1)});
  EXPECT_EQ(input_error([&] { read_rays(path); }), path + ": ray 2 has a zero or non-finite direction");
  write_rays(path, {make_ray({0, 0, 0}, {std::nanf(""), 0, 1}, 0, 1)});
  EXPECT_EQ(input_error([&] { read_rays(path); }), path + ": ray 0 has a zero or non-finite direction");
  write_rays(path, {make_ray({std::nanf(""), 0, 0}, {0, 0, 1}, 0, 1)});
  EXPECT_EQ(input_error([&] { read_rays(path); }), path + ": ray 0 has a non-finite origin");
  write_rays(path, {make_ray({0, 0, 0}, {0, 0, 1}, std::nanf(""), 1)});
  EXPECT_EQ(input_error([&] { read_rays(path); }), path + ": ray 0 has a NaN tmin or tmax");
  // +inf tmax is the ordinary unbounded ray.
  write_rays(path, {good});
  EXPECT_EQ(read_rays(path)[0].tmax, kInfinity);
  std::remove(path.c_str());
}

// notes/formats.md, "Rays and hits": directions are normalized, and t is measured
// in their lengths; a longer one would report t in the wrong unit.
TEST(RaysHits, DirectionsNotOfUnitLengthAreRefused) {
  std::string path = temp_path("non_unit.rays");
  Ray good = make_ray({0, 0, 0}, {0.6f, 0.8f, 0}, 0, kInfinity);
  write_rays(path, {good, make_ray({0, 0, 0}, {2, 0, 0}, 0, 1)});
  EXPECT_EQ(input_error([&] { read_rays(path); }),
            path + ": ray 1 has direction (2, 0, 0) of length 2; directions must be normalized (length 1 within 0.0001)");
  // The tolerance, 1e-4, on both sides.
  write_rays(path, {make_ray({0, 0, 0}, {0, 0, 1.00008f}, 0, 1), make_ray({0, 0, 0}, {0, -0.99992f, 0}, 0, 1)});
  EXPECT_EQ(read_rays(path).size(), 2u);
  write_rays(path, {good, good, make_ray({0, 0, 0}, {0, 0, 1.00012f}, 0, 1)});
  EXPECT_NE(input_error([&] { read_rays(path); }).find(path + ": ray 2 has direction (0, 0, 1.00012)"), std::string::npos);
  write_rays(path, {make_ray({0, 0, 0}, {0, 0.99988f, 0}, 0, 1)});
  EXPECT_NE(input_error([&] { read_rays(path); }).find(path + ": ray 0 has direction"), std::string::npos);
  std::remove(path.c_str());
}

TEST(RaysHits, MissingFileAndUnwritablePath) {
  std::string missing = temp_path("does_not_exist.rays");
  EXPECT_EQ(input_error([&] { read_rays(missing); }), missing + ": cannot open file: No such file or directory");
  EXPECT_EQ(input_error([&] { read_hits(missing); }), missing + ": cannot open file: No such file or directory");
  std::string unwritable = "/dev/null/x.hits";  // a missing directory would be made (util/atomic_file.h)
  try {
    write_hits(unwritable, {HitRecord()});
    ADD_FAILURE() << "write_hits did not throw";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(unwritable + ": ", 0), 0u) << e.what();
  }
  EXPECT_THROW(write_rays(unwritable, {}), RunError);
}

TEST(RaysHits, ToRecord) {
  Hit h;
  h.t = 2.5f;
  h.triangle = 9;
  HitRecord found = to_record(h, true);
  EXPECT_EQ(found.t, 2.5f);
  EXPECT_EQ(found.triangle, 9);
  HitRecord miss = to_record(h, false);
  EXPECT_EQ(miss.t, kInfinity);
  EXPECT_EQ(miss.triangle, -1);
}

}  // namespace
}  // namespace ps
