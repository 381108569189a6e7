// [Hecker, §3.3.3]: continued-fraction form w.r.t. one parameter, g = P0 + c1/(P1 + c2/(P2 + ...)),
// each remainder split into its content c_k (free of the parameter) and primitive part, so the
// coefficients stay outside the nested denominators ([Hecker, Example 3.6] reaches order 4 this way).
#include "lfrc/reduce/confrac.hpp"

#include <algorithm>

#include "lfrc/reduce/horner.hpp"
#include "lfrc/reduce/internal/univariate.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {

// What every step sees: the ordering of the parameters and the box the nested denominators must
// not vanish in (none: not checked).
struct Steps {
    const Ordering& order;
    const std::optional<cas::Box>& box;
};

ex continuedFractionFrom(const ex& e, const Steps& steps, std::size_t i);

// Coefficients (free of order[i]) nested in the remaining parameters: the smaller of the
// continued-fraction and the Horner form.
ex coefficientForm(const ex& c, const Steps& steps, std::size_t i) {
    Ordering rest(steps.order.begin() + i + 1, steps.order.end());
    ex viaConfrac = continuedFractionFrom(c, steps, i + 1), viaHorner = hornerEntry(c, rest);
    return totalWrittenOrder(viaHorner, rest) < totalWrittenOrder(viaConfrac, rest) ? viaHorner : viaConfrac;
}

// Whether a polynomial the step would divide by may vanish in the box (undecided counts as may).
bool mayVanish(const ex& polynomial, const Steps& steps) {
    return steps.box && cas::findZero(polynomial, *steps.box).outcome != cas::ZeroSearch::Outcome::NoZero;
}

// The step a/b = q + (c / d) / (b / p) with r = c p / d, p primitive in x: its new denominators are
// p, d and those of q's coefficients (powers of b's leading coefficient).
bool stepSingular(const UnivariatePolynomial& q, const ex& primitive, const ex& remainderDenominator,
                  const Steps& steps) {
    if (!steps.box) return false;
    if (mayVanish(primitive, steps) || mayVanish(remainderDenominator, steps)) return true;
    return std::any_of(q.coefficients.begin(), q.coefficients.end(),
                       [&](const ex& c) { return mayVanish(c.normal().denom(), steps); });
}

ex fraction(const UnivariatePolynomial& a, const UnivariatePolynomial& b, const Steps& steps, std::size_t i) {
    const symbol& x = steps.order[i];
    UnivariatePolynomial q, r;
    divide(a, b, q, r);
    auto inner = [&](const ex& c) { return coefficientForm(c, steps, i); };
    ex nd = r.isZero() ? ex(lst{0, 1}) : expression(r, x).normal().numer_denom();
    ex content = r.isZero() ? ex(1) : nd.op(0).content(x);
    ex primitive = r.isZero() ? ex(1) : (nd.op(0) / content).normal();
    if (stepSingular(q, primitive, nd.op(1), steps))  // b is known not to vanish: a/b as Horner's
        return hornerEntry(expression(a, x) / expression(b, x), Ordering(steps.order.begin() + i, steps.order.end()));
    ex part = hornerInOne(q.coefficients, 0, x, inner);
    if (r.isZero()) return part;
    return part + inner((content / nd.op(1)).normal()) * pow(fraction(b, univariate(primitive, x), steps, i), -1);
}

ex continuedFractionFrom(const ex& e, const Steps& steps, std::size_t i) {
    while (i < steps.order.size() && !e.has(steps.order[i])) ++i;
    if (i == steps.order.size()) return e.normal();
    const symbol& x = steps.order[i];
    ex nd = e.normal().numer_denom();
    ex numerator = nd.op(0), denominator = nd.op(1);
    if (denominator.degree(x) == denominator.ldegree(x)) {
        // Laurent in x (the denominator is c * x^k): Euclid's steps would only add denominators that
        // vanish inside the box, so the continued fraction is the Horner form in x and 1/x.
        ex laurent = (numerator / denominator).expand();
        std::vector<ex> coefficients;
        const int lowest = laurent.ldegree(x);
        for (int k = lowest; k <= laurent.degree(x); ++k) coefficients.push_back(laurent.coeff(x, k));
        return hornerInOne(coefficients, lowest, x, [&](const ex& c) { return coefficientForm(c, steps, i); });
    }
    return fraction(univariate(numerator, x), univariate(denominator, x), steps, i);
}

}  // namespace

ex continuedFractionEntry(const ex& entry, const Ordering& order, const std::optional<cas::Box>& box) {
    return continuedFractionFrom(entry, Steps{order, box}, 0);
}

}  // namespace lfrc::reduce

namespace lfrc::reduce {

namespace {
EntryRewrite withinBox(const PassOptions& options) {
    return [box = options.box](const GiNaC::ex& entry, const Ordering& order) {
        return continuedFractionEntry(entry, order, box);
    };
}
}  // namespace

Rewritten confrac(const GiNaC::matrix& m, const PassOptions& options) {
    return scalarPass(m, withinBox(options), options);
}

SearchSpace confracSearch(const GiNaC::matrix& m, const PassOptions& options) {
    return orderingSearch(m, withinBox(options), options);
}

}  // namespace lfrc::reduce
