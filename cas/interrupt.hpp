// Ctrl-C as a request, not a kill: while an InterruptGuard lives, SIGINT sets a flag that long
// computations (searches, compare, bound) poll, so they can stop with what they have. Guards nest:
// only the outermost resets the flag, and each restores the handler it found, on every path.
#pragma once
#include <signal.h>

#include <utility>
#include <vector>

namespace lfrc::cas {

class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
    static bool requested();
    // A signal taken as Ctrl-C by every guard made after this call (under mpirun, whose own Ctrl-C
    // ends the ranks: SIGUSR1, which it forwards to them).
    static void alsoOn(int signal);

private:
    struct sigaction previous_ {};
    std::vector<std::pair<int, struct sigaction>> alsoPrevious_;
};

}  // namespace lfrc::cas
