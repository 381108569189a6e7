// The direct methods [Hecker, §3.2]: `none`, every entry in its expanded Laurent form (a rational
// entry as expanded numerator over expanded denominator of its normal form), so its order is the
// order metric of [Hecker, Definition 3.3]; and `written`, the entries as the model writes them.
#pragma once
#include "lfrc/reduce/pass.hpp"

namespace lfrc::reduce {

// One entry in its expanded Laurent form, or expanded numerator over expanded denominator.
GiNaC::ex expandedEntry(const GiNaC::ex& entry, const std::vector<GiNaC::symbol>& parameters);

Form directForm(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);
Form writtenForm(const GiNaC::matrix& m);

Rewritten none(const GiNaC::matrix& m, const PassOptions& options);     // method `none`
Rewritten written(const GiNaC::matrix& m, const PassOptions& options);  // method `written`

}  // namespace lfrc::reduce
