// The driver of every try-hard search (reduce::SearchSpace): candidates scored in forked worker
// processes (GiNaC objects must never be touched by two threads), results back through pipes as
// numbers; per group the lowest score wins, ties to the lower index, so the result does not depend
// on the number of workers. Ctrl-C stops the search with the best found so far.
#pragma once
#include "reduce/pass.hpp"

namespace lfrc::realize {

struct SearchOptions {
    int workers = 0;       // 0: one per core
    bool progress = true;  // a progress line on a terminal when the search takes over a second
};

struct SearchSummary {
    long candidates = 0;
    long evaluated = 0;
    bool interrupted = false;  // Ctrl-C: the best found so far
};

struct SearchOutcome {
    reduce::Rewritten rewritten;
    SearchSummary summary;
};

SearchOutcome runSearch(const reduce::SearchSpace& space, const SearchOptions& options);

}  // namespace lfrc::realize
