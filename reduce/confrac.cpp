// [Hecker, §3.3.3]: continued-fraction form w.r.t. one parameter, g = P0 + c1/(P1 + c2/(P2 + ...)),
// each remainder split into its content c_k (free of the parameter) and primitive part, so the
// coefficients stay outside the nested denominators ([Hecker, Example 3.6] reaches order 4 this way).
#include "reduce/confrac.hpp"
#include "reduce/horner.hpp"
#include "reduce/internal/univariate.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {

ex continuedFractionFrom(const ex& e, const Ordering& order, std::size_t i);

// Coefficients (free of order[i]) nested in the remaining parameters: the smaller of the
// continued-fraction and the Horner form.
ex coefficientForm(const ex& c, const Ordering& order, std::size_t i) {
    Ordering rest(order.begin() + i + 1, order.end());
    ex viaConfrac = continuedFractionFrom(c, order, i + 1), viaHorner = hornerEntry(c, rest);
    return totalWrittenOrder(viaHorner, rest) < totalWrittenOrder(viaConfrac, rest) ? viaHorner : viaConfrac;
}

ex fraction(const UnivariatePolynomial& a, const UnivariatePolynomial& b, const Ordering& order, std::size_t i) {
    const symbol& x = order[i];
    UnivariatePolynomial q, r;
    divide(a, b, q, r);
    auto inner = [&](const ex& c) { return coefficientForm(c, order, i); };
    ex part = hornerInOne(q.coefficients, 0, x, inner);
    if (r.isZero()) return part;
    ex nd = expression(r, x).normal().numer_denom();
    ex content = nd.op(0).content(x);
    ex primitive = (nd.op(0) / content).normal();
    return part + inner((content / nd.op(1)).normal()) * pow(fraction(b, univariate(primitive, x), order, i), -1);
}

ex continuedFractionFrom(const ex& e, const Ordering& order, std::size_t i) {
    while (i < order.size() && !e.has(order[i])) ++i;
    if (i == order.size()) return e.normal();
    const symbol& x = order[i];
    ex nd = e.normal().numer_denom();
    ex numerator = nd.op(0), denominator = nd.op(1);
    if (denominator.degree(x) == denominator.ldegree(x)) {
        // Laurent in x (the denominator is c * x^k): Euclid's steps would only add denominators that
        // vanish inside the box, so the continued fraction is the Horner form in x and 1/x.
        ex laurent = (numerator / denominator).expand();
        std::vector<ex> coefficients;
        const int lowest = laurent.ldegree(x);
        for (int k = lowest; k <= laurent.degree(x); ++k) coefficients.push_back(laurent.coeff(x, k));
        return hornerInOne(coefficients, lowest, x, [&](const ex& c) { return coefficientForm(c, order, i); });
    }
    return fraction(univariate(numerator, x), univariate(denominator, x), order, i);
}

}  // namespace

ex continuedFractionEntry(const ex& entry, const Ordering& order) { return continuedFractionFrom(entry, order, 0); }

}  // namespace lfrc::reduce

namespace lfrc::reduce {

Rewritten confrac(const GiNaC::matrix& m, const PassOptions& options) {
    return scalarPass(m, continuedFractionEntry, options);
}

SearchSpace confracSearch(const GiNaC::matrix& m, const PassOptions& options) {
    return orderingSearch(m, continuedFractionEntry, options);
}

}  // namespace lfrc::reduce
