// Method `best`: multi-start n-D reduction. The order after n-D reduction depends on the realization
// it starts from (belcastro_generic: 87 from `none`, 71 from the ETD, 42 from VS+ETD), and a form
// that is written larger can end smaller [Hecker, §5.1, Table 5.8], so candidates are judged by
// the order their realization has after n-D reduction, not by their written order.
// Without --tryhard the candidates are every other symbolic method's form; with --tryhard (the deep
// search) also every candidate of their one-group search spaces (variable splits and chains of
// vs_etd and vs_lht, the Logic-Horner-Tree's tie-breaks) and the try-hard winner of the per-entry
// ordering searches (horner, parfrac, confrac), and the methods that take --beam with the beams
// 2..kDeepBeam and those that take --exhaustive with it (the ETD's own choices), and every method's forms of the rows
// and of the columns stacked. The search stops at the lower bound.
#pragma once
#include <functional>

#include "lfrc/reduce/pass.hpp"

namespace lfrc::realize {

// One candidate of the multi-start search: which method, and which of its choices.
constexpr int kDeepBeam = 4;

struct StartingPoint {
    std::string method;
    long choice = -1;      // the candidate of the method's one-group search space; -1: its own form
    bool tryHard = false;  // choice -1 of a method with a per-entry search: the search's winner
    int beam = 0;          // a method that takes --beam: this beam (0: the options')
    // The method's form of each row (or column) block on its own, stacked: what the n-D reduction of
    // the whole removes then is what the blocks share.
    enum class Blocks { Whole, Rows, Columns } blocks = Blocks::Whole;
    bool exhaustive = false;  // a method that takes --exhaustive: with it
    bool reduceNodes =
        false;  // realized with n-D reduction at every node (--reduce-nodes): blocks reduced, then stacked
};

// The starting points, in the order they are scored (ties go to the earlier).
std::vector<StartingPoint> startingPoints(const GiNaC::matrix& m, const reduce::PassOptions& options, bool deep);

// The form of a starting point (as its method or its search space gives it), with what was chosen.
reduce::Rewritten startingForm(const GiNaC::matrix& m, const reduce::PassOptions& options, const StartingPoint& start);

// The score of a form: the order of its realization after exact n-D reduction (parameters scaled by
// their magnitudes, as the pipeline's minimization of an unnormalized LFR), when the reduced LFR
// agrees with the realization at kAgreementSamples points of the box (minimizeNdChecked); else the
// order before it.
// With reduceNodes the realization reduces every node as it is built (realizeReducingNodes).
// `floor`: a lower bound of the order of every LFR of what the form realizes; a form written at it
// is its own reduced order and is not realized (at order 1500 a reduction takes seconds).
long reducedOrder(const reduce::Form& form, const reduce::PassOptions& options, bool reduceNodes = false,
                  long floor = 0);

// A one-group search space whose candidates are scored as best scores its starts: by reducedOrder
// of the form `finish` makes of each candidate's (ties to the smaller written order), so that the
// search stops when the reduced order reaches the lower bound. For a command that minimizes by n-D
// reduction: the search then optimizes the order the command gives.
reduce::SearchSpace scoredByReducedOrder(reduce::SearchSpace space, const reduce::PassOptions& options,
                                         std::function<reduce::Form(reduce::Form)> finish, long floor);

// The method's pass (every other method's form, in this process) and its --tryhard search space.
reduce::Rewritten best(const GiNaC::matrix& m, const reduce::PassOptions& options);
reduce::SearchSpace bestSearch(const GiNaC::matrix& m, const reduce::PassOptions& options);

}  // namespace lfrc::realize
