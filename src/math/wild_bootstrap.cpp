#include "math/wild_bootstrap.h"

#include <cmath>
#include <stdexcept>

#include "math/rng.h"

namespace ps {

namespace {

constexpr uint64_t kBootstrapSeed = 0x77696c64'626f6f74ULL;

constexpr double kTieMargin = 1 - 1e-12;

}  // namespace

double self_normalized_sum(const std::vector<double>& terms) {
  double sum = 0, squares = 0;
  for (double x : terms) {
    sum += x;
    squares += x * x;
  }
  return squares > 0 ? sum / std::sqrt(squares) : 0.0;
}

double wild_bootstrap_p_value(const SelfNormalizedSum& sum, int draws, BootstrapWeights weights) {
  if (draws < 1) throw std::invalid_argument("wild bootstrap: needs at least one draw");
  const double root5 = std::sqrt(5.0);
  const bool mammen = weights == BootstrapWeights::mammen;
  const double w_low = mammen ? -(root5 - 1) / 2 : -1.0, w_high = mammen ? (root5 + 1) / 2 : 1.0;
  // P(w = w_low): (sqrt 5 + 1) / (2 sqrt 5) or 1/2, as a threshold on 32 random bits.
  const uint32_t low_below = mammen ? uint32_t((root5 + 1) / (2 * root5) * 4294967296.0) : 0x80000000u;

  const double observed = self_normalized_sum(sum.terms);
  // Reaching T: a relative 1e-12 short of it still counts (T itself, summed
  // in another order).
  const double reach = sum.two_sided ? std::abs(observed) * kTieMargin : observed - std::abs(observed) * (1 - kTieMargin);
  Rng rng(kBootstrapSeed, 0);
  int64_t hits = 0;
  for (int draw = 0; draw < draws; ++draw) {
    double total = 0, squares = 0;
    for (double x : sum.terms) {
      const double y = x * (rng.next_u32() < low_below ? w_low : w_high);
      total += y;
      squares += y * y;
    }
    const double T = squares > 0 ? total / std::sqrt(squares) : 0.0;
    hits += sum.two_sided ? std::abs(T) >= reach : T >= reach;
  }
  return double(hits + 1) / double(draws + 1);
}

}  // namespace ps
