// The driver of every try-hard search (reduce::SearchSpace): candidates scored in forked worker
// processes (GiNaC objects must never be touched by two threads), results back through pipes as
// numbers; per group the lowest score wins, ties to the lower index, so the result does not depend
// on the number of workers. Ctrl-C stops the search with the best found so far.
#pragma once
#include "reduce/pass.hpp"

namespace lfrc::realize {

struct SearchOptions {
    int workers = 0;         // 0: one per core; at most kMaxWorkersPerCore per core
    bool progress = true;    // a progress line (with an estimate of the time left) on a terminal after a second
    double timeLimit = 300;  // seconds; then the search stops with the best found so far
};
constexpr int kMaxWorkersPerCore = 4;
// InputError naming the option when --workers or --time-limit is out of range.
void checkSearchOptions(const SearchOptions& options);

struct SearchSummary {
    long candidates = 0;
    long evaluated = 0;
    std::string stopped;  // a search that stopped early, with the best so far: "Ctrl-C" or "time limit"
};

struct SearchOutcome {
    reduce::Rewritten rewritten;
    SearchSummary summary;
};

SearchOutcome runSearch(const reduce::SearchSpace& space, const SearchOptions& options);

}  // namespace lfrc::realize
