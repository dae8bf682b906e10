#include "io/rays_hits.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/little_endian.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/input_file.h"

namespace ps {

namespace {

// notes/formats.md, "Rays and hits": directions are normalized, and t is reported
// in units of their length. Float rounding leaves a normalized direction
// within about 1e-7 of unit length; this tolerance refuses any other.
constexpr double kUnitTolerance = 1e-4;

// Whole or not at all (util/atomic_file.h).
void write_file(const std::string& path, const std::vector<unsigned char>& bytes) {
  AtomicFile out(path);
  out.write(bytes.data(), bytes.size());
  out.commit();
}

void check_size(const std::string& path, size_t size, size_t record, const char* what) {
  if (size % record != 0) {
    throw InputError(path + ": size " + std::to_string(size) + " is not a multiple of " + std::to_string(record) +
                     " bytes (" + what + ")");
  }
}

}  // namespace

std::vector<Ray> read_rays(const std::string& path) {
  std::vector<unsigned char> bytes = read_input_file(path);
  check_size(path, bytes.size(), kRayRecordBytes, "8 float32 per ray");
  std::vector<Ray> rays(bytes.size() / kRayRecordBytes);
  for (size_t i = 0; i < rays.size(); ++i) {
    const unsigned char* b = bytes.data() + i * kRayRecordBytes;
    float v[8];
    for (int k = 0; k < 8; ++k) v[k] = load_f32(b + 4 * k);
    Ray& r = rays[i];
    r.o = Vec3(v[0], v[1], v[2]);
    r.d = Vec3(v[3], v[4], v[5]);
    r.tmin = v[6];
    r.tmax = v[7];
    std::string ray = path + ": ray " + std::to_string(i);
    if (!is_finite(r.o)) throw InputError(ray + " has a non-finite origin");
    if (!is_finite(r.d) || (r.d.x == 0 && r.d.y == 0 && r.d.z == 0)) {
      throw InputError(ray + " has a zero or non-finite direction");
    }
    double length = std::sqrt(double(r.d.x) * r.d.x + double(r.d.y) * r.d.y + double(r.d.z) * r.d.z);
    if (!(std::abs(length - 1) <= kUnitTolerance)) {
      std::ostringstream s;
      s << ray << " has direction (" << r.d.x << ", " << r.d.y << ", " << r.d.z << ") of length " << length
        << "; directions must be normalized (length 1 within " << kUnitTolerance << ")";
      throw InputError(s.str());
    }
    if (std::isnan(r.tmin) || std::isnan(r.tmax)) throw InputError(ray + " has a NaN tmin or tmax");
  }
  return rays;
}

void write_rays(const std::string& path, const std::vector<Ray>& rays) {
  std::vector<unsigned char> bytes(rays.size() * kRayRecordBytes);
  for (size_t i = 0; i < rays.size(); ++i) {
    const Ray& r = rays[i];
    const float v[8] = {r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z, r.tmin, r.tmax};
    for (int k = 0; k < 8; ++k) store_f32(v[k], bytes.data() + i * kRayRecordBytes + 4 * k);
  }
  write_file(path, bytes);
}

std::vector<HitRecord> read_hits(const std::string& path) {
  std::vector<unsigned char> bytes = read_input_file(path);
  check_size(path, bytes.size(), kHitRecordBytes, "float32 t and int32 triangle per hit");
  std::vector<HitRecord> hits(bytes.size() / kHitRecordBytes);
  for (size_t i = 0; i < hits.size(); ++i) {
    const unsigned char* b = bytes.data() + i * kHitRecordBytes;
    hits[i].t = load_f32(b);
    hits[i].triangle = int32_t(load_u32(b + 4));
  }
  return hits;
}

void write_hits(const std::string& path, const std::vector<HitRecord>& hits) {
  std::vector<unsigned char> bytes(hits.size() * kHitRecordBytes);
  for (size_t i = 0; i < hits.size(); ++i) {
    unsigned char* b = bytes.data() + i * kHitRecordBytes;
    store_f32(hits[i].t, b);
    store_u32(uint32_t(hits[i].triangle), b + 4);
  }
  write_file(path, bytes);
}

HitRecord to_record(const Hit& hit, bool found) {
  HitRecord r;
  if (found) {
    r.t = hit.t;
    r.triangle = hit.triangle;
  }
  return r;
}

}  // namespace ps
