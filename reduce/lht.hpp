// The Logic-Horner-Tree of [Marcos et al., §2.1 and Appendix A]: metrics (presence degree sigma,
// factor order fac, reduction order red, possible reduction order red_pos) steer affine
// factorizations M = L M_bar R and sum decompositions M_bar = M_A + M_B, nested as their (2):
// M = M_B1 + L_1 (... (M_Bn + L_n M_An R_n) ...) R_1, with no search over orderings.
// A negative power is a variable of its own (delta^-1 as delta-hat): variable 2p is delta_p, 2p+1
// its reciprocal (the layout of reduce/vs.hpp).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "lfrc/reduce/pass.hpp"

namespace lfrc::reduce {

struct TermMatrix;

// How the Information Manager breaks the ties the paper leaves open: the variables' precedence in
// SIGMA-ORDERING and the DECOMPOSITION-LIST, and case 7 when the previews and red_pos are equal.
// The default is the model's order and rows first; --tryhard searches them.
struct LhtTies {
    std::vector<unsigned> variableRank;  // per variable, lower first; empty: the variable's index
    bool previewColumnsFirst = false;
    // Case 7 previewed to the end (each direction's whole decomposition, the smaller kept) at this
    // many decisions along a path; beyond them the one-step preview of the paper.
    int fullPreviews = 0;
    unsigned rank(unsigned variable) const { return variableRank.empty() ? variable : variableRank.at(variable); }
};

// A term of the matrix: entry (row-major index) and its position in the entry's term list.
struct TermIndex {
    unsigned entry, term;
    bool operator==(const TermIndex& o) const { return entry == o.entry && term == o.term; }
};

// The metrics of one variable along one row or column [Marcos et al., §2.1, Metrics].
struct LineMetrics {
    unsigned variable;  // 2p: delta_p, 2p+1: delta_p^-1
    bool row;           // a row (else a column)
    unsigned index;
    long sigma = 0;        // presence degree of the variable in the line
    long fac = 0;          // factor order of the whole line (0 unless every term holds the variable)
    long red = 0;          // (k - 1) fac
    long facPossible = 0;  // the factor order of red_pos
    long redPossible = 0;  // max over f of (k - l - 1) f: l terms below f moved out first
    std::vector<TermIndex> factorizable, nonFactorizable;  // for redPossible
};

// Every variable that occurs, along every row and column (lines without the variable left out).
std::vector<LineMetrics> lineMetrics(const TermMatrix& m);
// The presence degree of a variable in the matrix, and of all variables (the LFR order as written).
long presenceDegree(const TermMatrix& m, unsigned variable);
long presenceDegree(const TermMatrix& m);

// SIGMA-ORDERING: the occurring variables by presence degree, highest first (ties: lower variable).
std::vector<unsigned> sigmaOrdering(const TermMatrix& m, const LhtTies& ties = {});

// AFFINE-DIRECTION: the seven cases; case 7 previews one step in each direction.
enum class Direction { None, Rows, Columns };
Direction affineDirection(const TermMatrix& m, unsigned variable, const LhtTies& ties = {});

// DECOMPOSITION-LIST: the lines with red_pos > 0, by red_pos, then sigma of the variable (highest
// first), then variable, rows before columns, index.
std::vector<LineMetrics> decompositionList(const TermMatrix& m, const LhtTies& ties = {});

// SUM-DECOMP with CONFLICT-ANALYSIS: which terms go to the primary matrix M_A (true) and which to
// the secondary M_B (false); terms no line claims go to M_B.
std::vector<std::vector<bool>> sumDecomposition(const TermMatrix& m, std::vector<LineMetrics> list,
                                                const LhtTies& ties = {});

// Decompositions made, by term matrix and ties: vs_lht's splits and chains meet the same factors,
// and the full previews of one decomposition the same sub-matrices, again and again
// (belcastro_generic's vs_lht made 19219 decompositions, 2276 of them distinct). A cache held for one
// decomposition or one search; it never changes a result. It holds at most kLhtMemoCells matrix
// cells (keys and forms), then adds no more: a form is dense, and RCAM S's vs_lht, all its
// sub-matrices in one memo, would hold 86 million cells.
constexpr std::size_t kLhtMemoCells = std::size_t{1} << 24;
class LhtMemo {
public:
    LhtMemo();
    ~LhtMemo();
    LhtMemo(const LhtMemo&) = delete;
    LhtMemo& operator=(const LhtMemo&) = delete;
    const Form* find(const TermMatrix& m, const LhtTies& ties) const;
    void add(const TermMatrix& m, const LhtTies& ties, const Form& form);

private:
    struct Table;
    std::unique_ptr<Table> table_;
};

// The whole decomposition of a Laurent term matrix; leaves are realized as written or, when
// smaller, in Horner form with the HORNER-ORDERING of the matrix (by red_pos along rows and columns).
// `memo`: whole matrices decomposed before (a search's); the sub-matrices are cached for this call.
Form lhtTerms(const TermMatrix& m, const std::vector<GiNaC::symbol>& parameters, const LhtTies& ties = {},
              LhtMemo* memo = nullptr);

// Method `lht`: rational matrices through the smaller of a left and a right polynomial fraction.
Rewritten lht(const GiNaC::matrix& m, const PassOptions& options);
// --tryhard: the ties searched, every precedence of the parameters (the first 8 permuted) times
// both case-7 defaults times the one-step and the full preview (up to kLhtFullPreviews decisions
// deep), scored by the order; the winner's precedence is reported as its parameter order.
constexpr int kLhtFullPreviews = 6;
SearchSpace lhtSearch(const GiNaC::matrix& m, const PassOptions& options);

// Method `lfrc metrics`: the metrics of a Laurent matrix (rational entries: InputError).
std::vector<LineMetrics> matrixMetrics(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);
std::string variableName(unsigned variable, const std::vector<GiNaC::symbol>& parameters);

}  // namespace lfrc::reduce
