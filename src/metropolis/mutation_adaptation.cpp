#include "metropolis/mutation_adaptation.h"

#include <cmath>
#include <string>

#include "util/error.h"

namespace ps {

MutationAdaptation::MutationAdaptation(double initial_d) : d_(initial_d) {
  if (!(initial_d >= kMinMutationSize && initial_d <= kMaxMutationSize))
    throw InputError("mutation size d must lie in [1e-4, 1e3], got " +
                     std::to_string(initial_d));
}

void MutationAdaptation::record(bool accepted) {
  ++mutations_;
  if (accepted) ++accepted_;
  d_ = adapted_mutation_size(d_, accepted_, mutations_);
}

double MutationAdaptation::acceptance_rate() const {
  if (mutations_ == 0) return 0;  // no mutation yet
  return double(accepted_) / double(mutations_);
}

}  // namespace ps
