// Method `parfrac`: multivariate partial fractions [Hecker, §3.3.2] w.r.t. the first parameter, every term again w.r.t.
// the next.
#pragma once
#include "lfrc/reduce/scalar.hpp"

namespace lfrc::reduce {

// One entry for the given ordering of its parameters.
GiNaC::ex partialFractionEntry(const GiNaC::ex& entry, const Ordering& order);

Rewritten parfrac(const GiNaC::matrix& m, const PassOptions& options);
SearchSpace parfracSearch(const GiNaC::matrix& m, const PassOptions& options);

}  // namespace lfrc::reduce
