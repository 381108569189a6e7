#include "lfrc/reduce/scalar.hpp"

#include <algorithm>
#include <numeric>

#include "lfrc/cas/laurent.hpp"
#include "lfrc/reduce/direct.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

Ordering entryParameters(const ex& entry, const std::vector<symbol>& parameters) {
    Ordering out;
    for (const auto& p : parameters)
        if (entry.has(p)) out.push_back(p);
    return out;
}

Ordering defaultOrdering(const ex& entry, const std::vector<symbol>& parameters) {
    Ordering used = entryParameters(entry, parameters);
    cas::Fraction f = cas::laurentOrFraction(entry, parameters);
    std::vector<int> power(used.size(), 0);
    for (std::size_t i = 0; i < used.size(); ++i)
        for (const ex& part : {f.numerator, f.denominator})
            power[i] = std::max({power[i], part.degree(used[i]), -part.ldegree(used[i])});
    std::vector<std::size_t> index(used.size());
    std::iota(index.begin(), index.end(), 0);
    std::stable_sort(index.begin(), index.end(), [&](std::size_t a, std::size_t b) { return power[a] > power[b]; });
    Ordering out;
    for (auto i : index) out.push_back(used[i]);
    return out;
}

Ordering restrictOrdering(const Ordering& preferred, const ex& entry, const std::vector<symbol>& parameters) {
    Ordering out;
    for (const auto& p : preferred)
        if (entry.has(p)) out.push_back(p);
    for (const auto& p : entryParameters(entry, parameters))
        if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    return out;
}

ex smallestForm(const ex& entry, const ex& rewritten, const std::vector<symbol>& parameters) {
    const ex expanded = expandedEntry(entry, parameters);
    ex best = entry;
    long bestOrder = totalWrittenOrder(entry, parameters);
    for (const ex& candidate : {expanded, rewritten}) {
        long order = totalWrittenOrder(candidate, parameters);
        if (order < bestOrder) {
            best = candidate;
            bestOrder = order;
        }
    }
    return best;
}

std::vector<long> entryOrderFloors(const ex& entry, const std::vector<symbol>& parameters) {
    const cas::Fraction f = cas::laurentOrFraction(entry, parameters);
    std::vector<long> floors;
    for (const auto& p : parameters) {
        if (f.denominator == 1)
            floors.push_back(std::max(f.numerator.degree(p), 0) + std::max(-f.numerator.ldegree(p), 0));
        else floors.push_back(std::max(f.numerator.degree(p), f.denominator.degree(p)));
    }
    return floors;
}

long entryOrderFloor(const ex& entry, const std::vector<symbol>& parameters) {
    const std::vector<long> floors = entryOrderFloors(entry, parameters);
    return std::accumulate(floors.begin(), floors.end(), 0L);
}

long matrixOrderFloor(const matrix& m, const std::vector<symbol>& parameters) {
    std::vector<long> largest(parameters.size(), 0);
    for (unsigned k = 0; k < m.nops(); ++k) {
        const std::vector<long> floors = entryOrderFloors(m.op(k), parameters);
        std::transform(largest.begin(), largest.end(), floors.begin(), largest.begin(),
                       [](long a, long b) { return std::max(a, b); });
    }
    return std::accumulate(largest.begin(), largest.end(), 0L);
}

namespace {
bool atOrderFloor(const ex& entry, const std::vector<symbol>& parameters) {
    return totalWrittenOrder(entry, parameters) <= entryOrderFloor(entry, parameters);
}
}  // namespace

ex smallestRewrite(const ex& entry, const EntryRewrite& rewrite, const Ordering& order,
                   const std::vector<symbol>& parameters) {
    if (atOrderFloor(entry, parameters)) return entry;
    return smallestForm(entry, rewrite(entry, order), parameters);
}

Rewritten scalarPass(const matrix& m, const EntryRewrite& rewrite, const PassOptions& options) {
    const auto& parameters = options.parameters;
    matrix out(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            const Ordering order = options.ordering.empty() ? defaultOrdering(m(i, j), parameters)
                                                            : restrictOrdering(options.ordering, m(i, j), parameters);
            out(i, j) = smallestRewrite(m(i, j), rewrite, order, parameters);
        }
    return {Form::ofEntries(out), {}};
}

namespace {

// One entry of the ordering search: its searched parameters (the kMaxPermutedParameters of the
// highest powers) and the ones appended in model order.
struct SearchedEntry {
    unsigned row, col;
    Ordering permuted, fixed;
    long count;    // permuted.size()!
    bool atFloor;  // written at entryOrderFloor: no ordering can do better
};

// The rank-th permutation (lexicographic in model order) of the entry's searched parameters.
Ordering orderingOf(const SearchedEntry& e, long rank, const std::vector<symbol>& parameters) {
    auto position = [&](const symbol& p) { return std::find(parameters.begin(), parameters.end(), p); };
    Ordering sorted = e.permuted;
    std::sort(sorted.begin(), sorted.end(),
              [&](const symbol& a, const symbol& b) { return position(a) < position(b); });
    Ordering out = nthPermutation(sorted, rank);
    out.insert(out.end(), e.fixed.begin(), e.fixed.end());
    return out;
}

}  // namespace

