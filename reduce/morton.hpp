// Morton's method [Hecker, §3.4.1]: G = G0 + sum_i c_i(delta) G_i with the rank factorizations
// G_i = L_i R_i of the SVD, realized as L_i (c_i I) R_i.
#pragma once
#include "lfrc/reduce/pass.hpp"

namespace lfrc::reduce {

// The c_i are the distinct Laurent monomials of the entries; a rational entry that is not Laurent
// counts as one coefficient function of its own (shared by the entries proportional to it).
Form mortonForm(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                double tolerance = cas::kSvdTolerance);
// The same with the coefficient functions c_i given (Laurent polynomials): every entry must be a
// constant combination a_0 + sum a_i c_i of them, found exactly; otherwise InputError names the entry.
Form mortonForm(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                const std::vector<GiNaC::ex>& functions, double tolerance = cas::kSvdTolerance);

// Method `morton`: options.coefficients, when given, are the c_i.
Rewritten morton(const GiNaC::matrix& m, const PassOptions& options);

}  // namespace lfrc::reduce
