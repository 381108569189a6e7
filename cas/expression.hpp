// Structural helpers on GiNaC expressions that never depend on GiNaC's hash-based term order.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lfrc::cas {

// A key that depends only on the mathematical structure and the symbol names, so sorting by it
// gives the same order on every run (GiNaC orders operands by hashes that follow symbol creation).
std::string canonicalKey(const GiNaC::ex& e);

// The operands of e sorted by canonicalKey.
std::vector<GiNaC::ex> sortedOperands(const GiNaC::ex& e);

// An upper bound of the total degree (|exponents| added) of e as written, without expanding.
long degreeBound(const GiNaC::ex& e);

// An upper bound of the number of terms that expanding e can produce (saturates at `cap`).
double expandedTermBound(const GiNaC::ex& e, double cap = 1e12);

// The expression printed with exact rationals, operands in canonical order (for --show-form).
std::string toText(const GiNaC::ex& e);

}  // namespace lfrc::cas
