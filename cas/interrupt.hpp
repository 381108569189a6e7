// Ctrl-C as a request, not a kill: while an InterruptGuard lives, SIGINT sets a flag that long
// computations (searches, compare, bound) poll, so they can stop with what they have. Guards nest:
// only the outermost resets the flag, and each restores the handler it found, on every path.
#pragma once
#include <signal.h>

namespace lfrc::cas {

class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
    static bool requested();

private:
    struct sigaction previous_ {};
};

}  // namespace lfrc::cas
