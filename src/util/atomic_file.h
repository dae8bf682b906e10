// An output file that appears whole or not at all (notes/formats.md,
// "Outputs"): the bytes go to a temporary file beside the target (same
// directory, unique name), every write, the flush and the close are
// checked, and only then is the temporary renamed onto the target. On any
// failure the temporary is removed, the previous target is left as it was,
// and RunError("<target>: cannot write: <reason>") is thrown (exit 1), or
// "<target>: cannot write <kind>: <reason>" for a file given a kind ("EXR").
// The temporary is ".NAME.tmp-XXXXXX", NAME cut short when the whole would
// not fit in the file system's longest name; a signal that ends the process
// removes it (util/fatal_signals.h). Missing directories of the target are
// made when the file is opened. A target that exists must be a regular file
// that is not write-protected (no write permission bit, or not writable by
// this process): it is never replaced (notes/formats.md, "Outputs"). A
// replaced target keeps its permission bits; a new one gets 0666 less the
// umask, as fopen would give it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace ps {

class AtomicFile {
 public:
  // Creates the temporary file; throws RunError when the target may not be
  // replaced (above) or the directory does not take it (not a directory,
  // read-only, full), or its name is too long for the file system.
  explicit AtomicFile(const std::string& target, const std::string& kind = "");
  // Removes the temporary file unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, size_t bytes);
  void write(const std::string& text) { write(text.data(), text.size()); }
  // Pushes buffered bytes into the temporary file (CSV rows as written).
  void flush();
  uint64_t tell();
  void seek(uint64_t position);
  // Flush, fsync, close, rename onto the target. The first failure of any
  // earlier call is reported here too (a library that swallows write errors
  // still cannot make a broken file appear).
  void commit();

  const std::string& target() const { return target_; }
  // Set once a call failed; later calls throw again.
  bool failed() const { return !failure_.empty(); }

 private:
  [[noreturn]] void fail(const std::string& reason);
  void require_open();
  void discard();

  std::string target_, kind_, temporary_, failure_;
  FILE* file_ = nullptr;
  bool committed_ = false;
};

// Why an AtomicFile may not replace `target`: "it exists and is not a
// regular file", "the file is write-protected (mode 0444) and is not
// replaced"; "" when it may, or when there is no such file.
std::string replace_problem(const std::string& target);

// The whole file in one call.
void write_file_atomically(const std::string& target, const std::string& bytes, const std::string& kind = "");

}  // namespace ps
