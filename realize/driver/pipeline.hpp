// The three-step procedure for one model [Hecker, §1]: rewrite (reduce/, or a numerical method),
// realize, normalize last, minimize numerically, verify.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/cas/tolerances.hpp"
#include "lfrc/realize/check/proof.hpp"
#include "lfrc/realize/check/reference.hpp"
#include "lfrc/realize/check/verify.hpp"
#include "lfrc/realize/driver/methods.hpp"
#include "lfrc/realize/driver/search.hpp"
#include "lfrc/realize/lfr/descriptor.hpp"
#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/realize/lfr/realize_form.hpp"
#include "lfrc/reduce/pass.hpp"

namespace lfrc::realize {

constexpr int kMaxBeam = 8;  // the beam's cost grows like beam^kBeamDepth

// The numerical minimization (minimize): none, nd, 1d, nasa1d, approx:TOL or approx (tolerance 0:
// the lowest order within max-error).
struct Minimization {
    enum class Kind { None, Nd, OneD, OneSweep, Approximate };
    Kind kind = Kind::None;
    double tolerance = 0;  // Approximate
    Minimization() = default;
    Minimization(Kind kind_, double tolerance_ = 0) : kind(kind_), tolerance(tolerance_) {}
    // From the words a user gives ("nd", "approx:1e-3"), parsed here once; OptionError otherwise.
    Minimization(const char* words);
    Minimization(const std::string& words) : Minimization(words.c_str()) {}
    std::string words() const;  // the words again ("approx:0.001")
    bool operator==(const Minimization& other) const { return kind == other.kind && tolerance == other.tolerance; }
    bool operator!=(const Minimization& other) const { return !(*this == other); }
};

// What compare does beside realizing each method's row (lfrc compare's own options).
struct CompareChoices {
    bool quick = false;               // no try-hard searches
    bool deep = false;                // the whole searches (search.budget ignored)
    bool linearize = false;           // a nonlinear model's Jacobian, every method by both routes
    std::string objective = "order";  // how the best row is chosen (parseObjective)
};

// The one options object of realizing and comparing; its fields are the entries of the options
// table (realize/driver/options.hpp), which says which command takes each.
struct RealizeOptions {
    std::string method = kDefaultMethod;  // a name of methods() (empty: kDefaultMethod too)
    bool normalize = false;               // [Hecker, Lemma 2.8] as the last step
    bool normalizeFirst = false;          // substitute normalized parameters symbolically, then realize
    VerifyOptions verify;                 // --samples, --seed, --tolerance of the accuracy check
    // --max-error: the error an approximation (--minimize approx:TOL) may have; 0: 100 TOL, at most 0.5.
    // With --minimize approx (no TOL) the budget of the search for the lowest order within it.
    double approximationBudget = 0;
    bool allowPoles = false;  // --allow-poles: realize a model whose denominators vanish in the box
    long maxOrder = kDefaultMaxOrder;
    std::vector<std::string> ordering;           // --order: parameter ordering of the scalar passes
    Minimization minimize;                       // --minimize (--reduce), after --normalize when given
    double rankTolerance = cas::kRankTolerance;  // rank decisions of the exact minimization
    DescriptorProcedure descriptor = DescriptorProcedure::Invertible;  // --descriptor [Hecker, §2.4]
    std::vector<std::string> coefficients;     // --coefficients: Morton's c_i(delta), as expressions
    double svdTolerance = cas::kSvdTolerance;  // --svd-tol: rank of the SVD factorizations
    std::string split;                         // --split: vs_etd's split, e.g. "m,V/Xcg,Zcg"
    int beam = 1;                              // --beam: the ETD's steps tried per decision (1..kMaxBeam)
    bool exhaustive = false;                   // --exhaustive: the ETD tries every step, cut by a lower bound
    bool reduceNodes = false;                  // --reduce-nodes: n-D reduction at every node of the form
    bool tryHard = false;                      // --tryhard: the method's search space, in workers
    // --exact: M in rationals (the form realized, normalized and minimized exactly, ranks decided
    // exactly) and proved equal to the model (realize/check/proof.hpp); the double LFR is its rounding.
    bool exact = false;
    SearchOptions search;
    // The model's lower bound when the caller has it (compare): a one-group order search stops there;
    // otherwise such a search computes it.
    std::optional<long> knownLowerBound;
    // best in compare: leaves out the starts the other rows compute (reduce::PassOptions::besideMethodRows).
    bool besideMethodRows = false;
    CompareChoices compare;  // compare alone
};

// One substitution of [Marcos et al., Lemma 2]: the parameter, how often it occurred (its block
// size before), and the LFR of its definition that replaced each occurrence.
struct Substitution {
    int parameter;
    Index occurrences;
    Lfr by;
};

// --reduce-nodes: what the reduction at the nodes of the form did.
struct NodeReductionSummary {
    bool ran = false;
    long nodes = 0;    // nodes with parameters, each reduced
    long reduced = 0;  // of them, those whose order went down
    long removed = 0;  // the order removed in all
};

struct RealizeResult {
    std::string method;
    std::optional<reduce::Form> form;     // the rewritten form (symbolic methods)
    reduce::PassChoices choices;          // what the pass chose: split, orderings
    std::optional<SearchSummary> search;  // with --tryhard
    Lfr lfr;
    std::optional<ExactLfr> exact;            // --exact: the LFR in rationals (lfr is its rounding)
    std::optional<Proof> proof;               // --exact: Fu(exact) = the model, proved or why not
    Lfr unminimized;                          // the realization before --minimize (the same as lfr without it)
    std::optional<Lfr> beforeSubstitution;    // with substitutions: the LFR in the substituted parameters
    std::vector<Substitution> substitutions;  // in the order of the model
    NodeReductionSummary nodeReduction;       // --reduce-nodes
    bool normalized = false;
    Verification check;             // of lfr: a result whose check did not pass has failed
    Verification unminimizedCheck;  // of unminimized
    std::string minimizationNote;   // when the minimization lost accuracy and was undone
    std::string approximationNote;  // --minimize approx: which approximation was chosen, and why
    std::string methodNote;         // a numerical method's account of its numerics
    std::string wellPosedness;      // how the box was found free of poles (empty with --allow-poles)
    double seconds = 0;             // rewriting, realization, normalization, minimization (not the verification)
};

RealizeResult realizeModel(const cas::Model& model, const RealizeOptions& options);

// --reduce-nodes: the form realized with the exact n-D reduction (the pass's magnitude scale, kept
// where it agrees with the node in the pass's box) at every node.
Lfr realizeReducingNodes(const reduce::Form& form, const reduce::PassOptions& pass, long maxOrder,
                         NodeReductionSummary& summary);

// The options' own checks (InputError naming the option), as realizeModel makes them.
void checkRealizeOptions(const RealizeOptions& options);
// Step 3 on an LFR of the model built elsewhere (result.lfr): normalization as the last step,
// the accuracy check, --minimize and its check. `secondsSoFar` is added to result.seconds.
void finishRealization(const cas::Model& model, const RealizeOptions& options, RealizeResult& result,
                       double secondsSoFar);

// The steps of realizeModel a caller may want alone: the matrix a method sees (the descriptor
// matrix of a system, normalized first when asked) and the options of its pass.
GiNaC::matrix methodMatrix(const cas::Model& model, const RealizeOptions& options);
reduce::PassOptions passOptions(const cas::Model& model, const RealizeOptions& options);

// The numerical minimization of --minimize on an LFR of the model.
Lfr minimizeLfr(const Lfr& lfr, const Minimization& how, double rankTolerance, const cas::Model& model,
                bool normalized);

}  // namespace lfrc::realize
