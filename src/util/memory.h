// Peak resident memory of this process, for --stats and the benchmarks.
#pragma once

#include <sys/resource.h>

namespace ps {

inline double peak_memory_mib() {
  struct rusage usage {};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return double(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

}  // namespace ps
