// The one shape of every glTF reader error: "<path>: <problem>", thrown as
// InputError (util/error.h). Use as `throw gltf_error(path, "...")`.
#pragma once

#include <string>

#include "util/error.h"

namespace ps {

inline InputError gltf_error(const std::string& path, const std::string& problem) {
  return InputError(path + ": " + problem);
}

}  // namespace ps
