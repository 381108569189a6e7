#include "lfrc/cas/interrupt.hpp"

namespace lfrc::cas {

namespace {
volatile sig_atomic_t interruptRequested = 0;
int depth = 0;  // guards alive (one thread: GiNaC objects never meet two threads here)
void onInterrupt(int) { interruptRequested = 1; }
std::vector<int>& alsoWatched() {
    static std::vector<int> signals;
    return signals;
}
}  // namespace

InterruptGuard::InterruptGuard() {
    if (depth++ == 0) interruptRequested = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigaction(SIGINT, &action, &previous_);
    for (int signal : alsoWatched()) {
        alsoPrevious_.emplace_back(signal, (struct sigaction){});
        sigaction(signal, &action, &alsoPrevious_.back().second);
    }
}

InterruptGuard::~InterruptGuard() {
    for (auto it = alsoPrevious_.rbegin(); it != alsoPrevious_.rend(); ++it) sigaction(it->first, &it->second, nullptr);
    sigaction(SIGINT, &previous_, nullptr);
    --depth;
}

void InterruptGuard::alsoOn(int signal) { alsoWatched().push_back(signal); }

bool InterruptGuard::requested() { return interruptRequested != 0; }

}  // namespace lfrc::cas
