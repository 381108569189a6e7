// What every symbolic pass of reduce/ is: a function from a matrix (and the options a user may
// give) to a rewritten form. A pass that can be searched (--tryhard) also describes its candidates
// as a SearchSpace; the driver (realize/driver) runs such searches in worker processes.
#pragma once
#include <ginac/ginac.h>
#include <chrono>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lfrc/cas/poles.hpp"
#include "lfrc/cas/tolerances.hpp"
#include "lfrc/reduce/form.hpp"

namespace lfrc::reduce {

using Ordering = std::vector<GiNaC::symbol>;

// --beam: how many decisions along a path of the ETD try several steps (the beam's cost grows like
// beam^kBeamDepth).
constexpr int kBeamDepth = 4;
// --exhaustive: the ETD's search stops trying every step after this many sub-matrices (a29 needs
// 284, the generic model 2137; an 8 x 8 matrix of random polynomials in 4 parameters 7763).
constexpr long kExhaustiveNodeLimit = 20000;

struct PassOptions {
    std::vector<GiNaC::symbol> parameters;  // the model's, in model order
    Ordering ordering;                      // --order: preferred ordering of the scalar passes
    std::vector<GiNaC::ex> coefficients;    // --coefficients: Morton's c_i(delta)
    std::string split;                      // --split: the variable split, e.g. "m,V/Xcg,Zcg"
    double svdTolerance = cas::kSvdTolerance;
    std::vector<double> magnitudes;                 // per parameter: the largest |value| in its box (numerical scaling)
    std::vector<std::pair<double, double>> ranges;  // per parameter: its box [min, max]
    // The box exactly, where the model's denominators were proven not to vanish in it; a pass that
    // divides by a polynomial of its own (confrac's remainders) checks that it does not vanish either.
    // Empty (--allow-poles): not checked.
    std::optional<cas::Box> box;
    // The model's lower bound of the order [Hecker, §3.6] where the caller can compute it (empty: none):
    // a search the pass runs itself may stop at a form of that order. Called only by a search that
    // needs it (one too large to score whole).
    std::function<long()> lowerBound;
    // When a search the pass runs itself (vs_etd's splits, best's starts) stops with the best so far:
    // the command's deadline, shared by every search under it.
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    long searchBudget = 0;    // --budget: of a search the pass runs itself beyond its own (best's deep starts)
    int beam = 1;             // --beam: the ETD's steps tried at each of its first decisions
    bool exhaustive = false;  // --exhaustive: the ETD tries every step, cut by a lower bound
    // best beside every other method's row (compare): without the starts those rows compute, each
    // method's own form and its search (as far as the budget takes it); the table takes the lowest.
    bool besideMethodRows = false;
};

// What the ETD's exhaustive search tried (--exhaustive).
struct ExhaustiveSummary {
    bool ran = false;
    long nodes = 0;        // sub-matrices whose steps were all tried
    long cut = 0;          // branches cut by the lower bound
    bool complete = true;  // false: the node limit was reached (the greedy step beyond it)
};

// What a pass chose, for the report.
struct EntryOrdering {
    unsigned row, col;
    Ordering ordering;  // empty: the entry as it was (not reached before an interruption)
    long order;         // of the chosen form
};
struct PassChoices {
    std::string split;  // variable splitting: the split used
    long splitsSearched = 0;
    unsigned long long splitsSkipped = 0;  // splits that differ only in variables that do not occur
    std::string splitSearch;               // a split search that did not enumerate: how it searched
    std::vector<EntryOrdering> orderings;  // scalar passes under --tryhard
    Ordering parameterOrder;               // a method that orders the parameters of the whole matrix (nasa)
    std::string stopped;                   // a search that stopped early: "time limit" or "budget" (the best so far)
    std::string start;                     // method best: the starting point that won, "vs_etd, split m,V/Xcg,Zcg"
    long startsSearched = 0;               // of how many
    ExhaustiveSummary exhaustive;          // --exhaustive: what the ETD's search tried
    bool reduceNodes = false;              // the form is to be realized with n-D reduction at every node (best)
};

struct Rewritten {
    Form form;
    PassChoices choices;
};

using MatrixPass = Rewritten (*)(const GiNaC::matrix& m, const PassOptions& options);

// The candidates of a try-hard search, in independent groups (the entries of a scalar pass, or one
// group of splits): per group the candidate of the lowest score wins, ties to the lower index, so
// the result does not depend on the order in which candidates are scored. A group's candidates are
// one run of indices, groups in order, the most promising candidate of a group first.
struct SearchSpace {
    long candidates = 0;
    std::size_t groups = 1;
    std::string what;  // what a candidate is, for progress lines: "orderings", "splits"
    std::function<std::size_t(long)> groupOf;
    std::function<long(long)> score;  // the written order of a candidate's form
    std::function<Rewritten(const struct Winners& winners)> assemble;
    // Scores that are orders of LFRs of the matrix (so none is below its lower bound), and that
    // bound when the driver knows it: a search with one group stops once a candidate reaches it
    // and every candidate before that one is scored (no later one could win, ties go to the lower).
    bool scoresAreOrders = true;
    long floor = -1;
    // Scores may carry a tie-break below the order: order = score / orderUnit. The tie-break is a
    // written order (of the candidate before its reduction), so the floor bounds it too.
    long orderUnit = 1;
    // A score whose order is at the floor: a one-group search may stop at the first such candidate
    // (a later one could only win a tie-break below the order).
    bool atFloor(long scored) const { return floor >= 0 && groups == 1 && scored >= 0 && scored / orderUnit <= floor; }
    // Candidates 0..mandatory-1 are scored whatever the deadline: a search cut short still has a
    // result, and where they hold the method's own choice (best's starts), one no worse than it.
    long mandatory = 1;
};
using SearchSpaceOf = SearchSpace (*)(const GiNaC::matrix& m, const PassOptions& options);

// The one catch policy of every search: a candidate whose pass throws (bad input for that
// candidate, a numerical failure, GiNaC's own exceptions) has failed and scores -1; an internal
// error is a bug and propagates.
long scoreOrFailed(const SearchSpace& space, long candidate, std::string* why = nullptr);

// The space cut to a budget counted in candidates: in each group its mandatory candidates and the
// next `perGroup` (a budget in candidates, unlike one in seconds, gives the same result every run).
// Its winners are assembled as the whole space's (candidate numbers mapped back); `perGroup` <= 0:
// the space itself.
SearchSpace budgeted(const SearchSpace& space, long perGroup);

// Winners of a search, group by group (kept by the in-process and the parallel search alike).
struct Winners {
    explicit Winners(std::size_t groups) : best(groups, -1), bestScore(groups, -1) {}
    std::vector<long> best;       // per group: the winning candidate, -1 when none was scored
    std::vector<long> bestScore;  // its score
    long firstFailed = -1;        // the failed candidate of the lowest index, and why it failed
    std::string firstFailure;
    void record(const SearchSpace& space, long candidate, long score, const std::string& why = "");
    // Why no candidate won, for the message of a search without a result (never empty).
    std::string failureReason() const {
        return firstFailure.empty() ? "none was scored before the search stopped" : firstFailure;
    }
};

// The whole search in this process, candidate after candidate, until the deadline, or (one group)
// until a candidate reaches the space's floor.
// `budget`: candidates per group (budgeted); 0: all.
Rewritten searchInProcess(const SearchSpace& space, std::chrono::steady_clock::time_point deadline, long budget = 0);

// A method's own search (its result without --tryhard: vs_etd's splits, best's starts) of at most
// kOwnSearchCandidates candidates is scored whole whatever the deadline: on such models the method's
// result does not depend on the budget, and a try-hard search cut short can fall back on it. A
// larger one (a split of 40 variables) stops at the deadline after its first candidate.
constexpr long kOwnSearchCandidates = 64;
Rewritten ownSearch(SearchSpace space, std::chrono::steady_clock::time_point deadline);

}  // namespace lfrc::reduce
