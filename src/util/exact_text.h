// A double as the shortest decimal text that is sure to read back to the
// same double ("%.17g"): for headers, dumps and statistics that a faster
// implementation compares bit for bit.
#pragma once

#include <cstdio>
#include <string>

namespace ps {

inline std::string exact_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace ps
