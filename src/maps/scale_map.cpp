#include "maps/scale_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "maps/median_filter.h"
#include "paper/importance_equations.h"

namespace ps {

double middle_density(const PixelMap& density, RhoMid reading) {
  check_pixel_map(density, "Eq. (9) rho_mid");
  const ValidRange range = valid_range(density);
  if (range.count == 0) return 0;
  switch (reading) {
    case RhoMid::mean: {
      double sum = 0;
      for (size_t i = 0; i < density.size(); ++i)
        if (density.valid[i]) sum += density.value[i];
      // A rounded mean of equal values can land an ulp above them all.
      return std::clamp(sum / double(range.count), range.min, range.max);
    }
    case RhoMid::median: {
      std::vector<double> values;
      values.reserve(range.count);
      for (size_t i = 0; i < density.size(); ++i)
        if (density.valid[i]) values.push_back(density.value[i]);
      return median_in_place(values.data(), values.data() + values.size());
    }
    case RhoMid::mid_range:
      return range.min / 2 + range.max / 2;  // halves: no overflow
  }
  throw std::invalid_argument("Eq. (9): unknown rho_mid reading");
}

ScaleMap scale_map(const PixelMap& density, double delta, double k, RhoMid reading) {
  check_scale_parameters(delta, k);
  check_pixel_map(density, "Eq. (9) scale map");
  for (size_t i = 0; i < density.size(); ++i)
    if (density.valid[i] && !(density.value[i] >= 0 && std::isfinite(density.value[i])))
      throw std::invalid_argument("Eq. (9): densities must be finite and >= 0");
  ScaleMap out{PixelMap(density.width, density.height), middle_density(density, reading), false};
  out.flat = out.rho_mid == 0;
  for (size_t i = 0; i < density.size(); ++i) {
    if (!density.valid[i]) continue;
    // rho_mid = 0: no information, S = 1 (notes/equations.md, Eq. (9)).
    out.map.value[i] = out.flat ? 1.0 : scale_value(density_ratio(density.value[i], out.rho_mid), delta, k);
    out.map.valid[i] = 1;
  }
  return out;
}

}  // namespace ps
