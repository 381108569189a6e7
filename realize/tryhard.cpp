#include "realize/tryhard.hpp"

#include <algorithm>
#include <numeric>

#include "cas/error.hpp"
#include "cas/laurent.hpp"

namespace lfrc {
using namespace GiNaC;

namespace {

struct Entry {
    unsigned row, col;
    reduce::Ordering permuted, fixed;  // permuted: searched; fixed: appended in model order
    long count;                        // permuted.size()!
};

long factorial(std::size_t k) { return k <= 1 ? 1 : static_cast<long>(k) * factorial(k - 1); }

// The rank-th permutation (lexicographic in model order) of the entry's searched parameters.
reduce::Ordering orderingOf(const Entry& e, long rank, const std::vector<symbol>& parameters) {
    std::vector<int> index;
    for (const auto& p : e.permuted)
        index.push_back(static_cast<int>(std::find(parameters.begin(), parameters.end(), p) - parameters.begin()));
    std::sort(index.begin(), index.end());
    // Factorial number system: no need to step through the earlier permutations.
    reduce::Ordering out;
    for (std::size_t k = index.size(); k > 0; --k) {
        const long f = factorial(k - 1);
        const long digit = rank / f;
        rank %= f;
        out.push_back(parameters[index[digit]]);
        index.erase(index.begin() + digit);
    }
    out.insert(out.end(), e.fixed.begin(), e.fixed.end());
    return out;
}

std::vector<Entry> entriesOf(const matrix& m, const std::vector<symbol>& parameters) {
    std::vector<Entry> entries;
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            reduce::Ordering used = reduce::defaultOrdering(m(i, j), parameters);  // highest power first
            Entry e{i, j, {}, {}, 1};
            e.permuted.assign(used.begin(), used.begin() + std::min(used.size(), kMaxPermutedParameters));
            if (used.size() > kMaxPermutedParameters)
                for (const auto& p : parameters)
                    if (std::find(used.begin() + kMaxPermutedParameters, used.end(), p) != used.end()) e.fixed.push_back(p);
            e.count = factorial(e.permuted.size());
            entries.push_back(e);
        }
    return entries;
}

}  // namespace

TryHardResult tryHardScalar(const matrix& m, const reduce::EntryRewrite& rewrite, const std::vector<symbol>& parameters,
                            const TryHardOptions& options) {
    const auto entries = entriesOf(m, parameters);
    std::vector<long> offset{0};
    for (const auto& e : entries) offset.push_back(offset.back() + e.count);
    const long total = offset.back();
    auto candidate = [&](long t) {
        const std::size_t e = std::upper_bound(offset.begin(), offset.end(), t) - offset.begin() - 1;
        return std::pair<std::size_t, long>{e, t - offset[e]};
    };
    auto evaluate = [&](long t) {
        auto [e, rank] = candidate(t);
        const Entry& entry = entries[e];
        return reduce::totalWrittenOrder(rewrite(m(entry.row, entry.col), orderingOf(entry, rank, parameters)), parameters);
    };

    TryHardResult result;
    result.candidates = total;
    SearchResult search = parallelMinimum(total, entries.size(), [&](long t) { return candidate(t).first; }, evaluate,
                                          options, "orderings");
    result.evaluated = search.evaluated;
    result.interrupted = search.interrupted;

    matrix out(m.rows(), m.cols());
    for (std::size_t e = 0; e < entries.size(); ++e) {
        const Entry& entry = entries[e];
        const ex& original = m(entry.row, entry.col);
        if (search.best[e] < 0) {  // not reached before the interruption: the entry as it is
            out(entry.row, entry.col) = reduce::smallestForm(original, original, parameters);
            result.orderings.push_back({entry.row, entry.col, {}, reduce::totalWrittenOrder(out(entry.row, entry.col), parameters)});
            continue;
        }
        reduce::Ordering ordering = orderingOf(entry, candidate(search.best[e]).second, parameters);
        out(entry.row, entry.col) = reduce::smallestForm(original, rewrite(original, ordering), parameters);
        result.orderings.push_back({entry.row, entry.col, ordering, reduce::totalWrittenOrder(out(entry.row, entry.col), parameters)});
    }
    result.form = reduce::Form::ofEntries(out);
    return result;
}

}  // namespace lfrc
