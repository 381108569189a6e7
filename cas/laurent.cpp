#include "lfrc/cas/laurent.hpp"

#include <algorithm>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/memo.hpp"

namespace lfrc::cas {
using namespace GiNaC;

namespace {

// Above this many terms an expansion is refused before it starts: its order would be far above any
// --max-order, and GiNaC would take minutes and gigabytes to expand it ((d1+d2+d3+d4)^225: 2e6 terms).
constexpr double kMaxExpandedTerms = 1e5;
constexpr std::size_t kFractionMemoEntries = 20000;

int indexOf(const ex& s, const std::vector<symbol>& parameters) {
    for (std::size_t i = 0; i < parameters.size(); ++i)
        if (s.is_equal(parameters[i])) return static_cast<int>(i);
    return -1;
}

// Splits a monomial into coefficient and exponents; false if it is not a Laurent monomial.
bool splitMonomial(const ex& term, const std::vector<symbol>& parameters, LaurentTerm& out) {
    out.coefficient = 1;
    out.exponents.assign(parameters.size(), 0);
    auto factor = [&](const ex& f) {
        ex base = f;
        long k = 1;
        if (is_a<power>(f)) {
            base = f.op(0);
            if (!is_a<numeric>(f.op(1)) || !ex_to<numeric>(f.op(1)).is_integer()) return false;
            k = ex_to<numeric>(f.op(1)).to_long();
        }
        int i = indexOf(base, parameters);
        if (i >= 0) {
            out.exponents[i] += static_cast<int>(k);
            return true;
        }
        for (const auto& p : parameters)
            if (f.has(p)) return false;
        out.coefficient *= f;
        return true;
    };
    if (is_a<mul>(term)) {
        for (const auto& f : term)
            if (!factor(f)) return false;
        return true;
    }
    return factor(term);
}

ex expandGuarded(const ex& e) {
    if (expandedTermBound(e) > kMaxExpandedTerms)
        throw InputError("expanding '" + toText(e).substr(0, 80) +
                         "' could give more than 1e5 terms, far above what an LFR can have");
    return e.expand();
}

}  // namespace

std::vector<LaurentTerm> laurentTerms(const ex& e, const std::vector<symbol>& parameters) {
    ex expanded = expandGuarded(e);
    std::vector<LaurentTerm> terms;
    auto add1 = [&](const ex& t) {
        LaurentTerm term;
        if (!splitMonomial(t, parameters, term))
            throw InputError("not a Laurent polynomial: " + toText(e).substr(0, 120));
        terms.push_back(term);
    };
    if (expanded.is_zero()) return terms;
    if (is_a<add>(expanded))
        for (const auto& t : expanded) add1(t);
    else add1(expanded);
    std::sort(terms.begin(), terms.end(),
              [](const LaurentTerm& a, const LaurentTerm& b) { return a.exponents < b.exponents; });
    // Merge terms with equal exponents (a non-parameter symbol in a coefficient can split them).
    std::vector<LaurentTerm> merged;
    for (auto& t : terms) {
        if (!merged.empty() && merged.back().exponents == t.exponents) merged.back().coefficient += t.coefficient;
        else merged.push_back(t);
    }
    merged.erase(
        std::remove_if(merged.begin(), merged.end(), [](const LaurentTerm& t) { return t.coefficient.is_zero(); }),
        merged.end());
    return merged;
}

ex laurentExpression(const std::vector<LaurentTerm>& terms, const std::vector<symbol>& parameters) {
    exvector sum;
    for (const auto& t : terms) {
        exvector factors{t.coefficient};
        for (std::size_t i = 0; i < parameters.size(); ++i)
            if (t.exponents[i] != 0) factors.push_back(pow(parameters[i], t.exponents[i]));
        sum.push_back(mul(factors));
    }
    return add(sum);
}

numeric largestCoefficient(const ex& polynomial, const std::vector<symbol>& parameters) {
    numeric largest = 0;
    for (const auto& t : laurentTerms(polynomial, parameters)) {
        if (!is_a<numeric>(t.coefficient)) return 1;
        const numeric c = ex_to<numeric>(t.coefficient);
        if (abs(c) > abs(largest)) largest = c;
    }
    return largest.is_zero() ? numeric(1) : abs(largest);
}

namespace {
Fraction computedFraction(const ex& e, const std::vector<symbol>& parameters) {
    ex nd = e.normal().numer_denom();
    ex den = nd.op(1);
    LaurentTerm probe;
    if (splitMonomial(den, parameters, probe))
        return {laurentExpression(laurentTerms(nd.op(0) / den, parameters), parameters), 1};
    den = expandGuarded(den);
    const numeric scale = largestCoefficient(den, parameters);
    return {expandGuarded(nd.op(0) / scale), expandGuarded(den / scale)};
}
}  // namespace

Fraction laurentOrFraction(const ex& e, const std::vector<symbol>& parameters) {
    // Every pass asks for its entries' fractions, and a search for each of its candidates.
    static ExpressionMemo<Fraction> memo(kFractionMemoEntries);
    lst key{e};
    for (const auto& p : parameters) key.append(p);
    return memo.get(key, [&] { return computedFraction(e, parameters); });
}

std::vector<long> orderMetric(const ex& e, const std::vector<symbol>& parameters) {
    std::vector<long> order(parameters.size(), 0);
    Fraction f = laurentOrFraction(e, parameters);
    for (const ex& part : {f.numerator, f.denominator})
        for (const auto& t : laurentTerms(part, parameters))
            for (std::size_t i = 0; i < parameters.size(); ++i) order[i] += std::abs(t.exponents[i]);
    return order;
}

std::vector<long> orderMetric(const matrix& m, const std::vector<symbol>& parameters) {
    std::vector<long> order(parameters.size(), 0);
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            auto entry = orderMetric(m(i, j), parameters);
            for (std::size_t k = 0; k < order.size(); ++k) order[k] += entry[k];
        }
    return order;
}

}  // namespace lfrc::cas
