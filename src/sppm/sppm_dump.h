// Oracle dumps (--dump DIR) of one SPPM run, in the formats of
// notes/formats.md: the last iteration's hit points as CSV, and the
// per-pixel statistics R, N, tau as EXR images.
#pragma once

#include <string>

#include "sppm/sppm_renderer.h"

namespace ps {

void dump_sppm_state(const SppmRenderer& renderer, int width, int height, const std::string& dir);

}  // namespace ps
