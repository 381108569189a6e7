// Tree decomposition [Hecker, §3.4.2, Algorithm 1] and the enhanced tree decomposition
// [Hecker, §3.4.2, Algorithm 2].
#pragma once
#include "lfrc/reduce/pass.hpp"

namespace lfrc::reduce {

// Rational matrices: the Laurent entries are decomposed directly, the others through the smaller of
// a left and a right polynomial fraction [Hecker, Lemmas 2.6, 2.7] whose numerator and denominator
// are decomposed.
// `beam`: DecompositionOptions::beam (reduce/internal/terms.hpp), --beam.
Form enhancedTreeDecomposition(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                               double tolerance = cas::kSvdTolerance, int beam = 1);
// [Hecker, Algorithm 1]: no Morton steps, reciprocals through polynomial fractions, products expanded first.
Form treeDecomposition(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                       double tolerance = cas::kSvdTolerance);

// The same split of a rational matrix with the Laurent matrices left whole (Entries leaves of
// expanded Laurent polynomials), for a method that realizes them its own way: the numerical method of
// [Belcastro et al., §2.1] works on coefficient matrices, not on forms.
Form laurentFractions(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);

// Method `etd`: greedy, with PassOptions::beam, or with PassOptions::exhaustive every step at every node
// (DecompositionOptions::exhaustive; PassChoices::exhaustive says what was searched).
Rewritten etd(const GiNaC::matrix& m, const PassOptions& options);
Rewritten td(const GiNaC::matrix& m, const PassOptions& options);  // method `td`

}  // namespace lfrc::reduce
