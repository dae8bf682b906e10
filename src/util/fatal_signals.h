// Signals that end the process leave no temporary file behind
// (notes/formats.md, "Outputs"). Every signal a process may catch
// whose default action ends it (SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGUSR1,
// SIGALRM, the real-time signals, SIGSEGV, ...) first removes the
// temporaries of util/atomic_file.h that exist at that moment, then ends the
// process as the signal would have (the same exit status, a core where the
// signal makes one). SIGKILL cannot be caught; nothing can clean up after it.
// SIGINT and SIGTERM during an SPPM render are caught instead
// (util/interrupt.h): the render stops and writes what it has.
#pragma once

#include <csignal>

namespace ps {

// Installs the handler for every such signal whose disposition is the
// default: one the caller set to be ignored (nohup's SIGHUP, SIGPIPE and
// SIGXFSZ in main) stays ignored, a handler already there (a sanitizer's
// SIGSEGV) stays.
void remove_temporaries_on_fatal_signals();

// The temporaries the handler removes: a fixed table of paths, so that
// the handler only reads memory and calls unlink (async-signal-safe).
// register_temporary returns false when the table is full
// (kMaxTemporaries files written at once).
constexpr int kMaxTemporaries = 16;
bool register_temporary(const char* path);
void unregister_temporary(const char* path);

// While one lives, the signals above wait (they are blocked, then
// delivered): a temporary made and registered under it is never missed.
class FatalSignalsHeld {
 public:
  FatalSignalsHeld();
  ~FatalSignalsHeld();
  FatalSignalsHeld(const FatalSignalsHeld&) = delete;
  FatalSignalsHeld& operator=(const FatalSignalsHeld&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace ps
