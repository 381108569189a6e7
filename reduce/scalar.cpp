#include "reduce/scalar.hpp"

#include <algorithm>
#include <numeric>

#include "cas/laurent.hpp"
#include "reduce/direct.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

EntryRewrite scalarRewrite(const std::string& method) {
    if (method == "horner") return hornerEntry;
    if (method == "parfrac") return partialFractionEntry;
    if (method == "confrac") return continuedFractionEntry;
    return nullptr;
}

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

Form scalarPass(const matrix& m, const EntryRewrite& rewrite, const std::function<Ordering(unsigned, unsigned)>& orderFor,
                const std::vector<symbol>& parameters) {
    matrix out(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j)
            out(i, j) = smallestForm(m(i, j), rewrite(m(i, j), orderFor(i, j)), parameters);
    return Form::ofEntries(out);
}

}  // namespace lfrc::reduce
