// The photon-path exchange files of `trace-photons` (notes/formats.md,
// "Photon paths"): `.u`, the primary-sample vectors that drive photon
// paths, and `.photons`, the deposits those paths leave. Little-endian,
// each with a header (magic, version, counts) and fixed-size records, the
// values assembled byte by byte as in io/rays_hits.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "math/rgb.h"
#include "math/vec3.h"

namespace ps {

constexpr char kPrimarySamplesMagic[8] = {'P', 'S', '-', 'U', 'V', 'E', 'C', 'S'};
constexpr char kPhotonDepositsMagic[8] = {'P', 'S', '-', 'P', 'H', 'O', 'T', 'S'};
constexpr uint32_t kPhotonPathsVersion = 1;
constexpr size_t kPrimarySamplesHeaderBytes = 24;  // magic, u32 version, u32 dimension, u64 paths
constexpr size_t kPhotonDepositsHeaderBytes = 32;  // magic, u32 version, u32 max depth, u64 paths, u64 deposits
constexpr size_t kPhotonDepositRecordBytes = 72;

// Primary-sample vectors: path k's numbers are u[k * dimension ... + dimension - 1],
// each a float32 in [0, 1).
struct PrimarySamples {
  uint32_t dimension = 0;  // numbers per path, 5 + 4 x max depth (sppm/photon_path.h)
  uint64_t paths = 0;
  std::vector<float> u;    // paths x dimension
};

// One deposit of one path, in path order and, within a path, bounce order.
struct PhotonDepositRecord {
  uint64_t path = 0;      // index of the path in the .u file
  int32_t bounce = 0;     // surface hit of the path, 0 the first after the emitter
  int32_t triangle = -1;  // triangle it landed on (numbered as in "Rays and hits")
  Vec3 p;                 // x_p, float32
  Vec3 wi;                // w_p, unit, towards where the photon came from, float32
  Rgb flux;               // phi_p before 1/F, float64 (the renderer's double)
  double shading = 1.0;   // max(0, w_p . n_s) / |w_p . n_g| at x_p, float64
};

struct PhotonDeposits {
  uint32_t max_depth = 0;  // surface hits per path at most; every bounce is below it
  uint64_t paths = 0;      // paths traced, those without a deposit included
  std::vector<PhotonDepositRecord> deposits;
};

// Throws InputError "<path>: ..." (exit 2) for a missing or non-regular
// file, a wrong magic or version, a dimension of 0, a size other than
// header + paths x dimension x 4 bytes, or, naming path and coordinate, a
// number that is not finite or not in [0, 1).
PrimarySamples read_primary_samples(const std::string& path);

// Throws RunError "<path>: ..." when the file cannot be written.
void write_primary_samples(const std::string& path, const PrimarySamples& samples);

// Throws InputError "<path>: ..." for a missing or non-regular file, a wrong
// magic or version, a size other than header + deposits x 72 bytes, or,
// naming the deposit: a path index not below `paths` or out of order, a
// bounce not in [0, max depth) or out of order within its path, a negative
// triangle, a non-finite value, a negative flux or shading.
PhotonDeposits read_photon_deposits(const std::string& path);

// Throws RunError "<path>: ..." when the file cannot be written.
void write_photon_deposits(const std::string& path, const PhotonDeposits& deposits);

}  // namespace ps
