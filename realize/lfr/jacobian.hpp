// Symbolic LFT differentiation [Marcos et al., §2.2, Lemma 1 and its algorithmic proof, Appendix B],
// and the derivative of an LFR in one of its parameters.
//
// Lemma 1 in the upper-LFT convention of lfrc: the nonlinear LFT y = Fu(M, Delta) v with
// v = [x; u; u_f] has y = D v + C w, w = (I - Delta A)^-1 Delta B v (16). Its linearization is
// dy/dv = D_v + C L with L = dw/dv at the equilibrium (19), the derivative of the Delta part only;
// with an LFR L = Fu(M^J, Delta^J), the linearized LFT is Fu(M_bar, Delta^J),
// M_bar = [A^J  B^J; C C^J  D_v + C D^J]  (Eq. (3), (23)).
#pragma once
#include <ginac/ginac.h>

#include <vector>

#include "lfrc/realize/lfr/lfr.hpp"

namespace lfrc::realize {

// The derivative dG/d delta_p of G = Fu(M, Delta): C (I - Delta A)^-1 P (I - A Delta)^-1 B with P
// the coordinates of p's blocks, the product of two LFRs of the same Delta: order 2 n (minimize
// after). Parameters that do not occur give the zero matrix.
Lfr derivative(const Lfr& a, int param);

// An LFR's coefficient as the exact rational it stands for: the first convergent of its continued
// fraction that rounds to the double (realizations of rational models mostly hold such short
// fractions: 0.061601 is 61601/1000000), else the double's own binary value.
GiNaC::numeric exactCoefficient(double x);

// Step 2 of Lemma 1: w = (I - Delta A)^-1 Delta B v symbolically, Delta's diagonal from
// blockValue(param) (the constant block is 1), v given; then L = dw/dv_k for the variables.
GiNaC::matrix deltaPartDerivative(const Lfr& nonlinear, const std::function<GiNaC::ex(int)>& blockValue,
                                  const GiNaC::matrix& v, const std::vector<GiNaC::symbol>& variables);

// Step 3 of Lemma 1: M_bar from the nonlinear LFT (its first `differentiated` columns are those of
// the variables) and the LFR of L.
Lfr linearizedLft(const Lfr& nonlinear, Index differentiated, const Lfr& L);

}  // namespace lfrc::realize
