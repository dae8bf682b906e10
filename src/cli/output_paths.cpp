#include "cli/output_paths.h"

#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <system_error>
#include <utility>

#include "scene/gltf_load.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace ps {

namespace {

// The absolute, normalised path, symbolic links of its existing part
// resolved: two spellings of one place give one path.
fs::path resolved(const std::string& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  fs::path p = fs::weakly_canonical(absolute, ec);
  p = (ec ? absolute : p).lexically_normal();  // a name too long to look up stays as written
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();  // "d/" is "d"
  return p;
}

// What makes a file itself: device and inode when it exists, else where it
// would be. Equal keys, same file.
std::string identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return "inode " + std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  return "path " + resolved(path).string();
}

// Whether `inner` lies strictly below `outer`.
bool lies_below(const fs::path& inner, const fs::path& outer) {
  if (outer.empty()) return false;
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return i != inner.end();
}

bool is_file_of(const NumberedOutputs& family, const fs::path& path) {
  const fs::path sub = path.parent_path();
  return sub.parent_path() == resolved(family.dir) && family.numbered(sub.filename().string()) &&
         std::find(family.names.begin(), family.names.end(), path.filename().string()) != family.names.end();
}

bool is_directory_of(const NumberedOutputs& family, const fs::path& path) {
  return path.parent_path() == resolved(family.dir) && family.numbered(path.filename().string());
}

[[noreturn]] void refuse(const NamedPath& named, const std::string& problem) {
  throw InputError(named.path + ": " + named.what + problem);
}

// The nearest directory of `dir` (itself or an ancestor) that exists.
fs::path nearest_existing(fs::path dir) {
  std::error_code ec;
  while (!fs::exists(dir, ec)) {
    if (!dir.has_parent_path() || dir.parent_path() == dir) return ".";
    dir = dir.parent_path();
  }
  return dir;
}

// Whether `dir` takes a new entry: a directory made and removed there.
std::string takes_new_entry(const fs::path& dir) {
  std::string pattern = (dir / ".photonshoot-probe-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) return std::strerror(errno);
  ::rmdir(pattern.c_str());
  return "";
}

// The part of an AtomicFile's message after "<target>: cannot write: ".
std::string reason(const RunError& e, const std::string& target) {
  const std::string text = e.what(), prefix = target + ": cannot write: ";
  return text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : text;
}

// The output's directory takes it: the file itself is opened as it would be
// and dropped (util/atomic_file.h: its name's length, a write-protected
// target, a read-only directory). A directory that does not exist yet is
// not made: its nearest existing ancestor must be a directory that takes
// a new entry, and every name to be made must fit.
void probe(const NamedPath& out) {
  const fs::path dir = fs::path(out.path).parent_path();
  std::error_code ec;
  if (dir.empty() || fs::is_directory(dir, ec)) {
    try {
      AtomicFile file(out.path);
    } catch (const RunError& e) {
      refuse(out, ": cannot write: " + reason(e, out.path));
    }
    return;
  }
  const fs::path existing = nearest_existing(dir);
  if (!fs::is_directory(existing, ec))
    refuse(out, ": cannot create directory " + dir.string() + ": " + existing.string() + " is not a directory");
  const long longest = ::pathconf(existing.c_str(), _PC_NAME_MAX);
  for (const fs::path& name : fs::path(out.path))
    if (name.string().size() > size_t(longest > 0 ? longest : NAME_MAX))
      refuse(out, ": cannot write: " + std::string(std::strerror(ENAMETOOLONG)));
  const std::string problem = takes_new_entry(existing);
  if (!problem.empty()) refuse(out, ": cannot create directory " + dir.string() + ": " + problem);
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) { return identity(a) == identity(b); }

std::vector<NamedPath> scene_inputs(const std::string& scene_path) {
  std::vector<NamedPath> inputs = {{"the scene", scene_path}};
  for (const std::string& file : gltf_external_files(scene_path)) inputs.push_back({"a file the scene reads", file});
  return inputs;
}

void check_outputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs,
                   const std::vector<NamedPath>& directories, const std::vector<NumberedOutputs>& numbered) {
  // Each file by its identity, with the option that names it.
  std::map<std::string, std::string> read, written;
  for (const NamedPath& in : inputs) read.emplace(identity(in.path), in.what);
  auto claim = [&](const NamedPath& out) {
    const std::string key = identity(out.path);
    if (auto at = read.find(key); at != read.end()) refuse(out, " is " + at->second + "; it would be overwritten");
    if (auto at = written.find(key); at != written.end()) refuse(out, " is also " + at->second);
    written.emplace(key, out.what);
  };
  std::error_code ec;
  for (const NamedPath& out : outputs) {
    claim(out);
    const fs::path where = resolved(out.path);
    for (const NumberedOutputs& family : numbered) {
      if (is_file_of(family, where)) refuse(out, " is also " + family.what);
      if (is_directory_of(family, where)) refuse(out, " is a file where " + family.what + " needs a directory");
    }
    // A device or FIFO would be replaced by the rename, a directory refuses it.
    if (fs::exists(out.path, ec) && !fs::is_regular_file(out.path, ec)) refuse(out, " exists and is not a regular file");
  }
  for (const NamedPath& dir : directories)
    if (fs::exists(dir.path, ec) && !fs::is_directory(dir.path, ec)) refuse(dir, " is not a directory");

  // No file where another output needs a directory (--stats d with --out d/o.exr).
  std::vector<std::pair<const NamedPath*, fs::path>> places;
  for (const std::vector<NamedPath>* list : {&outputs, &directories})
    for (const NamedPath& p : *list) places.emplace_back(&p, resolved(p.path));
  for (size_t f = 0; f < outputs.size(); ++f)
    for (const auto& [other, where] : places)
      if (lies_below(where, places[f].second)) refuse(outputs[f], " is a file where " + other->what + " needs a directory");

  // The numbered files that exist now are outputs like the others.
  for (const NumberedOutputs& family : numbered)
    for (const auto& entry : fs::directory_iterator(family.dir, ec)) {
      if (!family.numbered(entry.path().filename().string())) continue;
      if (!entry.is_directory(ec))
        throw InputError(entry.path().string() + ": a file where " + family.what + " needs a directory");
      for (const std::string& name : family.names) {
        const NamedPath file{family.what, (entry.path() / name).string()};
        if (!fs::exists(file.path, ec)) continue;
        claim(file);
        const std::string problem = replace_problem(file.path);
        if (!problem.empty()) refuse(file, ": cannot write: " + problem);
      }
    }

  for (const NamedPath& out : outputs) probe(out);
  for (const NamedPath& dir : directories) {
    const fs::path existing = nearest_existing(dir.path);
    const std::string problem = fs::is_directory(existing, ec) ? takes_new_entry(existing) : "not a directory";
    if (!problem.empty()) refuse(dir, ": directory " + existing.string() + " does not take a new file (" + problem + ")");
  }
}

}  // namespace ps
