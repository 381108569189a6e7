// The parallel minimum behind every try-hard search: candidates 0..count-1, each in a group, each
// scored by an order; per group the candidate of the lowest order wins (ties: the lower index), so
// the result does not depend on the number of workers. Candidates run in forked worker processes
// (GiNaC objects must never be touched by two threads) and come back through pipes as numbers.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace lfrc {

struct SearchOptions {
    int workers = 0;        // 0: one per core
    bool progress = true;   // a progress line on a terminal when the search takes over a second
};

struct SearchResult {
    std::vector<long> best;        // per group: the winning candidate, -1 when none was scored
    std::vector<long> bestOrder;   // its order
    long evaluated = 0;
    bool interrupted = false;      // Ctrl-C: the best found so far
};

// score(c) < 0 marks a candidate that failed.
SearchResult parallelMinimum(long count, std::size_t groups, const std::function<std::size_t(long)>& groupOf,
                             const std::function<long(long)>& score, const SearchOptions& options,
                             const std::string& what);

}  // namespace lfrc
