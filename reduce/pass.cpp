#include "reduce/pass.hpp"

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

Rewritten searchInProcess(const SearchSpace& space, double timeLimit) {
    Winners winners(space.groups);
    const auto start = std::chrono::steady_clock::now();
    long k = 0;
    for (; k < space.candidates; ++k) {
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeLimit) break;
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

}  // namespace lfrc::reduce
