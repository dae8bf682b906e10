// The map stage of the paper's method (Sections 3.1-3.3, Fig. 2): from one
// eye pass's hit points and the SPPM statistics after the uniform (UPS)
// passes, the scalar importance map M that the contribution function
// F(p) = M(p) U(p) / f samples by. Every intermediate map is kept, raw and
// processed, for the dumps (map_dump.h) and the tests:
//
//   hit points --Eq. (8)--> visual_raw --clamp--> visual_clamped --median--> visual  (V)
//   N, R       --N/(pi R^2)--> density_raw --power law, median--> density           (D')
//   density    --Eq. (9)--> scale (S);   visual, scale --Eq. (10)--> scalar (M)
//
// All maps are valid at the pixels that hold a hit point.
#pragma once

#include <cstdint>
#include <vector>

#include "hitpoints/hit_point.h"
#include "maps/pixel_map.h"
#include "maps/scale_map.h"
#include "paper/sppm_equations.h"
#include "util/option_table.h"

namespace ps {

// The paper's values (Sections 3.1, 3.2); the median window is not given
// (notes/equations.md: 3x3 by default). Those the command line sets default to
// the option table's (util/option_table.h).
struct ImportanceMapSettings {
  double clamp_lo = 0.10, clamp_hi = 0.85;  // "10-85 % of the original range"
  int median_window = option_default<int>(option::median_window);  // for V and for D'
  double density_exponent = 0.7;            // D' = (D / D_max)^0.7
  double delta = option_default<double>(option::delta);  // Eq. (9)
  double k = option_default<double>(option::k);          // Eq. (9)
  RhoMid rho_mid = option_default<RhoMid>(option::rho_mid);  // Eq. (9)'s "average density"
};

struct ImportanceMaps {
  PixelMap visual_raw;      // Eq. (8), Fig. 2 (a)
  PixelMap visual_clamped;  // normalized, clamped to [clamp_lo, clamp_hi]
  PixelMap visual;          // V: clamped, then median filtered, Fig. 2 (b)
  PixelMap density_raw;     // D = N / (pi R^2)
  PixelMap density;         // D': power law, then median filtered, Fig. 2 (c)
  PixelMap scale;           // S, Eq. (9), Fig. 2 (d)
  PixelMap scalar;          // M, Eq. (10), Fig. 2 (e)
  bool density_was_zero = false;  // D_max = 0: no photon reached a visible point
  bool scale_was_flat = false;    // rho_mid = 0: S = 1 everywhere, M = V (warn)
  double rho_mid = 0;             // Eq. (9)'s middle density, for the run's log
};

// Builds every map. hit_points: one eye pass (at most one per pixel, pixel
// indices in width x height); d: Eq. (8)'s neighbour radius, R_0;
// ups_statistics: the per-pixel SPPM statistics after the UPS passes,
// width * height of them. Parameter errors (d, settings, sizes) throw
// std::invalid_argument from the step that owns the parameter.
ImportanceMaps build_importance_maps(const std::vector<HitPoint>& hit_points, int width, int height, double d,
                                     const std::vector<SppmPixelStats>& ups_statistics,
                                     const ImportanceMapSettings& settings);

}  // namespace ps
