// The matrix decompositions of sections 3.4-3.5: Morton's method, tree decomposition, enhanced
// tree decomposition, variable splitting. They work on matrices of expanded Laurent polynomials held
// as exact term lists (TermMatrix), and emit forms.
#pragma once
#include <functional>
#include <string>

#include "cas/laurent.hpp"
#include "reduce/form.hpp"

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

// Throws lfrc::Error when an entry is not a Laurent polynomial.
TermMatrix termMatrix(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);
GiNaC::matrix expressions(const TermMatrix& m, const std::vector<GiNaC::symbol>& parameters);
// Entries (realized as written) or, without parameters, a constant matrix.
Form leafForm(const TermMatrix& m, const std::vector<GiNaC::symbol>& parameters);

// Rank decisions of the SVD factorizations: singular values below this times the largest are zero.
constexpr double kDefaultMortonTolerance = 1e-12;

// 3.4.1: G = G0 + sum_i c_i(delta) G_i with G_i = L_i R_i from the SVD, realized as L_i (c_i I) R_i.
// The c_i are the distinct Laurent monomials of the entries; a rational entry that is not Laurent
// counts as one coefficient function of its own (shared by the entries proportional to it).
Form mortonForm(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                double tolerance = kDefaultMortonTolerance);
// The same with the coefficient functions c_i given (Laurent polynomials): every entry must be a
// constant combination a_0 + sum a_i c_i of them, found exactly; otherwise lfrc::Error names the entry.
Form mortonForm(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters, const std::vector<GiNaC::ex>& functions,
                double tolerance = kDefaultMortonTolerance);

struct DecompositionOptions {
    bool morton = true;       // ETD: Morton's method wherever c(delta) * constant matrix appears
    bool reciprocals = true;  // ETD: delta^-1 as a variable of its own (Laurent matrices directly)
    double tolerance = kDefaultMortonTolerance;
    bool wholeExpressions = true;  // ETD: factorizations on whole expressions first (TD expands first)
};

// 3.4.2, Algorithm 2 (enhanced tree decomposition); with morton = reciprocals = false, Algorithm 1
// (tree decomposition, Laurent entries through a polynomial fraction). Rational matrices: the Laurent
// entries are decomposed directly, the others through the smaller of a left and a right polynomial
// fraction (Lemmas 2.6, 2.7) whose numerator and denominator are decomposed.
Form treeDecomposition(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                       const DecompositionOptions& options = {});
// A rational matrix through a decomposition of Laurent matrices: its Laurent entries directly
// (as polynomial fractions when polynomialOnly), the others through the smaller of a left and a right
// polynomial fraction (Lemmas 2.6, 2.7) whose [N D] or [N; D] is decomposed.
Form rationalDecomposition(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters, bool polynomialOnly,
                           const std::function<Form(const TermMatrix&)>& decomposeLaurent);

// The decomposition of a Laurent term matrix (the core the other passes call).
Form decomposeTerms(const TermMatrix& m, const std::vector<GiNaC::symbol>& parameters,
                    const DecompositionOptions& options);

// 3.5: variable splitting. A split assigns every variable (a parameter, and separately its
// reciprocal) to the left factor v or the right factor u: side[2p] for delta_p, side[2p+1] for
// delta_p^-1, false = v. G = V U (3.20, row-wise; or column-wise on G^T) with V holding the
// Laurent monomials of the v-variables, condensed (Algorithms 3, 4: rows of U equal up to a constant
// factor merged), both factors then decomposed by the ETD (vs_etd).
struct Split {
    std::vector<bool> side;
};
Split parseSplit(const std::string& text, const std::vector<GiNaC::symbol>& parameters);  // "m,V/Xcg,Zcg"
std::string describeSplit(const Split& split, const std::vector<GiNaC::symbol>& parameters);
// All splits up to mirror images; each parameter with its reciprocal unless `separateReciprocals`.
std::vector<Split> allSplits(std::size_t parameters, bool separateReciprocals);
Form variableSplitting(const TermMatrix& m, const Split& split, const std::vector<GiNaC::symbol>& parameters,
                       const DecompositionOptions& options = {});

}  // namespace lfrc::reduce
