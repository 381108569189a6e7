#include "cas/interrupt.hpp"

namespace lfrc::cas {

namespace {
volatile sig_atomic_t interruptRequested = 0;
int depth = 0;  // guards alive (one thread: GiNaC objects never meet two threads here)
void onInterrupt(int) { interruptRequested = 1; }
}  // namespace

InterruptGuard::InterruptGuard() {
    if (depth++ == 0) interruptRequested = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigaction(SIGINT, &action, &previous_);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &previous_, nullptr);
    --depth;
}

bool InterruptGuard::requested() { return interruptRequested != 0; }

}  // namespace lfrc::cas
