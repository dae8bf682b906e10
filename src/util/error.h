// Errors that end a command with a one-line message (README, "Exit status").
//   InputError: bad input or bad arguments (a file that cannot be read, a
//               malformed scene, an absurd parameter): exit status 2.
//   RunError:   a run that failed after its input was accepted: exit status 1.
// Messages name the file first when there is one: "scene.gltf: accessor 3 ...".
#pragma once

#include <stdexcept>
#include <string>

namespace ps {

struct InputError : std::runtime_error {
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

struct RunError : std::runtime_error {
  explicit RunError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ps
