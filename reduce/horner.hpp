// Method `horner`: nested multivariate Horner form [Hecker, §3.3.1]; numerator and denominator of a rational entry
// apart.
#pragma once
#include "lfrc/reduce/scalar.hpp"

namespace lfrc::reduce {

// One entry for the given ordering of its parameters.
GiNaC::ex hornerEntry(const GiNaC::ex& entry, const Ordering& order);

Rewritten horner(const GiNaC::matrix& m, const PassOptions& options);
SearchSpace hornerSearch(const GiNaC::matrix& m, const PassOptions& options);

}  // namespace lfrc::reduce
