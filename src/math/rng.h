// PCG32 (O'Neill 2014): the only source of random numbers. Deterministic
// for a seed and a stream, identical on every platform, so the same seed
// and arguments give the same image bit for bit.
#pragma once

#include <cstdint>

#include "math/real.h"

namespace ps {

// SplitMix64 finalizer: decorrelates seeds built from small integers
// (run seed, iteration, pass kind) before they reach PCG32.
inline uint64_t mix_seed(uint64_t a, uint64_t b) {
  uint64_t z = a * 0x9E3779B97F4A7C15ULL + b + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(uint64_t seed = 0, uint64_t stream = 0) { reseed(seed, stream); }

  void reseed(uint64_t seed, uint64_t stream = 0) {
    state_ = 0;
    inc_ = (stream << 1u) | 1u;
    next_u32();
    state_ += seed;
    next_u32();
  }

  uint32_t next_u32() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31u));
  }

  // Uniform in [0, 1): 24 random bits, so the float never rounds up to 1.
  Real uniform() { return Real(next_u32() >> 8) * Real(0x1p-24); }

  // Uniform double in [0, 1) with 53 random bits.
  double uniform_double() {
    uint64_t hi = next_u32(), lo = next_u32();
    return double(((hi << 32) | lo) >> 11) * 0x1p-53;
  }

 private:
  uint64_t state_ = 0, inc_ = 1;
};

}  // namespace ps
