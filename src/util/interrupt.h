// SIGINT and SIGTERM as a request to stop (README, "Interrupts"): the
// handler only records the signal (a sig_atomic_t), the progressive render
// reads it between iterations and at its photon passes' checkpoints, then
// writes what it has and exits 128 + the signal. Every other signal that
// ends the program, and these two outside an SPPM render, removes the
// temporary files first (util/fatal_signals.h).
#pragma once

namespace ps {

// Installs the recording handler for SIGINT and SIGTERM.
void catch_interrupts();

// 0 until SIGINT or SIGTERM arrived after catch_interrupts(); then that signal.
int interrupt_signal();

// "SIGINT", "SIGTERM" (the marker in the EXR header and --stats), "" for 0.
const char* interrupt_name(int signal);

}  // namespace ps
