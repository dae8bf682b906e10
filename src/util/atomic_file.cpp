#include "util/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <vector>

#include "util/error.h"
#include "util/fatal_signals.h"

namespace ps {

namespace {

namespace fs = std::filesystem;

std::string errno_text() { return std::strerror(errno); }

// The permissions a plain fopen would give (mkstemp makes 0600).
mode_t created_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mode_t(0666) & ~mask;
}

// The longest file name `dir` takes (NAME_MAX where its file system does
// not say).
size_t longest_name(const fs::path& dir) {
  const long n = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  return n > 0 ? size_t(n) : size_t(NAME_MAX);
}

std::string octal_mode(mode_t mode) {
  char text[16];
  std::snprintf(text, sizeof text, "%04o", unsigned(mode & 07777));
  return text;
}

const char kTemporarySuffix[] = ".tmp-XXXXXX";

}  // namespace

std::string replace_problem(const std::string& target) {
  struct stat existing {};
  if (::stat(target.c_str(), &existing) != 0) return "";
  if (!S_ISREG(existing.st_mode)) return "it exists and is not a regular file";
  // By the mode bits too: root may write any file, and would replace it.
  if ((existing.st_mode & 0222) == 0 || ::access(target.c_str(), W_OK) != 0)
    return "the file is write-protected (mode " + octal_mode(existing.st_mode) + ") and is not replaced";
  return "";
}

AtomicFile::AtomicFile(const std::string& target, const std::string& kind) : target_(target), kind_(kind) {
  const fs::path path(target);
  const std::string name = path.filename().string();
  if (name.empty()) fail("the name is a directory");
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const std::string problem = replace_problem(target);
  if (!problem.empty()) fail(problem);
  struct stat existing {};
  const mode_t mode = ::stat(target.c_str(), &existing) == 0 ? existing.st_mode & 0777 : created_file_mode();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) fail("cannot create directory " + dir.string() + ": " + ec.message());
  const size_t longest = longest_name(dir);
  if (name.size() > longest) fail(std::strerror(ENAMETOOLONG));
  // ".NAME.tmp-XXXXXX", NAME cut to fit the longest name.
  const size_t kept = std::min(name.size(), longest - 1 - (sizeof kTemporarySuffix - 1));
  const std::string pattern = (dir / ("." + name.substr(0, kept) + kTemporarySuffix)).string();
  std::vector<char> temporary(pattern.begin(), pattern.end());
  temporary.push_back('\0');
  const FatalSignalsHeld held;  // no signal between the file's making and its registration
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) fail(errno_text());
  if (!register_temporary(temporary.data())) {
    ::close(fd);
    ::unlink(temporary.data());
    fail("more than " + std::to_string(kMaxTemporaries) + " files are being written at once");
  }
  temporary_ = temporary.data();
  ::fchmod(fd, mode);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const std::string reason = errno_text();
    ::close(fd);
    fail(reason);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!temporary_.empty()) {
    ::unlink(temporary_.c_str());
    unregister_temporary(temporary_.c_str());
  }
  temporary_.clear();
}

void AtomicFile::fail(const std::string& reason) {
  if (failure_.empty()) failure_ = reason;
  discard();
  throw RunError(target_ + ": cannot write" + (kind_.empty() ? "" : " " + kind_) + ": " + failure_);
}

void AtomicFile::require_open() {
  if (failed() || !file_) fail(failure_.empty() ? "the file is already closed" : failure_);
}

void AtomicFile::write(const void* data, size_t bytes) {
  require_open();
  if (bytes > 0 && std::fwrite(data, 1, bytes, file_) != bytes) fail(errno_text());
}

void AtomicFile::flush() {
  require_open();
  if (std::fflush(file_) != 0) fail(errno_text());
}

uint64_t AtomicFile::tell() {
  require_open();
  const off_t at = ::ftello(file_);
  if (at < 0) fail(errno_text());
  return uint64_t(at);
}

void AtomicFile::seek(uint64_t position) {
  require_open();
  if (::fseeko(file_, off_t(position), SEEK_SET) != 0) fail(errno_text());
}

void AtomicFile::commit() {
  flush();
  if (::fsync(::fileno(file_)) != 0 && errno != EINVAL) fail(errno_text());  // EINVAL: a file system without fsync
  FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) fail(errno_text());
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) fail(errno_text());
  committed_ = true;
  unregister_temporary(temporary_.c_str());
}

void write_file_atomically(const std::string& target, const std::string& bytes, const std::string& kind) {
  AtomicFile file(target, kind);
  file.write(bytes);
  file.commit();
}

}  // namespace ps
