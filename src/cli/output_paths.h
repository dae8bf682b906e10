// The command's outputs, checked before any work starts (exit 2): none is
// one of its inputs or another output (by file identity, not by spelling),
// none exists as anything but a regular file, and each one's directory
// exists (created if need be) and takes a new file.
#pragma once

#include <string>
#include <vector>

namespace ps {

// A file and the option (or argument) that names it, for the message.
struct NamedPath {
  std::string what;  // "--out", "the scene", ...
  std::string path;
};

// True when a and b are the same file: by device and inode when both
// exist, else by their absolute, normalised paths.
bool same_file(const std::string& a, const std::string& b);

// Throws InputError("<output>: <what> is also <input's what>") and the like;
// creates missing output directories.
void check_outputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

// Throws InputError("<dir>: --dump ...") when the directory cannot be created
// or does not take a new file.
void check_output_directory(const NamedPath& dir);

}  // namespace ps
