// The commands of the photonshoot program; each returns the exit status
// (0 success) and throws InputError / RunError for the others.
#pragma once

#include "cli/options.h"

namespace ps {

int run_render(const Args& args);
int run_trace_rays(const Args& args);
int run_trace_photons(const Args& args);
int run_compare(const Args& args);
int run_info(const Args& args);

}  // namespace ps
