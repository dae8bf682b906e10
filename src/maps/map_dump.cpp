#include "maps/map_dump.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "image/exr_io.h"
#include "image/false_colour.h"
#include "image/png_preview.h"
#include "util/error.h"
#include "util/exact_text.h"

namespace ps {

namespace {

using Metadata = std::vector<std::pair<std::string, std::string>>;

void write_map_files(const PixelMap& map, const std::string& path_stem, Metadata metadata) {
  check_pixel_map(map, path_stem);
  Image values(map.width, map.height);
  for (size_t i = 0; i < map.size(); ++i) {
    const float v = map.valid[i] ? float(map.value[i]) : 0.0f;
    for (size_t c = 0; c < 3; ++c) values.rgb[3 * i + c] = v;
  }
  values.metadata = std::move(metadata);
  write_exr(path_stem + ".exr", values);
  // The false colour is already the colour to show: exposure 0.
  write_png_preview(path_stem + ".png", false_colour(map.value, map.width, map.height, map.valid), 0.0);
}

Metadata map_metadata(const PixelMap& map, const std::string& name) {
  return {{"map", name}, {"valid_pixels", std::to_string(valid_range(map).count)}};
}

}  // namespace

void dump_pixel_map(const PixelMap& map, const std::string& name, const std::string& path_stem) {
  write_map_files(map, path_stem, map_metadata(map, name));
}

void dump_importance_maps(const ImportanceMaps& maps, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunError(dir + ": cannot create directory: " + ec.message());
  const std::pair<const char*, const PixelMap*> dumped[] = {
      {"visual_raw", &maps.visual_raw}, {"visual", &maps.visual}, {"density_raw", &maps.density_raw},
      {"density", &maps.density},       {"scale", &maps.scale},   {"scalar", &maps.scalar},
  };
  for (const auto& [name, map] : dumped) {
    Metadata metadata = map_metadata(*map, name);
    metadata.push_back({"density_was_zero", maps.density_was_zero ? "1" : "0"});
    metadata.push_back({"rho_mid", exact_text(maps.rho_mid)});
    metadata.push_back({"scale_was_flat", maps.scale_was_flat ? "1" : "0"});
    write_map_files(*map, dir + "/" + name, std::move(metadata));
  }
}

void dump_photon_distribution(const std::vector<double>& photons_per_pixel, int width, int height,
                              const std::string& path_stem) {
  PixelMap map(width, height);
  if (photons_per_pixel.size() != map.size())
    throw std::invalid_argument("photon distribution: " + std::to_string(photons_per_pixel.size()) +
                                " counts for a " + std::to_string(width) + " x " + std::to_string(height) +
                                " image");
  map.value = photons_per_pixel;
  map.valid.assign(map.size(), 1);
  write_map_files(map, path_stem, map_metadata(map, "photon_distribution"));
}

}  // namespace ps
