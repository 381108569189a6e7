#include "reduce/pass.hpp"

#include "cas/error.hpp"

namespace lfrc::reduce {

long scoreOrFailed(const SearchSpace& space, long candidate) {
    try {
        return space.score(candidate);
    } catch (const InternalError&) {
        throw;
    } catch (const std::exception&) {
        return -1;
    }
}

void Winners::record(const SearchSpace& space, long candidate, long score) {
    if (score < 0) return;
    const std::size_t g = space.groupOf(candidate);
    if (best[g] < 0 || score < bestScore[g] || (score == bestScore[g] && candidate < best[g])) {
        best[g] = candidate;
        bestScore[g] = score;
    }
}

Rewritten searchInProcess(const SearchSpace& space) {
    Winners winners(space.groups);
    for (long k = 0; k < space.candidates; ++k) winners.record(space, k, scoreOrFailed(space, k));
    return space.assemble(winners.best);
}

}  // namespace lfrc::reduce
