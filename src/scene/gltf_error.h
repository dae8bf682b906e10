// The one shape of every glTF reader error: "<path>: <problem>", thrown as
// InputError (util/error.h), the problem one line of bounded length
// (util/one_line.h) whatever names or library text it quotes. Use as
// `throw gltf_error(path, "...")`.
#pragma once

#include <string>

#include "util/error.h"
#include "util/one_line.h"

namespace ps {

inline InputError gltf_error(const std::string& path, const std::string& problem) {
  return InputError(path + ": " + one_line(problem));
}

}  // namespace ps
