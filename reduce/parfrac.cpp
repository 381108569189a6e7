// [Hecker, §3.3.2]: multivariate partial fractions. W.r.t. the first parameter x of the ordering the
// denominator is factored over the rationals (factors that do not split stay whole), the entry is
// split into its polynomial part and the sum of A_ij / f_i^j (deg_x A_ij < deg_x f_i, found by
// comparing coefficients), and every coefficient is treated again w.r.t. the next parameter.
#include "cas/expression.hpp"
#include "reduce/horner.hpp"
#include "reduce/parfrac.hpp"
#include "reduce/internal/univariate.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {

struct Factor {
    ex base;
    int multiplicity;
};

ex partialFractionsFrom(const ex& e, const Ordering& order, std::size_t i) {
    while (i < order.size() && !e.has(order[i])) ++i;
    if (i == order.size()) return e.normal();
    const symbol& x = order[i];
    auto inner = [&](const ex& c) { return partialFractionsFrom(c, order, i + 1); };
    ex nd = e.normal().numer_denom();
    const ex numerator = nd.op(0), denominator = nd.op(1);
    if (!denominator.has(x)) return hornerInOne(univariate(numerator / denominator, x).coefficients, 0, x, inner);

    // Factors of the denominator that depend on x, in canonical order; the rest is x-free.
    std::vector<Factor> factors;
    ex free = 1;
    ex factored = factor(denominator);
    exvector parts = is_a<mul>(factored) ? exvector(factored.begin(), factored.end()) : exvector{factored};
    for (const auto& f : parts) {
        ex base = is_a<power>(f) ? f.op(0) : f;
        int k = is_a<power>(f) ? ex_to<numeric>(f.op(1)).to_int() : 1;
        if (base.has(x)) factors.push_back({base, k});
        else free *= f;
    }
    std::sort(factors.begin(), factors.end(),
              [](const Factor& a, const Factor& b) { return cas::canonicalKey(a.base) < cas::canonicalKey(b.base); });
    ex dx = 1;
    for (const auto& f : factors) dx *= pow(f.base, f.multiplicity);
    UnivariatePolynomial quotient, remainder;
    divide(univariate(numerator, x), univariate(dx.expand(), x), quotient, remainder);
    for (auto& c : quotient.coefficients) c = (c / free).normal();
    ex result = hornerInOne(quotient.coefficients, 0, x, inner);
    if (remainder.isZero()) return result;

    // remainder = sum_ij A_ij * dx / f_i^j, unknown coefficients of the A_ij.
    lst unknowns;
    std::vector<std::vector<std::vector<symbol>>> a(factors.size());
    ex sum = 0;
    for (std::size_t f = 0; f < factors.size(); ++f) {
        const int degree = factors[f].base.degree(x);
        for (int j = 1; j <= factors[f].multiplicity; ++j) {
            std::vector<symbol> coefficients;
            ex A = 0;
            for (int l = 0; l < degree; ++l) {
                coefficients.emplace_back();
                unknowns.append(coefficients.back());
                A += coefficients.back() * pow(x, l);
            }
            a[f].push_back(coefficients);
            ex cofactor = pow(factors[f].base, factors[f].multiplicity - j);
            for (std::size_t g = 0; g < factors.size(); ++g)
                if (g != f) cofactor *= pow(factors[g].base, factors[g].multiplicity);
            sum += A * cofactor;
        }
    }
    ex difference = (sum - expression(remainder, x)).expand();
    lst equations;
    for (int k = 0; k < static_cast<int>(unknowns.nops()); ++k) equations.append(difference.coeff(x, k) == 0);
    ex solution = lsolve(equations, unknowns);
    exmap values;
    for (const auto& s : solution) values[s.op(0)] = s.op(1);
    for (std::size_t f = 0; f < factors.size(); ++f) {
        // Nested in 1/f: (A_1 + (A_2 + ... A_p / f) / f) / f, so f counts p times, not p(p+1)/2.
        const ex base = hornerEntry(factors[f].base, Ordering(order.begin() + i, order.end()));
        ex acc = 0;
        for (int j = factors[f].multiplicity; j >= 1; --j) {
            std::vector<ex> coefficients;
            for (const auto& s : a[f][j - 1]) coefficients.push_back((s.subs(values) / free).normal());
            acc = hornerInOne(coefficients, 0, x, inner) + acc;
            acc = acc * pow(base, -1);
        }
        result += acc;
    }
    return result;
}

}  // namespace

ex partialFractionEntry(const ex& entry, const Ordering& order) { return partialFractionsFrom(entry, order, 0); }

}  // namespace lfrc::reduce

namespace lfrc::reduce {

Rewritten parfrac(const GiNaC::matrix& m, const PassOptions& options) { return scalarPass(m, partialFractionEntry, options); }

SearchSpace parfracSearch(const GiNaC::matrix& m, const PassOptions& options) { return orderingSearch(m, partialFractionEntry, options); }

}  // namespace lfrc::reduce
