// The signal handlers behind InterruptGuard.
#include "src/common/interrupt.h"

#include <signal.h>

namespace strata {

namespace {

volatile sig_atomic_t gPending = 0;
struct sigaction gPreviousInt, gPreviousTerm;

extern "C" void RecordSignal(int signal) { gPending = signal; }

}  // namespace

InterruptGuard::InterruptGuard() {
    gPending = 0;
    struct sigaction action {};
    action.sa_handler = RecordSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART | SA_RESETHAND;  // no EINTR in the writers; a second signal kills
    sigaction(SIGINT, &action, &gPreviousInt);
    sigaction(SIGTERM, &action, &gPreviousTerm);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &gPreviousInt, nullptr);
    sigaction(SIGTERM, &gPreviousTerm, nullptr);
}

int PendingInterrupt() { return gPending; }

}  // namespace strata
