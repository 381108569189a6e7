#include "reduce/pass.hpp"

#include <algorithm>
#include <chrono>

#include "cas/error.hpp"

namespace lfrc::reduce {

long scoreOrFailed(const SearchSpace& space, long candidate, std::string* why) {
    try {
        return space.score(candidate);
    } catch (const InternalError&) {
        throw;
    } catch (const std::exception& e) {
        if (why) *why = e.what();
        return -1;
    }
}

void Winners::record(const SearchSpace& space, long candidate, long score, const std::string& why) {
    if (score < 0) {
        if (firstFailed < 0 || candidate < firstFailed) {
            firstFailed = candidate;
            firstFailure = why;
        }
        return;
    }
    const std::size_t g = space.groupOf(candidate);
    if (best[g] < 0 || score < bestScore[g] || (score == bestScore[g] && candidate < best[g])) {
        best[g] = candidate;
        bestScore[g] = score;
    }
}

Rewritten searchInProcess(const SearchSpace& space, std::chrono::steady_clock::time_point deadline) {
    Winners winners(space.groups);
    long k = 0;
    for (; k < space.candidates; ++k) {
        if (k >= space.mandatory && std::chrono::steady_clock::now() > deadline) break;
        std::string why;
        const long score = scoreOrFailed(space, k, &why);
        winners.record(space, k, score, why);
    }
    Rewritten out = space.assemble(winners);
    if (k < space.candidates) {
        out.choices.stopped = "time limit";
        out.choices.splitsSearched = std::min(out.choices.splitsSearched, k);
    }
    return out;
}

Rewritten ownSearch(SearchSpace space, std::chrono::steady_clock::time_point deadline) {
    if (space.candidates <= kOwnSearchCandidates) space.mandatory = space.candidates;
    return searchInProcess(space, deadline);
}

}  // namespace lfrc::reduce
