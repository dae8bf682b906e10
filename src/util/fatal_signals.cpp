#include "util/fatal_signals.h"

#include <limits.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <vector>

namespace ps {

namespace {

// A slot is free, being filled, or holds the path of a live temporary.
enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};

static_assert(std::atomic<int>::is_always_lock_free, "the handler reads the slots' states");
Slot g_slots[kMaxTemporaries];

// Signals sent from outside (kill, a terminal, a timer): these may arrive
// at any instruction, and are held while a temporary is registered.
std::vector<int> asynchronous_signals() {
  std::vector<int> s = {SIGHUP, SIGINT,    SIGQUIT, SIGUSR1, SIGUSR2, SIGPIPE, SIGALRM, SIGTERM,
                        SIGSTKFLT, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGPOLL, SIGPWR};
  for (int r = SIGRTMIN; r <= SIGRTMAX; ++r) s.push_back(r);
  return s;
}

// Signals the program's own fault raises (a crash, abort()): never held,
// only handled.
const int kSynchronousSignals[] = {SIGILL, SIGTRAP, SIGABRT, SIGBUS, SIGFPE, SIGSEGV, SIGSYS};

extern "C" void remove_temporaries_and_end(int signal) {
  for (Slot& slot : g_slots)
    if (slot.state.load() == kLive) ::unlink(slot.path);
  // SA_RESETHAND restored the default action: raised again, the signal ends
  // the process once this handler returns (a fault re-executes and ends it).
  ::raise(signal);
}

void handle_if_default(int signal) {
  struct sigaction current {};
  if (::sigaction(signal, nullptr, &current) != 0 || current.sa_handler != SIG_DFL ||
      (current.sa_flags & SA_SIGINFO))
    return;
  struct sigaction handler {};
  handler.sa_handler = remove_temporaries_and_end;
  sigemptyset(&handler.sa_mask);
  handler.sa_flags = SA_RESETHAND;
  ::sigaction(signal, &handler, nullptr);
}

}  // namespace

void remove_temporaries_on_fatal_signals() {
  for (int signal : asynchronous_signals()) handle_if_default(signal);
  for (int signal : kSynchronousSignals) handle_if_default(signal);
}

bool register_temporary(const char* path) {
  if (std::strlen(path) >= PATH_MAX) return false;
  for (Slot& slot : g_slots) {
    int expected = kFree;
    if (!slot.state.compare_exchange_strong(expected, kFilling)) continue;
    std::strcpy(slot.path, path);
    slot.state.store(kLive);
    return true;
  }
  return false;
}

void unregister_temporary(const char* path) {
  for (Slot& slot : g_slots)
    if (slot.state.load() == kLive && std::strcmp(slot.path, path) == 0) {
      slot.state.store(kFree);
      return;
    }
}

FatalSignalsHeld::FatalSignalsHeld() {
  sigset_t held;
  sigemptyset(&held);
  for (int signal : asynchronous_signals()) sigaddset(&held, signal);
  ::pthread_sigmask(SIG_BLOCK, &held, &previous_);
}

FatalSignalsHeld::~FatalSignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

}  // namespace ps
