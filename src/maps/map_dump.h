// Dumps of the map stage, the paper's Fig. 2 (a)-(e) and Fig. 3 (c): each
// map as a linear EXR (the values, for measurement) and a false-colour PNG
// (for looking at it).
#pragma once

#include <string>
#include <vector>

#include "maps/importance_maps.h"
#include "maps/pixel_map.h"

namespace ps {

// One map: <path_stem>.exr holds each pixel's value in R, G and B (invalid
// pixels 0, as in the map), with metadata "map" = name and "valid_pixels";
// <path_stem>.png shows the valid pixels through viridis from their min to
// their max, invalid ones black (image/false_colour.h).
// Throws RunError when a file cannot be written.
void dump_pixel_map(const PixelMap& map, const std::string& name, const std::string& path_stem);

// DIR/<name>.exr and DIR/<name>.png for visual_raw (Fig. 2 (a)), visual
// (2 (b)), density_raw, density (2 (c)), scale (2 (d)) and scalar (2 (e));
// creates DIR. The flags density_was_zero and scale_was_flat and rho_mid
// go into every EXR's metadata.
void dump_importance_maps(const ImportanceMaps& maps, const std::string& dir);

// The photon distribution map (Fig. 3 (c)): photons recorded per pixel,
// width * height counts (else std::invalid_argument), every pixel valid
// (0 photons is a value), as <path_stem>.exr and <path_stem>.png.
void dump_photon_distribution(const std::vector<double>& photons_per_pixel, int width, int height,
                              const std::string& path_stem);

}  // namespace ps
