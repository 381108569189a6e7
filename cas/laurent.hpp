// Expanded (Laurent) polynomial forms over an ordered list of parameters, and the order metric of
// [Hecker, §3.2, Definition 3.3]: the sum of |exponents| over the monomials, per parameter.
#pragma once
#include <ginac/ginac.h>

#include <vector>

namespace lfrc::cas {

struct LaurentTerm {
    GiNaC::ex coefficient;       // free of the parameters
    std::vector<int> exponents;  // one per parameter, negative for reciprocal powers
};

// The expanded form of a Laurent polynomial, terms sorted by exponent vector (never by GiNaC's
// internal order). Throws lfrc::Error if e is not a Laurent polynomial in `parameters`.
std::vector<LaurentTerm> laurentTerms(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& parameters);

// The Laurent polynomial rebuilt from sorted terms, each term c * prod p_i^e_i.
GiNaC::ex laurentExpression(const std::vector<LaurentTerm>& terms, const std::vector<GiNaC::symbol>& parameters);

// The coefficient of largest magnitude of a polynomial in `parameters` (1 when a coefficient is not
// a number, or the polynomial is zero).
GiNaC::numeric largestCoefficient(const GiNaC::ex& polynomial, const std::vector<GiNaC::symbol>& parameters);

// numerator / denominator of the normal form, or {e, 1} (expanded) when e is Laurent. Both are
// divided by the denominator's largest coefficient: GiNaC's normal form has integer coefficients
// (10^30 x + 10^30 for 1/(x + 1) beside a 10^-30), which would carry numbers beyond double precision
// into an LFR whose model has none.
struct Fraction {
    GiNaC::ex numerator, denominator;  // denominator == 1 for Laurent polynomials
};
Fraction laurentOrFraction(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& parameters);

// Order metric per parameter of one entry (3.2): Laurent: of the expanded form; rational:
// ord(numerator) + ord(denominator) of the normal form.
std::vector<long> orderMetric(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& parameters);
std::vector<long> orderMetric(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);

}  // namespace lfrc::cas
