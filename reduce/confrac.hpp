// Method `confrac`: continued fraction [Hecker, §3.3.3] w.r.t. the first parameter, coefficients nested in the others.
#pragma once
#include "reduce/scalar.hpp"

namespace lfrc::reduce {

// One entry for the given ordering of its parameters.
GiNaC::ex continuedFractionEntry(const GiNaC::ex& entry, const Ordering& order);

Rewritten confrac(const GiNaC::matrix& m, const PassOptions& options);
SearchSpace confracSearch(const GiNaC::matrix& m, const PassOptions& options);

}  // namespace lfrc::reduce
