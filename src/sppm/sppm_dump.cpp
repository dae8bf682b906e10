#include "sppm/sppm_dump.h"

#include <cstdio>
#include <filesystem>

#include "image/exr_io.h"
#include "maps/map_dump.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/exact_text.h"

namespace ps {

namespace {

void write_hit_points_csv(const EyePass& eye, int width, const std::string& path) {
  AtomicFile f(path);
  f.write("pixel,x,y,px,py,pz,nx,ny,nz,beta_r,beta_g,beta_b,material\n");
  char row[512];
  for (const HitPoint& hp : eye.hit_points) {
    // %.9g round-trips a float exactly; %.17g a double.
    std::snprintf(row, sizeof row, "%d,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.17g,%.17g,%.17g,%u\n", hp.pixel,
                  hp.pixel % width, hp.pixel / width, hp.p.x, hp.p.y, hp.p.z, hp.n.x, hp.n.y, hp.n.z, hp.beta.r,
                  hp.beta.g, hp.beta.b, hp.material);
    f.write(row);
  }
  f.commit();
}

}  // namespace

void dump_sppm_state(const SppmRenderer& renderer, int width, int height, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunError(dir + ": cannot create directory: " + ec.message());
  write_hit_points_csv(renderer.last_eye_pass(), width, dir + "/hit_points.csv");
  Image radius(width, height), count(width, height), flux(width, height), flux_chain(width, height);
  const std::vector<SppmPixelStats>& px = renderer.pixel_stats();
  for (size_t p = 0; p < px.size(); ++p) {
    for (int c = 0; c < 3; ++c) {
      radius.rgb[3 * p + size_t(c)] = float(px[p].R);
      count.rgb[3 * p + size_t(c)] = float(px[p].N);
    }
    // tau of the UPS passes (the chain passes keep theirs apart: pooled_flux).
    flux.rgb[3 * p] = float(px[p].tau_uniform.r);
    flux.rgb[3 * p + 1] = float(px[p].tau_uniform.g);
    flux.rgb[3 * p + 2] = float(px[p].tau_uniform.b);
    flux_chain.rgb[3 * p] = float(px[p].tau_chain.r);
    flux_chain.rgb[3 * p + 1] = float(px[p].tau_chain.g);
    flux_chain.rgb[3 * p + 2] = float(px[p].tau_chain.b);
  }
  const std::string iterations = std::to_string(renderer.iterations());
  for (Image* im : {&radius, &count, &flux, &flux_chain}) im->metadata = {{"iterations", iterations}};
  write_exr(dir + "/radius.exr", radius);
  write_exr(dir + "/photon_count.exr", count);
  write_exr(dir + "/flux.exr", flux);
  if (renderer.has_chain()) {
    // With R and N_paths, this and its scale give the image's photon part:
    // pooled_flux (paper/sppm_equations.h) and the radiance estimate.
    flux_chain.metadata.emplace_back("image_scale", exact_text(renderer.chain_image_scale()));
    flux_chain.metadata.emplace_back("photon_paths", std::to_string(renderer.photon_paths()));
    write_exr(dir + "/flux_chain.exr", flux_chain);
  }
}

void dump_sppm_run(const SppmRenderer& renderer, const std::string& dir) {
  try {
    dump_sppm_state(renderer, renderer.width(), renderer.height(), dir);
    if (renderer.maps()) dump_importance_maps(*renderer.maps(), dir);
    dump_photon_distribution(renderer.photons_per_pixel(), renderer.width(), renderer.height(),
                             dir + "/photon_distribution");
  } catch (const RunError& e) {
    throw RunError("--dump " + dir + ": " + e.what());
  }
}

std::vector<std::string> sppm_dump_names(bool chain, bool maps) {
  std::vector<std::string> names = {"hit_points.csv", "radius.exr", "photon_count.exr", "flux.exr",
                                    "photon_distribution.exr", "photon_distribution.png"};
  if (chain) names.push_back("flux_chain.exr");
  if (maps)
    for (const char* map : {"visual_raw", "visual", "density_raw", "density", "scale", "scalar"})
      for (const char* extension : {".exr", ".png"}) names.push_back(std::string(map) + extension);
  return names;
}

}  // namespace ps
