// [Hecker, §3.3.2]: multivariate partial fractions. W.r.t. the first parameter x of the ordering the
// denominator is factored over the rationals (factors that do not split stay whole), the entry is
// split into its polynomial part and the sum of A_ij / f_i^j (deg_x A_ij < deg_x f_i, found by
// comparing coefficients), and every coefficient is treated again w.r.t. the next parameter.
#include "lfrc/reduce/parfrac.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/reduce/horner.hpp"
#include "lfrc/reduce/internal/univariate.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {

struct Factor {
    ex base;
    int multiplicity;
};

// Step 1: the denominator factored over the rationals into the factors that depend on x (in
// canonical order) and the x-free rest.
struct FactoredDenominator {
    std::vector<Factor> factors;
    ex free = 1;
    ex product() const {  // of the x factors
        ex out = 1;
        for (const auto& f : factors) out *= pow(f.base, f.multiplicity);
        return out;
    }
};
FactoredDenominator factorDenominator(const ex& denominator, const symbol& x) {
    FactoredDenominator out;
    const ex factored = cas::factored(denominator);
    const exvector parts = is_a<mul>(factored) ? exvector(factored.begin(), factored.end()) : exvector{factored};
    for (const auto& f : parts) {
        const ex base = is_a<power>(f) ? f.op(0) : f;
        const int k = is_a<power>(f) ? ex_to<numeric>(f.op(1)).to_int() : 1;
        if (base.has(x)) out.factors.push_back({base, k});
        else out.free *= f;
    }
    std::sort(out.factors.begin(), out.factors.end(),
              [](const Factor& a, const Factor& b) { return cas::canonicalKey(a.base) < cas::canonicalKey(b.base); });
    return out;
}

// Step 2: remainder = sum_ij A_ij * dx / f_i^j with deg_x A_ij < deg_x f_i; the coefficients of
// every A_ij (coefficients[f][j-1], lowest power first) by comparing coefficients (lsolve).
std::vector<std::vector<std::vector<ex>>> partialFractionNumerators(const UnivariatePolynomial& remainder,
                                                                    const FactoredDenominator& d, const symbol& x) {
    const auto& factors = d.factors;
    lst unknowns;
    std::vector<std::vector<std::vector<symbol>>> a(factors.size());
    ex sum = 0;
    for (std::size_t f = 0; f < factors.size(); ++f) {
        const int degree = factors[f].base.degree(x);
        for (int j = 1; j <= factors[f].multiplicity; ++j) {
            std::vector<symbol> coefficients(degree);
            ex A = 0;
            for (int l = 0; l < degree; ++l) {
                unknowns.append(coefficients[l]);
                A += coefficients[l] * pow(x, l);
            }
            a[f].push_back(coefficients);
            ex cofactor = pow(factors[f].base, factors[f].multiplicity - j);
            for (std::size_t g = 0; g < factors.size(); ++g)
                if (g != f) cofactor *= pow(factors[g].base, factors[g].multiplicity);
            sum += A * cofactor;
        }
    }
    const ex difference = (sum - expression(remainder, x)).expand();
    lst equations;
    for (int k = 0; k < static_cast<int>(unknowns.nops()); ++k) equations.append(difference.coeff(x, k) == 0);
    exmap values;
    for (const auto& s : lsolve(equations, unknowns)) values[s.op(0)] = s.op(1);
    std::vector<std::vector<std::vector<ex>>> out(factors.size());
    for (std::size_t f = 0; f < factors.size(); ++f)
        for (const auto& coefficients : a[f]) {
            std::vector<ex> solved;
            for (const auto& c : coefficients) solved.push_back((c.subs(values) / d.free).normal());
            out[f].push_back(solved);
        }
    return out;
}

ex partialFractionsFrom(const ex& e, const Ordering& order, std::size_t i) {
    while (i < order.size() && !e.has(order[i])) ++i;
    if (i == order.size()) return e.normal();
    const symbol& x = order[i];
    auto inner = [&](const ex& c) { return partialFractionsFrom(c, order, i + 1); };
    const ex nd = e.normal().numer_denom();
    const ex numerator = nd.op(0), denominator = nd.op(1);
    if (!denominator.has(x)) return hornerInOne(univariate(numerator / denominator, x).coefficients, 0, x, inner);

    const FactoredDenominator d = factorDenominator(denominator, x);
    UnivariatePolynomial quotient, remainder;
    divide(univariate(numerator, x), univariate(d.product().expand(), x), quotient, remainder);
    for (auto& c : quotient.coefficients) c = (c / d.free).normal();
    ex result = hornerInOne(quotient.coefficients, 0, x, inner);  // the polynomial part
    if (remainder.isZero()) return result;

    // Step 3: each factor's terms nested in 1/f: (A_1 + (A_2 + ... A_p / f) / f) / f, so f counts
    // p times, not p(p+1)/2; the A_ij again w.r.t. the next parameter.
    const auto numerators = partialFractionNumerators(remainder, d, x);
    for (std::size_t f = 0; f < d.factors.size(); ++f) {
        const ex base = hornerEntry(d.factors[f].base, Ordering(order.begin() + i, order.end()));
        ex acc = 0;
        for (int j = d.factors[f].multiplicity; j >= 1; --j) {
            acc = hornerInOne(numerators[f][j - 1], 0, x, inner) + acc;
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

Rewritten parfrac(const GiNaC::matrix& m, const PassOptions& options) {
    return scalarPass(m, partialFractionEntry, options);
}

SearchSpace parfracSearch(const GiNaC::matrix& m, const PassOptions& options) {
    return orderingSearch(m, partialFractionEntry, options);
}

}  // namespace lfrc::reduce
