// The command's outputs, checked before any work starts (exit 2;
// notes/formats.md, "Outputs"): none is one of its inputs or another output
// (by file identity, not by spelling), none lies where another output needs
// a directory, none exists as anything but a regular file or is
// write-protected, and each one's directory takes it (or can be made, by
// a directory that takes a new entry). Nothing is created here: the
// directories are made when the first file is written into them
// (util/atomic_file.h), so that a refused run leaves nothing behind.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace ps {

// A file and the option (or argument) that names it, for the message.
struct NamedPath {
  std::string what;  // "--out", "the scene", ...
  std::string path;
};

// Files written in numbered directories, more than can be listed before the
// work (`--dump-every K` under a time budget has no last iteration):
// DIR/SUB/NAME for every SUB that `numbered` takes and every NAME of
// `names`. A path of that form is one of them, and so is every such file
// that exists.
struct NumberedOutputs {
  std::string what;  // "a file of --dump-every 2"
  std::string dir;
  std::vector<std::string> names;
  std::function<bool(const std::string& subdirectory)> numbered;
};

// True when a and b are the same file: by device and inode when both
// exist, else by their absolute, normalised paths.
bool same_file(const std::string& a, const std::string& b);

// The scene and every other file that reading it opens (its buffers and
// images, scene/gltf_load.h): the inputs of a command that reads it.
std::vector<NamedPath> scene_inputs(const std::string& scene_path);

// Throws InputError naming the output and what it collides with, e.g.
// "<output>: <what> is <input's what>; it would be overwritten",
// "<output>: <what> is also <other's what>", "<output>: <what> exists and
// is not a regular file", "<output>: <what>: cannot write: <reason>".
// `directories` are the output directories (--dump DIR), which must be
// directories or be makeable.
void check_outputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs,
                   const std::vector<NamedPath>& directories = {}, const std::vector<NumberedOutputs>& numbered = {});

}  // namespace ps
