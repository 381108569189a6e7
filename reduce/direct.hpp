// The direct method `none` (section 3.2): every entry in its expanded Laurent form, a rational
// entry as expanded numerator over expanded denominator of its normal form.
#pragma once
#include "reduce/form.hpp"

namespace lfrc::reduce {

// One entry in its expanded Laurent form, or expanded numerator over expanded denominator.
GiNaC::ex expandedEntry(const GiNaC::ex& entry, const std::vector<GiNaC::symbol>& parameters);

Form directForm(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);

// The model as written, entries untouched (method `written`).
Form writtenForm(const GiNaC::matrix& m);

}  // namespace lfrc::reduce
