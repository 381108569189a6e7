// The single-element conversions of section 3.3: each rewrites one entry for a given ordering of
// its parameters; scalarPass applies one to every entry and never makes an entry worse.
#pragma once
#include <functional>

#include "reduce/form.hpp"

namespace lfrc::reduce {

using Ordering = std::vector<GiNaC::symbol>;
using EntryRewrite = std::function<GiNaC::ex(const GiNaC::ex& entry, const Ordering& order)>;

// 3.3.1: nested multivariate Horner form; numerator and denominator of a rational entry apart.
GiNaC::ex hornerEntry(const GiNaC::ex& entry, const Ordering& order);
// 3.3.2: partial fractions w.r.t. the first parameter, every term again w.r.t. the next.
GiNaC::ex partialFractionEntry(const GiNaC::ex& entry, const Ordering& order);
// 3.3.3: continued fraction w.r.t. the first parameter, coefficients nested in the others.
GiNaC::ex continuedFractionEntry(const GiNaC::ex& entry, const Ordering& order);

// The rewrite of a pass by name ("horner", "parfrac", "confrac"); nullptr for other names.
EntryRewrite scalarRewrite(const std::string& method);

// The parameters that occur in an entry, in model order.
Ordering entryParameters(const GiNaC::ex& entry, const std::vector<GiNaC::symbol>& parameters);
// The default ordering: highest power first (ties in model order), as section 3.3.1 advises.
Ordering defaultOrdering(const GiNaC::ex& entry, const std::vector<GiNaC::symbol>& parameters);
// A user ordering restricted to the entry's parameters; the entry's others follow in model order.
Ordering restrictOrdering(const Ordering& preferred, const GiNaC::ex& entry, const std::vector<GiNaC::symbol>& parameters);

// The smallest of: the entry as written, its expanded form, the rewritten form (ties: earlier).
GiNaC::ex smallestForm(const GiNaC::ex& entry, const GiNaC::ex& rewritten, const std::vector<GiNaC::symbol>& parameters);

// The pass on a whole matrix, each entry with orderFor(row, col).
Form scalarPass(const GiNaC::matrix& m, const EntryRewrite& rewrite,
                const std::function<Ordering(unsigned, unsigned)>& orderFor, const std::vector<GiNaC::symbol>& parameters);

}  // namespace lfrc::reduce
