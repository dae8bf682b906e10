#include "util/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "util/error.h"

namespace ps {

namespace {

std::string errno_text() { return std::strerror(errno); }

// The permissions a plain fopen would give (mkstemp makes 0600).
mode_t created_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mode_t(0666) & ~mask;
}

}  // namespace

AtomicFile::AtomicFile(const std::string& target, const std::string& kind) : target_(target), kind_(kind) {
  const std::filesystem::path path(target);
  if (path.filename().empty()) fail("the name is a directory");
  const std::filesystem::path dir = path.parent_path();
  std::string pattern = ((dir.empty() ? std::filesystem::path(".") : dir) / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) fail(errno_text());
  temporary_ = name.data();
  ::fchmod(fd, created_file_mode());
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
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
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
}

void write_file_atomically(const std::string& target, const std::string& bytes, const std::string& kind) {
  AtomicFile file(target, kind);
  file.write(bytes);
  file.commit();
}

}  // namespace ps
