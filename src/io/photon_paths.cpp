#include "io/photon_paths.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include "io/little_endian.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/input_file.h"

namespace ps {

namespace {

// Whole or not at all (util/atomic_file.h).
void write_file(const std::string& path, const std::vector<unsigned char>& bytes) {
  AtomicFile out(path);
  out.write(bytes.data(), bytes.size());
  out.commit();
}

// The magic and the version of a file of `kind`; bytes holds at least the header.
void check_magic_and_version(const std::string& path, const std::vector<unsigned char>& bytes, const char* magic,
                             size_t header, const char* kind) {
  if (bytes.size() < header || std::memcmp(bytes.data(), magic, 8) != 0)
    throw InputError(path + ": not a " + kind + " file (it does not start with the " + std::to_string(header) +
                     "-byte header of magic '" + std::string(magic, 8) + "')");
  const uint32_t version = uint32_t(load_le(bytes.data() + 8, 4));
  if (version != kPhotonPathsVersion)
    throw InputError(path + ": " + kind + " version " + std::to_string(version) + " (this program reads version " +
                     std::to_string(kPhotonPathsVersion) + ")");
}

std::string size_problem(const std::string& path, size_t size, size_t header, uint64_t records, size_t record,
                         const std::string& what) {
  return path + ": size " + std::to_string(size) + " bytes, but its header says " + std::to_string(records) + " " +
         what + " of " + std::to_string(record) + " bytes after the " + std::to_string(header) + "-byte header";
}

void put_vec3(const Vec3& v, unsigned char* b) {
  store_f32(v.x, b);
  store_f32(v.y, b + 4);
  store_f32(v.z, b + 8);
}

Vec3 get_vec3(const unsigned char* b) { return Vec3(load_f32(b), load_f32(b + 4), load_f32(b + 8)); }

}  // namespace

PrimarySamples read_primary_samples(const std::string& path) {
  std::vector<unsigned char> bytes = read_input_file(path);
  check_magic_and_version(path, bytes, kPrimarySamplesMagic, kPrimarySamplesHeaderBytes, "primary-sample (.u)");
  PrimarySamples s;
  s.dimension = uint32_t(load_le(bytes.data() + 12, 4));
  s.paths = load_le(bytes.data() + 16, 8);
  if (s.dimension == 0) throw InputError(path + ": its header says 0 numbers per path");
  const size_t body = bytes.size() - kPrimarySamplesHeaderBytes, record = 4 * size_t(s.dimension);
  // Divided, not multiplied: a header's path count times the record may overflow.
  if (body % record != 0 || body / record != s.paths)
    throw InputError(size_problem(path, bytes.size(), kPrimarySamplesHeaderBytes, s.paths, record, "paths"));
  s.u.resize(body / 4);
  for (size_t i = 0; i < s.u.size(); ++i) {
    const float v = load_f32(bytes.data() + kPrimarySamplesHeaderBytes + 4 * i);
    if (!(v >= 0.0f && v < 1.0f)) {  // NaN fails too
      std::ostringstream m;
      m << path << ": path " << i / s.dimension << ", u[" << i % s.dimension << "] = " << v
        << " is not a number in [0, 1)";
      throw InputError(m.str());
    }
    s.u[i] = v;
  }
  return s;
}

void write_primary_samples(const std::string& path, const PrimarySamples& s) {
  std::vector<unsigned char> bytes(kPrimarySamplesHeaderBytes + 4 * s.u.size());
  std::memcpy(bytes.data(), kPrimarySamplesMagic, 8);
  store_le(kPhotonPathsVersion, 4, bytes.data() + 8);
  store_le(s.dimension, 4, bytes.data() + 12);
  store_le(s.paths, 8, bytes.data() + 16);
  for (size_t i = 0; i < s.u.size(); ++i) store_f32(s.u[i], bytes.data() + kPrimarySamplesHeaderBytes + 4 * i);
  write_file(path, bytes);
}

PhotonDeposits read_photon_deposits(const std::string& path) {
  std::vector<unsigned char> bytes = read_input_file(path);
  check_magic_and_version(path, bytes, kPhotonDepositsMagic, kPhotonDepositsHeaderBytes, "photon-deposit (.photons)");
  PhotonDeposits d;
  d.max_depth = uint32_t(load_le(bytes.data() + 12, 4));
  d.paths = load_le(bytes.data() + 16, 8);
  const uint64_t count = load_le(bytes.data() + 24, 8);
  const size_t body = bytes.size() - kPhotonDepositsHeaderBytes;
  if (body % kPhotonDepositRecordBytes != 0 || body / kPhotonDepositRecordBytes != count)
    throw InputError(
        size_problem(path, bytes.size(), kPhotonDepositsHeaderBytes, count, kPhotonDepositRecordBytes, "deposits"));
  d.deposits.resize(body / kPhotonDepositRecordBytes);
  for (size_t i = 0; i < d.deposits.size(); ++i) {
    const unsigned char* b = bytes.data() + kPhotonDepositsHeaderBytes + i * kPhotonDepositRecordBytes;
    PhotonDepositRecord& r = d.deposits[i];
    r.path = load_le(b, 8);
    r.bounce = int32_t(uint32_t(load_le(b + 8, 4)));
    r.triangle = int32_t(uint32_t(load_le(b + 12, 4)));
    r.p = get_vec3(b + 16);
    r.wi = get_vec3(b + 28);
    r.flux = Rgb(load_f64(b + 40), load_f64(b + 48), load_f64(b + 56));
    r.shading = load_f64(b + 64);
    const std::string at = path + ": deposit " + std::to_string(i);
    if (r.path >= d.paths)
      throw InputError(at + " names path " + std::to_string(r.path) + " of " + std::to_string(d.paths));
    const PhotonDepositRecord* prev = i > 0 ? &d.deposits[i - 1] : nullptr;
    if (prev && (r.path < prev->path || (r.path == prev->path && r.bounce <= prev->bounce)))
      throw InputError(at + " is out of order (deposits go by path, then by bounce)");
    if (r.bounce < 0 || uint32_t(r.bounce) >= d.max_depth)
      throw InputError(at + " has bounce " + std::to_string(r.bounce) + ", not in [0, max depth " +
                       std::to_string(d.max_depth) + ")");
    if (r.triangle < 0) throw InputError(at + " has triangle " + std::to_string(r.triangle));
    if (!is_finite(r.p) || !is_finite(r.wi) || !r.flux.is_finite() || !std::isfinite(r.shading))
      throw InputError(at + " has a non-finite value");
    if (r.flux.r < 0 || r.flux.g < 0 || r.flux.b < 0 || r.shading < 0)
      throw InputError(at + " has a negative flux or shading");
  }
  return d;
}

void write_photon_deposits(const std::string& path, const PhotonDeposits& d) {
  std::vector<unsigned char> bytes(kPhotonDepositsHeaderBytes + kPhotonDepositRecordBytes * d.deposits.size());
  std::memcpy(bytes.data(), kPhotonDepositsMagic, 8);
  store_le(kPhotonPathsVersion, 4, bytes.data() + 8);
  store_le(d.max_depth, 4, bytes.data() + 12);
  store_le(d.paths, 8, bytes.data() + 16);
  store_le(d.deposits.size(), 8, bytes.data() + 24);
  for (size_t i = 0; i < d.deposits.size(); ++i) {
    unsigned char* b = bytes.data() + kPhotonDepositsHeaderBytes + i * kPhotonDepositRecordBytes;
    const PhotonDepositRecord& r = d.deposits[i];
    store_le(r.path, 8, b);
    store_le(uint32_t(r.bounce), 4, b + 8);
    store_le(uint32_t(r.triangle), 4, b + 12);
    put_vec3(r.p, b + 16);
    put_vec3(r.wi, b + 28);
    store_f64(r.flux.r, b + 40);
    store_f64(r.flux.g, b + 48);
    store_f64(r.flux.b, b + 56);
    store_f64(r.shading, b + 64);
  }
  write_file(path, bytes);
}

}  // namespace ps
