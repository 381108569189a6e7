#include "lfrc/reduce/pass.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interrupt.hpp"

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

SearchSpace budgeted(const SearchSpace& space, long perGroup) {
    if (perGroup <= 0 || space.candidates <= space.mandatory + perGroup) return space;
    if (space.groups == 1) {
        SearchSpace cut = space;
        cut.candidates = space.mandatory + perGroup;
        return cut;
    }
    // Groups are runs of indices in group order: each run's start found by bisection.
    auto kept = std::make_shared<std::vector<long>>();
    for (long start = 0; start < space.candidates;) {
        const std::size_t group = space.groupOf(start);
        long low = start, high = space.candidates;  // the run ends at the first index of a later group
        while (high - low > 1) {
            const long middle = low + (high - low) / 2;
            (space.groupOf(middle) == group ? low : high) = middle;
        }
        const long mandatoryHere = std::clamp(space.mandatory - start, 0L, high - start);
        for (long t = start; t < std::min(high, start + mandatoryHere + perGroup); ++t) kept->push_back(t);
        start = high;
    }
    SearchSpace cut = space;
    cut.candidates = static_cast<long>(kept->size());
    cut.mandatory = static_cast<long>(std::lower_bound(kept->begin(), kept->end(), space.mandatory) - kept->begin());
    cut.groupOf = [groupOf = space.groupOf, kept](long k) { return groupOf((*kept)[k]); };
    cut.score = [score = space.score, kept](long k) { return score((*kept)[k]); };
    cut.assemble = [assemble = space.assemble, kept](const Winners& won) {
        Winners whole = won;
        for (long& b : whole.best)
            if (b >= 0) b = (*kept)[b];
        if (whole.firstFailed >= 0) whole.firstFailed = (*kept)[whole.firstFailed];
        return assemble(whole);
    };
    return cut;
}

Rewritten searchInProcess(const SearchSpace& whole, std::chrono::steady_clock::time_point deadline, long budget) {
    const SearchSpace space = budgeted(whole, budget);
    Winners winners(space.groups);
    long k = 0;
    bool interrupted = false;
    for (; k < space.candidates; ++k) {
        // Ctrl-C stops it as the time limit does (rows of compare run in this process with --workers 1),
        // after the first candidate: a result to keep.
        interrupted = k > 0 && cas::InterruptGuard::requested();
        if (interrupted || (k >= space.mandatory && std::chrono::steady_clock::now() > deadline)) break;
        std::string why;
        const long score = scoreOrFailed(space, k, &why);
        winners.record(space, k, score, why);
        if (space.atFloor(score)) {
            Rewritten out = space.assemble(winners);
            out.choices.startsSearched = std::min(out.choices.startsSearched, k + 1);
            out.choices.splitsSearched = std::min(out.choices.splitsSearched, k + 1);
            return out;
        }
    }
    Rewritten out = space.assemble(winners);
    if (k < whole.candidates) {
        out.choices.stopped = interrupted ? "Ctrl-C" : k < space.candidates ? "time limit" : "budget";
        out.choices.splitsSearched = std::min(out.choices.splitsSearched, k);
    }
    return out;
}

Rewritten ownSearch(SearchSpace space, std::chrono::steady_clock::time_point deadline) {
    if (space.candidates <= kOwnSearchCandidates) space.mandatory = space.candidates;
    return searchInProcess(space, deadline);
}

}  // namespace lfrc::reduce
