// [Hecker, §3.3.1]: nested multivariate Horner form (negative powers like positive ones).
#include "lfrc/reduce/horner.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/laurent.hpp"
#include "lfrc/reduce/internal/univariate.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {

// Horner in order[i], coefficients in Horner form of order[i+1], ...
ex hornerPolynomial(const ex& p, const Ordering& order, std::size_t i) {
    ex e = p.expand();
    while (i < order.size() && !e.has(order[i])) ++i;
    if (i == order.size()) return e;
    const symbol& x = order[i];
    const int lowest = e.ldegree(x), highest = e.degree(x);
    std::vector<ex> coefficients;
    for (int k = lowest; k <= highest; ++k) coefficients.push_back(e.coeff(x, k));
    return hornerInOne(coefficients, lowest, x, [&](const ex& c) { return hornerPolynomial(c, order, i + 1); });
}

// The Horner form of p, or the product of the Horner forms of its factors over the rationals
// when that is smaller ([Hecker, Example 3.5]: the denominator factors as (d1^2 - 4 d1 + 3)(d1 + d2)).
// GiNaC's factor() takes seconds to minutes on sparse high powers (x^30 + y^30: 4.5 s), so it is
// not called where the whole form is already at the floor no factoring can go below (the degrees of
// factors add up).
ex hornerOfFactors(const ex& p, const Ordering& order) {
    ex whole = hornerPolynomial(p, order, 0);
    if (!p.info(info_flags::polynomial)) return whole;
    if (totalWrittenOrder(whole, order) <= entryOrderFloor(p, order)) return whole;
    ex factored = cas::factored(p);
    if (!is_a<mul>(factored) && !is_a<power>(factored)) return whole;
    exvector factors = is_a<mul>(factored) ? exvector(factored.begin(), factored.end()) : exvector{factored};
    std::sort(factors.begin(), factors.end(),
              [](const ex& a, const ex& b) { return cas::canonicalKey(a) < cas::canonicalKey(b); });
    ex product = 1;
    for (const auto& f : factors) {
        if (is_a<power>(f)) product *= pow(hornerPolynomial(f.op(0), order, 0), f.op(1));
        else product *= hornerPolynomial(f, order, 0);
    }
    return totalWrittenOrder(product, order) < totalWrittenOrder(whole, order) ? product : whole;
}

}  // namespace

ex hornerEntry(const ex& entry, const Ordering& order) {
    cas::Fraction f = cas::laurentOrFraction(entry, order);
    ex numerator = hornerOfFactors(f.numerator, order);
    if (f.denominator == 1) return numerator;
    return numerator * pow(hornerOfFactors(f.denominator, order), -1);
}

}  // namespace lfrc::reduce

namespace lfrc::reduce {

Rewritten horner(const GiNaC::matrix& m, const PassOptions& options) { return scalarPass(m, hornerEntry, options); }

SearchSpace hornerSearch(const GiNaC::matrix& m, const PassOptions& options) {
    return orderingSearch(m, hornerEntry, options);
}

}  // namespace lfrc::reduce
