// Oracle dumps (--dump DIR) of one SPPM run, in the formats of
// notes/formats.md: the last iteration's hit points as CSV, and the
// per-pixel statistics R, N, tau as EXR images; with --dump-every, the same
// after every K-th iteration (sppm/progressive_run.h).
#pragma once

#include <string>
#include <vector>

#include "sppm/sppm_renderer.h"

namespace ps {

void dump_sppm_state(const SppmRenderer& renderer, int width, int height, const std::string& dir);

// Everything --dump writes for the renderer's current state into dir:
// dump_sppm_state, the maps of ours once built (maps/map_dump.h) and the
// photon distribution so far. A file that cannot be written throws
// RunError "--dump DIR: ..." naming it.
void dump_sppm_run(const SppmRenderer& renderer, const std::string& dir);

// The names of the files dump_sppm_run writes into its directory, for a
// method with a chain (`rapt`, `ours`: flux_chain.exr) and with maps
// (`ours`): checked as outputs before the work (cli/output_paths.h).
std::vector<std::string> sppm_dump_names(bool chain, bool maps);

}  // namespace ps
