// The numerical matrix method of [Belcastro et al., §2.1] (NASA Langley's `lft_model`): from the
// constant coefficient matrices of a polynomial matrix S(delta) = S_0 + sum_alpha S_alpha delta^alpha,
// S = S_0 + L (I - Delta P)^-1 Delta R with P block upper-triangular and each diagonal block P_ii
// nilpotent, built numerically, without a symbolic form:
//   step 1  coefficientMatrices   S_alpha read exactly, converted to double once (§2.2.1)
//   step 2  diagonal blocks       L_i, R_i, P_ii from the pure powers of delta_i (Theorem, Eqs. 14-20)
//   step 3  off-diagonal blocks   P_12, ..., P_(m-1)m from A X B = C (Eqs. 21-27), augmented by
//                                 nilpotent chains when a rank condition (27) fails (Lemma, Eqs. 28-29)
//   step 4  assembly and maxtest  (§2.1.3, §2.2.1)
// Laurent entries: delta^-1 is a variable of its own, substituted by the LFR of 1/delta at the end;
// rational matrices go through the smaller of a left and a right polynomial fraction
// [Hecker, Lemmas 2.6, 2.7] whose numerator and denominator are realized by this method.
#pragma once
#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "lfrc/cas/tolerances.hpp"
#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/reduce/pass.hpp"

namespace lfrc::realize {

// S(delta) as coefficient matrices. Variable v of the method is parameter `parameter[v]`, or its
// reciprocal when `reciprocal[v]`; exponent vectors are per variable.
struct CoefficientMatrices {
    Index rows = 0, cols = 0;
    std::vector<int> parameter;
    std::vector<bool> reciprocal;
    std::vector<int> degree;                     // eta_v: the largest power of variable v (10b)
    std::map<std::vector<int>, MatrixXd> terms;  // exponents -> S_alpha; S_0 under the zero vector
};

// Step 1, for a Laurent matrix: the variables in the order of `order` (parameter indices; a
// parameter's reciprocal right after it; parameters that do not occur are left out).
CoefficientMatrices coefficientMatrices(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                                        const std::vector<int>& order);

// The same coefficients with the variables in another parameter order.
CoefficientMatrices reorder(const CoefficientMatrices& S, const std::vector<int>& order);
// `given` completed by the other parameters in model order (InputError on a repeated one).
std::vector<int> completeOrder(const std::vector<int>& given, const std::vector<std::string>& parameterNames);

struct NasaOptions {
    std::vector<int> order;          // parameter order (indices); parameters not in it follow in model order
    std::vector<double> magnitudes;  // per parameter: its largest |value| (scaling); empty: 1
    double svdTolerance = cas::kSvdTolerance;
};

// What the construction found besides the LFR (the paper's maxtest and more).
struct NasaDiagnostics {
    double coefficientError = 0;  // maxtest: the largest error of an LFR coefficient, relative to max ||S_alpha||
    double nilpotencyError = 0;   // the largest ||P_ii^eta_i|| relative to ||P_ii||^eta_i
    long augmentedStates = 0;     // states added to meet the rank conditions (27)
    long failedConditions = 0;    // rank conditions (27) that failed before augmentation
    std::vector<std::string> closeRanks;  // rank decisions with sigma_r / sigma_(r+1) below 1e3
    void merge(const NasaDiagnostics& other);
    std::string summary() const;
};

// The LFR of a Laurent matrix: blocks in the model's parameters (reciprocals substituted), merged.
Lfr nasaLaurent(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters, const NasaOptions& options,
                NasaDiagnostics& diagnostics);

// Steps 2-4 on coefficients whose variables are already in the method's order (options.order unused).
Lfr nasaFromCoefficients(CoefficientMatrices S, const std::vector<std::string>& parameterNames,
                         const NasaOptions& options, NasaDiagnostics& diagnostics);

// Any rational matrix (through a polynomial fraction when it is not Laurent).
NumericalRealization nasaRealization(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                                     const NasaOptions& options);

// The method `nasa` of the registry: options.ordering is the parameter order.
NumericalRealization nasa(const GiNaC::matrix& m, const reduce::PassOptions& options);
// Its --tryhard: every order of the parameters (at most kMaxPermutedParameters of them are
// permuted), scored by the order after the paper's 1-D reduction (§2.2.3), ties to the lower order
// before it, then to the earlier permutation.
reduce::SearchSpace nasaSearch(const GiNaC::matrix& m, const reduce::PassOptions& options);

}  // namespace lfrc::realize
