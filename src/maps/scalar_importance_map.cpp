#include "maps/scalar_importance_map.h"

#include <algorithm>
#include <stdexcept>

#include "paper/importance_equations.h"

namespace ps {

PixelMap scalar_importance_map(const PixelMap& visual, const PixelMap& scale) {
  check_pixel_map(visual, "Eq. (10) visual importance");
  check_pixel_map(scale, "Eq. (10) scale");
  if (visual.width != scale.width || visual.height != scale.height || visual.valid != scale.valid)
    throw std::invalid_argument("Eq. (10): the visual importance and scale maps cover different pixels");
  const double v_max = valid_range(visual).max;
  const ValidRange s = valid_range(scale);
  PixelMap out(visual.width, visual.height);
  for (size_t i = 0; i < visual.size(); ++i) {
    if (!visual.valid[i]) continue;
    out.value[i] = scalar_importance(visual.value[i], v_max, scale.value[i], s.min, s.max);  // Eq. (10)
    out.valid[i] = 1;
  }
  return out;
}

std::vector<double> floored_scalar_importance(const PixelMap& scalar) {
  check_pixel_map(scalar, "scalar importance floor");
  const ValidRange range = valid_range(scalar);
  double floor_m = range.count ? range.min : 1.0;
  if (!(floor_m > 0)) floor_m = 1.0;
  std::vector<double> m(scalar.size());
  for (size_t p = 0; p < m.size(); ++p) m[p] = scalar.valid[p] ? std::max(scalar.value[p], floor_m) : floor_m;
  return m;
}

}  // namespace ps
