// Try-hard search of the scalar passes (section 3.3): every ordering of the parameters of each
// entry, independently per entry, the smallest realization kept. Candidates run in forked worker
// processes (GiNaC objects must never be shared between threads) and come back as plain numbers;
// the result does not depend on the number of workers.
#pragma once
#include <string>
#include <vector>

#include "realize/search.hpp"
#include "reduce/scalar.hpp"

namespace lfrc {

// Beyond this many parameters in an entry, only the orderings of the ones with the highest
// powers are searched; the others follow them in model order.
constexpr std::size_t kMaxPermutedParameters = 8;

using TryHardOptions = SearchOptions;

struct EntryOrdering {
    unsigned row, col;
    reduce::Ordering ordering;
    long order;  // of the chosen form
};

struct TryHardResult {
    reduce::Form form;
    std::vector<EntryOrdering> orderings;
    long candidates = 0;
    long evaluated = 0;
    bool interrupted = false;  // Ctrl-C: the best forms found so far
};

TryHardResult tryHardScalar(const GiNaC::matrix& m, const reduce::EntryRewrite& rewrite,
                            const std::vector<GiNaC::symbol>& parameters, const TryHardOptions& options);

}  // namespace lfrc