long factorial(std::size_t k) { return k <= 1 ? 1 : static_cast<long>(k) * factorial(k - 1); }

// Factorial number system: no need to step through the earlier permutations.
Ordering nthPermutation(Ordering items, long rank) {
    Ordering out;
    for (std::size_t k = items.size(); k > 0; --k) {
        const long f = factorial(k - 1);
        out.push_back(items[rank / f]);
        items.erase(items.begin() + rank / f);
        rank %= f;
    }
    return out;
}

Ordering nthPermutationLeadingFirst(Ordering items, long rank) {
    Ordering out;
    for (std::size_t k = items.size(); k > 0; --k) {
        const long pick = rank % static_cast<long>(k);
        out.push_back(items[pick]);
        items.erase(items.begin() + pick);
        rank /= static_cast<long>(k);
    }
    return out;
}

namespace {

std::vector<SearchedEntry> searchedEntries(const matrix& m, const std::vector<symbol>& parameters) {
    std::vector<SearchedEntry> entries;
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            const Ordering used = defaultOrdering(m(i, j), parameters);  // highest power first
            SearchedEntry e{i, j, {}, {}, 1, atOrderFloor(m(i, j), parameters)};
            if (e.atFloor) {  // as written already: one candidate, never rewritten
                entries.push_back(e);
                continue;
            }
            e.permuted.assign(used.begin(), used.begin() + std::min(used.size(), kMaxPermutedParameters));
            if (used.size() > kMaxPermutedParameters)
                for (const auto& p : parameters)
                    if (std::find(used.begin() + kMaxPermutedParameters, used.end(), p) != used.end())
                        e.fixed.push_back(p);
            e.count = factorial(e.permuted.size());
            entries.push_back(e);
        }
    return entries;
}

}  // namespace

SearchSpace orderingSearch(const matrix& m, const EntryRewrite& rewrite, const PassOptions& options) {
    const auto& parameters = options.parameters;
    auto entries = std::make_shared<std::vector<SearchedEntry>>(searchedEntries(m, parameters));
    auto offset = std::make_shared<std::vector<long>>(1, 0);
    for (const auto& e : *entries) offset->push_back(offset->back() + e.count);
    // Candidate t is ordering number t - offset[e] of entry e.
    auto locate = [offset](long t) {
        const std::size_t e = std::upper_bound(offset->begin(), offset->end(), t) - offset->begin() - 1;
        return std::pair<std::size_t, long>{e, t - (*offset)[e]};
    };
    SearchSpace space;
    space.candidates = offset->back();
    space.groups = entries->size();
    space.what = "orderings";
    space.mandatory = 0;  // an entry not reached keeps the pass's own ordering (assemble)
    space.groupOf = [locate](long t) { return locate(t).first; };
    space.score = [=](long t) {
        auto [e, rank] = locate(t);
        const SearchedEntry& entry = (*entries)[e];
        const ex& original = m(entry.row, entry.col);
        if (entry.atFloor) return totalWrittenOrder(original, parameters);
        return totalWrittenOrder(rewrite(original, orderingOf(entry, rank, parameters)), parameters);
    };
    space.assemble = [=](const Winners& won) {
        const std::vector<long>& winners = won.best;
        Rewritten out;
        matrix chosen(m.rows(), m.cols());
        for (std::size_t e = 0; e < entries->size(); ++e) {
            const SearchedEntry& entry = (*entries)[e];
            const ex& original = m(entry.row, entry.col);
            Ordering ordering;
            ex form = original;
            if (entry.atFloor) {
                chosen(entry.row, entry.col) = original;
                out.choices.orderings.push_back({entry.row, entry.col, defaultOrdering(original, parameters),
                                                 totalWrittenOrder(original, parameters)});
                continue;
            }
            if (winners[e] >= 0) {
                ordering = orderingOf(entry, locate(winners[e]).second, parameters);
                form = rewrite(original, ordering);
            }
            // An entry the search did not reach, or not through (a time limit, Ctrl-C), keeps at least
            // the pass's own ordering: a search cut short is never worse than no search.
            const Ordering own = defaultOrdering(original, parameters);
            const ex byOwn = rewrite(original, own);
            if (winners[e] < 0 || totalWrittenOrder(byOwn, parameters) < totalWrittenOrder(form, parameters)) {
                ordering = own;
                form = byOwn;
            }
            chosen(entry.row, entry.col) = smallestForm(original, form, parameters);
            out.choices.orderings.push_back(
                {entry.row, entry.col, ordering, totalWrittenOrder(chosen(entry.row, entry.col), parameters)});
        }
        out.form = Form::ofEntries(chosen);
        return out;
    };
    return space;
}

}  // namespace lfrc::reduce
