// [Hecker, §2.4]: LFRs of parametric descriptor systems E x' = A x + B u, y = C x + D u, i.e.
// G(s, delta) = D + C (sE - A)^-1 B = Fu(M, diag(I_n/s, 1, delta_1 I, ...)).
#pragma once
#include <ginac/ginac.h>

#include <string>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/lfr/lfr.hpp"

namespace lfrc::realize {

enum class DescriptorProcedure {
    General,     // 2.4.1, any E(delta)
    Invertible,  // 2.4.2, E(delta) invertible: the passes see [N D] of the whole system
};
DescriptorProcedure descriptorProcedure(const std::string& name);  // "general" | "invertible"

// The parametric matrix the symbolic passes rewrite:
//  general:    P = [0 I 0; A I-E B; C 0 D]: with x = (1/s) v and v in the constant block,
//              z_c = (I - E) v + A x + B u and w_c = z_c give E v = A x + B u;
//  invertible: [N D] with N = [A B; C D], D = diag(E, I) (then [Hecker, Corollary 2.3] gives D^-1 N).
GiNaC::matrix descriptorMatrix(const cas::DescriptorSystem& system, DescriptorProcedure procedure);

// The LFR of G(s, delta) from the LFR of the matrix above (realized, for invertible after the left
// fraction): its first n rows and columns are closed through the integrator ([Hecker, Lemma 2.1] (vi)), and for
// the general procedure the next n through the constant block. For doubles and rationals (--exact).
template <class S>
BasicLfr<S> closeDescriptorLoops(const BasicLfr<S>& matrixLfr, Index states, DescriptorProcedure procedure);

// G(s, delta) = D + C (sE - A)^-1 B as a matrix of rational functions of inverseS = 1/s and the
// parameters: D + C w (E - A w)^-1 B, which the proof of an exact descriptor LFR checks against.
GiNaC::matrix transferMatrix(const cas::DescriptorSystem& system, const GiNaC::symbol& inverseS);

}  // namespace lfrc::realize
