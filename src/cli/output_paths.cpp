#include "cli/output_paths.h"

#include <filesystem>
#include <system_error>

#include "util/atomic_file.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace ps {

namespace {

// A temporary file made and removed: the directory takes a new file.
void probe_directory(const NamedPath& named, const fs::path& dir) {
  try {
    AtomicFile probe((dir / ".photonshoot-probe").string());
  } catch (const RunError& e) {
    throw InputError(named.path + ": " + named.what + ": directory " + (dir.empty() ? "." : dir.string()) +
                     " does not take a new file (" + e.what() + ")");
  }
}

void make_directory(const NamedPath& named, const fs::path& dir) {
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (ec) throw InputError(named.path + ": " + named.what + ": cannot create directory " + dir.string() + ": " +
                           ec.message());
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  const fs::path pa = fs::weakly_canonical(fs::absolute(a, ec), ec), pb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return pa.lexically_normal() == pb.lexically_normal();
}

void check_outputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    for (const NamedPath& in : inputs)
      if (same_file(out.path, in.path))
        throw InputError(out.path + ": " + out.what + " is " + in.what + "; it would be overwritten");
    for (size_t j = 0; j < i; ++j)
      if (same_file(out.path, outputs[j].path))
        throw InputError(out.path + ": " + out.what + " is also " + outputs[j].what);
    std::error_code ec;
    // A device or FIFO would be replaced by the rename, a directory refuses it.
    if (fs::exists(out.path, ec) && !fs::is_regular_file(out.path, ec))
      throw InputError(out.path + ": " + out.what + " exists and is not a regular file");
    const fs::path dir = fs::path(out.path).parent_path();
    make_directory(out, dir);
    probe_directory(out, dir);
  }
}

void check_output_directory(const NamedPath& dir) {
  std::error_code ec;
  if (fs::exists(dir.path, ec) && !fs::is_directory(dir.path, ec))
    throw InputError(dir.path + ": " + dir.what + " is not a directory");
  make_directory(dir, dir.path);
  probe_directory(dir, dir.path);
}

}  // namespace ps
