#include "paper/metropolis_equations.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ps {

namespace {

void check_target_value(double F, const char* which) {
  if (!(F >= 0) || !std::isfinite(F))
    throw std::invalid_argument(std::string("Eq. (12): ") + which +
                                " must be finite and >= 0, got " + std::to_string(F));
}

// The mutation's exponent 1/d + 1, d finite and > 0.
double checked_exponent(double d) {
  if (!(d > 0) || !std::isfinite(d))
    throw std::invalid_argument("mutation: size d must be finite and > 0, got " +
                                std::to_string(d));
  return 1.0 / d + 1.0;
}

}  // namespace

double acceptance_probability(double F_current, double F_proposed) {
  check_target_value(F_current, "F(P)");
  check_target_value(F_proposed, "F(P')");
  if (F_proposed == 0) return 0;
  // Only a re-evaluated state can have F(P) = 0: the first visible proposal
  // must be taken (notes/equations.md, Eq. (12)), the limit of F(P')/F(P) -> inf.
  if (F_current == 0) return 1;
  return std::min(1.0, F_proposed / F_current);  // Eq. (12)
}

double normalization_factor(double sum_of_MU, uint64_t n) {
  if (!(sum_of_MU >= 0) || !std::isfinite(sum_of_MU))
    throw std::invalid_argument("Eq. (11): the sum of M * U must be finite and >= 0, got " +
                                std::to_string(sum_of_MU));
  if (n == 0) return 0;  // no uniform path yet: "not available"
  return sum_of_MU / double(n);  // Eq. (11)
}

double mutation_offset(double xi, double d) {
  if (!(xi >= 0 && xi < 1))
    throw std::invalid_argument("mutation: xi must lie in [0, 1), got " + std::to_string(xi));
  // xi < 1 and an exponent > 1 keep s < 1; xi = 0 gives 0, never NaN.
  return std::pow(xi, checked_exponent(d));
}

float mutation_exponent_in_float(double d) { return float(checked_exponent(d)); }

double adapted_mutation_size(double d, uint64_t accepted, uint64_t m) {
  if (m == 0) throw std::invalid_argument("mutation adaptation: m = 0 mutations");
  if (accepted > m)
    throw std::invalid_argument("mutation adaptation: " + std::to_string(accepted) +
                                " accepted of " + std::to_string(m) + " mutations");
  if (!(d > 0) || !std::isfinite(d))
    throw std::invalid_argument("mutation adaptation: size d must be finite and > 0, got " +
                                std::to_string(d));
  double A = double(accepted) / double(m);
  double next = d + (A - kTargetAcceptanceRate) / double(m);
  return std::clamp(next, kMinMutationSize, kMaxMutationSize);
}

double chain_path_weight(double F_state, bool binary_target) {
  if (!(F_state > 0) || !std::isfinite(F_state))
    throw std::invalid_argument("Eq. (5): a recorded chain state needs F > 0, got " + std::to_string(F_state));
  return binary_target ? 1.0 : 1.0 / F_state;
}

}  // namespace ps
