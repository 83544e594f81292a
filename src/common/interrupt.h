// SIGINT / SIGTERM as a request to stop: the handler only records the signal, the step loop
// asks for it between steps and stops cleanly (a final checkpoint, no half-written output).
#pragma once

namespace strata {

/// While alive, SIGINT and SIGTERM set a flag instead of ending the process (the handler stores
/// one volatile sig_atomic_t: async-signal-safe). SA_RESETHAND: a second signal ends the process
/// at once, as a user pressing Ctrl-C twice expects. The previous handlers come back with its
/// destruction.
class InterruptGuard {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

/// The signal (SIGINT or SIGTERM) received while an InterruptGuard was alive, or 0.
int PendingInterrupt();

}  // namespace strata
