#include "util/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>

#include "util/error.h"

namespace ps {
namespace {

// "" for a regular file, else what it is instead.
std::string not_regular(const struct stat& st) {
  if (S_ISREG(st.st_mode)) return "";
  const char* kind = S_ISDIR(st.st_mode)    ? "a directory"
                     : S_ISFIFO(st.st_mode) ? "a FIFO (named pipe)"
                     : S_ISCHR(st.st_mode)  ? "a character device"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : "not a file";
  return std::string("is ") + kind + ", not a regular file";
}

std::string cannot_open(int error) { return std::string("cannot open file: ") + std::strerror(error); }

// Closes the descriptor however the read ends.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) close(fd);
  }
};

}  // namespace

std::string input_file_problem(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return cannot_open(errno);
  return not_regular(st);
}

void require_regular_file(const std::string& path) {
  std::string problem = input_file_problem(path);
  if (!problem.empty()) throw InputError(path + ": " + problem);
}

std::vector<unsigned char> read_input_file(const std::string& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer. fstat on the
  // open descriptor, so what is checked is what is read.
  Descriptor file{open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) throw InputError(path + ": " + cannot_open(errno));
  struct stat st {};
  if (fstat(file.fd, &st) != 0) throw InputError(path + ": " + cannot_open(errno));
  std::string problem = not_regular(st);
  if (!problem.empty()) throw InputError(path + ": " + problem);

  const size_t size = size_t(st.st_size);
  std::vector<unsigned char> bytes;
  try {
    bytes.resize(size);
  } catch (const std::bad_alloc&) {
    throw RunError(path + ": out of memory reading the file's " + std::to_string(size) + " bytes");
  }
  size_t done = 0;
  while (done < size) {
    ssize_t n = read(file.fd, bytes.data() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": cannot read file: " + std::strerror(errno));
    if (n == 0) break;  // the file shrank since fstat: keep what it holds
    done += size_t(n);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace ps
