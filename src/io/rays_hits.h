// The .rays and .hits exchange files (notes/formats.md, "Rays and hits"): headerless
// little-endian arrays, 32 bytes per ray (8 float32: origin, direction,
// tmin, tmax) and 8 bytes per hit (float32 t, int32 triangle).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/hit.h"
#include "geometry/ray.h"

namespace ps {

constexpr size_t kRayRecordBytes = 32;
constexpr size_t kHitRecordBytes = 8;

struct HitRecord {
  float t = kInfinity;    // closest hit with tmin <= t <= tmax; +inf on a miss
  int32_t triangle = -1;  // triangle number, -1 on a miss
};

// Throws InputError "<path>: cannot open file: ...", "<path>: is a
// directory, not a regular file" (util/input_file.h), "<path>: size N is not
// a multiple of 32 bytes (8 float32 per ray)", or, naming the ray's index,
// for a non-finite origin, a zero or non-finite direction, a direction whose
// length is not 1 within 1e-4 (the format's directions are normalized), or
// a NaN tmin/tmax. The direction is kept as stored.
std::vector<Ray> read_rays(const std::string& path);

// Throws RunError "<path>: ..." when the file cannot be written.
void write_rays(const std::string& path, const std::vector<Ray>& rays);

// Throws InputError for a missing or non-regular file or a size not a
// multiple of 8.
std::vector<HitRecord> read_hits(const std::string& path);

// Throws RunError "<path>: ..." when the file cannot be written.
void write_hits(const std::string& path, const std::vector<HitRecord>& hits);

// The record of a query's result: +inf and -1 when nothing was found.
HitRecord to_record(const Hit& hit, bool found);

}  // namespace ps
