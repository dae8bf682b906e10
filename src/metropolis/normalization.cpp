#include "metropolis/normalization.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "paper/metropolis_equations.h"

namespace ps {

NormalizationEstimate::NormalizationEstimate(NormalizationMode mode, int freeze_after)
    : mode_(mode), freeze_after_(freeze_after) {}

NormalizationEstimate NormalizationEstimate::frozen_after(int iterations) {
  if (iterations < 1)
    throw std::invalid_argument("Eq. (11): f must be frozen after >= 1 iterations, got " +
                                std::to_string(iterations));
  return NormalizationEstimate(NormalizationMode::frozen, iterations);
}

NormalizationEstimate NormalizationEstimate::running() {
  return NormalizationEstimate(NormalizationMode::running, 0);
}

void NormalizationEstimate::add_uniform_path(double M_times_U) {
  if (!(M_times_U >= 0) || !std::isfinite(M_times_U))
    throw std::invalid_argument("Eq. (11): M * U must be finite and >= 0, got " +
                                std::to_string(M_times_U));
  if (frozen_) return;
  ++samples_;
  sum_ += M_times_U;
}

void NormalizationEstimate::end_iteration() {
  ++iterations_ended_;
  // A frozen f of 0 could never normalize anything: wait for a visible path.
  if (mode_ == NormalizationMode::frozen && !frozen_ && iterations_ended_ >= freeze_after_ &&
      available())
    frozen_ = true;
}

bool NormalizationEstimate::available() const { return normalization_factor(sum_, samples_) > 0; }

double NormalizationEstimate::value() const {
  double f = normalization_factor(sum_, samples_);  // Eq. (11)
  if (!(f > 0))
    throw std::logic_error("Eq. (11): f is not yet available (" + std::to_string(samples_) +
                           " uniform paths, none visible)");
  return f;
}

}  // namespace ps
