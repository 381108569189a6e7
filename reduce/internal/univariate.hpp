// Polynomials in one parameter x whose coefficients are rational functions of the other
// parameters: the Euclidean steps of partial and continued fractions (3.3.2, 3.3.3) need division
// over that field, which GiNaC's quo/rem refuse (they work over the rationals only).
#pragma once
#include <ginac/ginac.h>

#include <functional>
#include <vector>

namespace lfrc::reduce {

struct UnivariatePolynomial {
    std::vector<GiNaC::ex> coefficients;  // of x^0, x^1, ...; each normal(), no trailing zeros
    int degree() const { return static_cast<int>(coefficients.size()) - 1; }  // -1 for zero
    bool isZero() const { return coefficients.empty(); }
};

// p must be a polynomial in x (its coefficients may be rational in other symbols).
UnivariatePolynomial univariate(const GiNaC::ex& p, const GiNaC::symbol& x);
GiNaC::ex expression(const UnivariatePolynomial& p, const GiNaC::symbol& x);

// a = q * b + r with deg r < deg b.
void divide(const UnivariatePolynomial& a, const UnivariatePolynomial& b, UnivariatePolynomial& q,
            UnivariatePolynomial& r);

// Horner form in x [Hecker, §3.3.1] of sum_k c_k x^k, k from `lowest` (may be negative), each
// coefficient rewritten by `inner` first: c_0 + x (c_1 + x (...)) + x^-1 (c_-1 + x^-1 (...)).
GiNaC::ex hornerInOne(const std::vector<GiNaC::ex>& coefficients, int lowest, const GiNaC::symbol& x,
                      const std::function<GiNaC::ex(const GiNaC::ex&)>& inner);

}  // namespace lfrc::reduce
