#include "maps/importance_maps.h"

#include <utility>

#include "maps/median_filter.h"
#include "maps/photon_density_map.h"
#include "maps/scalar_importance_map.h"
#include "maps/visual_importance_map.h"

namespace ps {

ImportanceMaps build_importance_maps(const std::vector<HitPoint>& hit_points, int width, int height, double d,
                                     const std::vector<SppmPixelStats>& ups_statistics,
                                     const ImportanceMapSettings& settings) {
  ImportanceMaps maps;
  // Section 3.1: V.
  maps.visual_raw = visual_importance_map(hit_points, width, height, d);
  maps.visual_clamped = clamp_importance_map(maps.visual_raw, settings.clamp_lo, settings.clamp_hi);
  maps.visual = median_filter(maps.visual_clamped, settings.median_window);

  // Section 3.2: D' from the UPS passes, at the same pixels as V.
  maps.density_raw = photon_density_map(ups_statistics, maps.visual_raw.valid, width, height);
  TransformedDensity transformed = transform_density_map(maps.density_raw, settings.density_exponent);
  maps.density_was_zero = transformed.density_was_zero;
  maps.density = median_filter(transformed.map, settings.median_window);

  // Section 3.2, Eq. (9): S.
  ScaleMap scale = scale_map(maps.density, settings.delta, settings.k, settings.rho_mid);
  maps.scale = std::move(scale.map);
  maps.scale_was_flat = scale.flat;
  maps.rho_mid = scale.rho_mid;

  // Section 3.3, Eq. (10): M.
  maps.scalar = scalar_importance_map(maps.visual, maps.scale);
  return maps;
}

}  // namespace ps
