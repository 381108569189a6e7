// Structural helpers on GiNaC expressions that never depend on GiNaC's hash-based term order.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lfrc::cas {

// GiNaC orders operands by hashes that change from run to run, and inside products it pulls the
// sign out of a sum according to that order: (-c)*(a - b) one run, c*(b - a) the next. Canonical
// names the version of e whose leading term (by key) is positive: e == sign * canonical version.
// The key depends only on that version's structure and symbol names, never on GiNaC's order.
struct Canonical {
    int sign;
    std::string key;
};
Canonical canonical(const GiNaC::ex& e);
std::string canonicalKey(const GiNaC::ex& e);

// The operands of e sorted by canonicalKey.
std::vector<GiNaC::ex> sortedOperands(const GiNaC::ex& e);

// An upper bound of the total degree (|exponents| added) of e as written, without expanding.
long degreeBound(const GiNaC::ex& e);

// An upper bound of the number of terms that expanding e can produce (saturates at `cap`).
double expandedTermBound(const GiNaC::ex& e, double cap = 1e12);

// GiNaC's factor(), cached (cas/memo.hpp): a search factors the same entries for every ordering it
// tries.
GiNaC::ex factored(const GiNaC::ex& polynomial);

// The expression printed with exact rationals, operands in canonical order (for --show-form).
std::string toText(const GiNaC::ex& e);

}  // namespace lfrc::cas
