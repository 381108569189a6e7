// Method `confrac`: continued fraction [Hecker, §3.3.3] w.r.t. the first parameter, coefficients nested in the others.
#pragma once
#include "lfrc/reduce/scalar.hpp"

namespace lfrc::reduce {

// One entry for the given ordering of its parameters. With a box, a Euclid step whose remainder (or
// the denominator of a quotient's coefficient) may vanish in it is not taken: the entry from there on
// is the Horner form of its fraction, whose denominator is one already known not to vanish. (The
// continued fraction equals the entry as a rational function, but its LFR is singular where a nested
// denominator vanishes: the cart-pole's pole angle 0 in the middle of its box.)
GiNaC::ex continuedFractionEntry(const GiNaC::ex& entry, const Ordering& order,
                                 const std::optional<cas::Box>& box = std::nullopt);

Rewritten confrac(const GiNaC::matrix& m, const PassOptions& options);
SearchSpace confracSearch(const GiNaC::matrix& m, const PassOptions& options);

}  // namespace lfrc::reduce
