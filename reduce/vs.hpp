// Variable-splitting factorization [Hecker, §3.5]: G = V U (scalar 3.14, vector 3.18, matrix
// 3.20) with the condensation of [Hecker, Algorithms 3] and 4, both factors then decomposed by the ETD.
#pragma once
#include <Eigen/Dense>
#include <chrono>
#include <functional>

#include "lfrc/reduce/pass.hpp"

namespace lfrc::reduce {

// A split assigns every variable (a parameter, and separately its reciprocal) to a factor:
// factor[2p] for delta_p, factor[2p+1] for delta_p^-1; 0 = v, 1 = u. A chain of more factors
// (G = F_0 F_1 ... F_k, each split off the rest in turn) splits factor 0 off, then factor 1 off
// what is left, ... (its F_0 row- or column-wise, whichever is smaller, at every step).
struct Split {
    std::vector<unsigned> factor;
    unsigned factors() const;  // 1 + the highest factor
};
// "m,V/Xcg,Zcg"; a chain: "Zcg/Xcg/m,V".
Split parseSplit(const std::string& text, const std::vector<GiNaC::symbol>& parameters);
std::string describeSplit(const Split& split, const std::vector<GiNaC::symbol>& parameters);
// All splits up to mirror images, split k made on demand; each parameter with its reciprocal
// unless `separateReciprocals`. Variables that do not occur (occurring[2p] for delta_p,
// occurring[2p+1] for its reciprocal; empty: all occur) stay on the v side: their side changes
// nothing. More than kMaxSplitVariables occurring variables are searched, never enumerated.
constexpr std::size_t kMaxSplitVariables = 62;
constexpr std::size_t kMaxChainParameters = 5;  // 510 chains of 5 parameters (150 of them in 3 factors)
class SplitSet {
public:
    // withMirrors: the mirror images too (for factor decompositions that a transpose changes, as the LHT's).
    // chains: after the two-factor splits, the chains of 3 or more factors of the occurring parameters
    // (each with its reciprocal) when at most kMaxChainParameters occur.
    SplitSet(std::size_t parameters, bool separateReciprocals, const std::vector<bool>& occurring = {},
             bool withMirrors = false, bool chains = false);
    unsigned long long size() const { return count_ + chains_.size(); }
    unsigned long long chainCount() const { return chains_.size(); }
    Split operator[](unsigned long long k) const;
    // The splits of all variables, occurring or not (what the search would cost without the pruning).
    unsigned long long unprunedSize() const { return unpruned_; }
    // The groups of variables a split moves together (a parameter with its reciprocal, or each alone),
    // occurring ones only; a split of them by sides (sides[g]: group g's factor, 0 or 1).
    const std::vector<std::vector<std::size_t>>& groups() const { return free_; }
    Split ofSides(const std::vector<bool>& sides) const;
    // More two-factor splits than kEnumeratedSplits: they are not enumerated but searched (guidedSplit).
    bool enumerated() const { return count_ <= kEnumeratedSplits; }
    static constexpr unsigned long long kEnumeratedSplits = 128;  // 8 groups

private:
    std::size_t parameters_;
    void addChains(const std::function<bool(std::size_t)>& occurs);
    std::vector<std::vector<std::size_t>> free_;  // per mask bit: the variables it moves together
    unsigned long long count_, unpruned_;         // two-factor splits
    std::vector<std::vector<unsigned>> chains_;   // Split::factor of each chain
};
// Which variables occur in a matrix (the layout of SplitSet's `occurring`): delta_p in any entry,
// delta_p^-1 in a Laurent entry with a negative power of delta_p (a rational entry goes through a
// polynomial fraction, whose numerator and denominator hold positive powers only).
std::vector<bool> occurringVariables(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);
std::vector<Split> allSplits(std::size_t parameters, bool separateReciprocals);  // small sets (tests)

// How the two factors are decomposed: the ETD [Hecker, §3.5] or the Logic-Horner-Tree (the
// pre-processing of [Marcos et al., §2.1, footnote 3]).
enum class FactorMethod { Etd, Lht };

class LhtMemo;

// How much two groups of a SplitSet meet: W(g, h) = the number of terms (of a Laurent entry, or of
// a rational entry's numerator and denominator) holding a variable of each. A split pays where it
// separates variables that meet in terms (G = (a + b)(c + d) factors at a,b/c,d, which cuts all four
// of its products): the maximum cut of this graph is the guided search's first split.
Eigen::MatrixXd coOccurrence(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters, const SplitSet& set);
// An approximately maximum cut of W: the signs of the Laplacian's eigenvector of the largest
// eigenvalue, then single moves while one raises the cut. Group 0 stays on side 0.
std::vector<bool> maximumCut(const Eigen::MatrixXd& weights);

// A split search of many groups, polynomial in their number [issue 45]: the first split (every
// group on side 0), the maximum cut of the co-occurrence, then passes of single moves (one group to
// the other side, kept when the score falls) from the better until a pass moves nothing, the
// floor is reached or the deadline passes. Scores are written orders (lower is better); -1 failed.
struct GuidedSplit {
    std::vector<bool> sides;  // the best split found
    long score = -1;
    long scored = 0;       // distinct splits scored
    bool cut = false;      // stopped by the deadline or Ctrl-C before the passes ended
    bool atFloor = false;  // stopped at the floor
};
GuidedSplit guidedSplit(const SplitSet& set, const Eigen::MatrixXd& weights,
                        const std::function<long(const std::vector<bool>&)>& score, long floor,
                        std::chrono::steady_clock::time_point deadline);

// G = V U for one split, row- or column-wise (the smaller), each factor by `factors`; the LHT's
// decompositions cached in `memo` when given (a search's splits share it).
Form variableSplitting(const GiNaC::matrix& m, const Split& split, const std::vector<GiNaC::symbol>& parameters,
                       double tolerance = cas::kSvdTolerance, FactorMethod factors = FactorMethod::Etd, int beam = 1,
                       LhtMemo* memo = nullptr);

// Method `vs_etd`: the split of options.split, or the best split of the parameters (each with its
// reciprocal), searched in this process.
Rewritten vsEtd(const GiNaC::matrix& m, const PassOptions& options);
// --tryhard: every split of every variable and every reciprocal separately.
SearchSpace vsEtdSearch(const GiNaC::matrix& m, const PassOptions& options);

// Method `vs_lht`: the same splits, both factors by the Logic-Horner-Tree.
Rewritten vsLht(const GiNaC::matrix& m, const PassOptions& options);
SearchSpace vsLhtSearch(const GiNaC::matrix& m, const PassOptions& options);

// Method `vs_elementwise`: each entry split on its own (its best split of the parameters), the
// entries concatenated [Hecker, §4.2]; --tryhard: every split and chain of each entry's variables.
Rewritten vsElementwise(const GiNaC::matrix& m, const PassOptions& options);
SearchSpace vsElementwiseSearch(const GiNaC::matrix& m, const PassOptions& options);

}  // namespace lfrc::reduce
