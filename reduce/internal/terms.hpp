// Internal to reduce/: matrices of expanded Laurent polynomials held as exact term lists, the
// representation the matrix decompositions (Morton, TD, ETD, VS) work on.
#pragma once
#include <functional>
#include <string>

#include "lfrc/cas/laurent.hpp"
#include "lfrc/cas/tolerances.hpp"
#include "lfrc/reduce/form.hpp"
#include "lfrc/reduce/pass.hpp"
#include "lfrc/reduce/vs.hpp"

namespace lfrc::reduce {

using Terms = std::vector<cas::LaurentTerm>;

struct TermMatrix {
    unsigned rows = 0, cols = 0;
    std::vector<Terms> entries;  // row-major
    TermMatrix() = default;
    TermMatrix(unsigned r, unsigned c) : rows(r), cols(c), entries(r * c) {}
    Terms& at(unsigned i, unsigned j) { return entries[i * cols + j]; }
    const Terms& at(unsigned i, unsigned j) const { return entries[i * cols + j]; }
    bool isZero() const;
};

// The entries must be Laurent polynomials (an invariant of the callers).
TermMatrix termMatrix(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);
GiNaC::matrix expressions(const TermMatrix& m, const std::vector<GiNaC::symbol>& parameters);
// Entries (realized as written) or, without parameters, a constant matrix.
Form leafForm(const TermMatrix& m, const std::vector<GiNaC::symbol>& parameters);

struct DecompositionOptions {
    bool morton = true;       // ETD: Morton's method wherever c(delta) * constant matrix appears
    bool reciprocals = true;  // ETD: delta^-1 as a variable of its own (Laurent matrices directly)
    double tolerance = cas::kSvdTolerance;
    bool wholeExpressions = true;  // ETD: factorizations on whole expressions first (TD expands first)
    // --beam K: at each of the first kBeamDepth decisions along a path, the K steps (affine
    // factorizations and weighted sums) of the largest savings are each decomposed to the end and the
    // smallest result kept; 1: the greedy step of Algorithm 2.
    int beam = 1;
    // --exhaustive: every step at every node, the best written order kept (a branch is cut when its
    // order so far plus a lower bound of what is left cannot beat the best found); after `nodeLimit`
    // sub-matrices searched, the greedy step. What it searched goes to `statistics` when given.
    bool exhaustive = false;
    long nodeLimit = kExhaustiveNodeLimit;
    ExhaustiveSummary* statistics = nullptr;
};

// TD (morton = reciprocals = wholeExpressions = false) or ETD of a rational matrix.
Form decomposeMatrix(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                     const DecompositionOptions& options);

// The decomposition of a Laurent term matrix [Hecker, Algorithms 1 and 2] (the core the other passes call).
Form decomposeTerms(const TermMatrix& m, const std::vector<GiNaC::symbol>& parameters,
                    const DecompositionOptions& options);

// A rational matrix through a decomposition of Laurent matrices: its Laurent entries directly
// (as polynomial fractions when polynomialOnly), the others through the smaller of a left and a right
// polynomial fraction [Hecker, Lemmas 2.6, 2.7] whose [N D] or [N; D] is decomposed.
Form rationalDecomposition(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters, bool polynomialOnly,
                           const std::function<Form(const TermMatrix&)>& decomposeLaurent);

// Variable splitting of a Laurent term matrix for one split, row- or column-wise (the smaller),
// each factor by `decompose` (or the ETD with `options`).
using FactorDecomposition = std::function<Form(const TermMatrix&)>;
Form splitTerms(const TermMatrix& m, const Split& split, const std::vector<GiNaC::symbol>& parameters,
                const FactorDecomposition& decompose);
Form splitTerms(const TermMatrix& m, const Split& split, const std::vector<GiNaC::symbol>& parameters,
                const DecompositionOptions& options);

}  // namespace lfrc::reduce
