// The share part / all of a count, for --stats: visible shares, acceptance
// rates. all = 0 (nothing counted yet) gives 0.
#pragma once

#include <cstdint>

namespace ps {

inline double share(uint64_t part, uint64_t all) { return all ? double(part) / double(all) : 0.0; }

}  // namespace ps
