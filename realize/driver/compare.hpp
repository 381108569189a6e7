// `lfrc compare`: every method on one model, side by side [Hecker, Table 5.8]: order and blocks,
// minimized order and blocks, error, time; the best row marked; the lower bound underneath.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "lfrc/cas/nonlinear.hpp"
#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/driver/linearize.hpp"
#include "lfrc/realize/driver/pipeline.hpp"

namespace lfrc::realize {

struct ComparisonRow {
    std::string method;
    bool tryHard = false;
    std::optional<LinearizationRoute> route;  // compare --linearize: the route of this row
    std::optional<RealizeResult> result;      // empty when the method threw
    std::string failure;  // why the method threw; options as {name} (OptionError::spelled writes them)
    // A row counts (ranked, starred, compared with the bound) only when its LFR passed the check.
    bool verified() const { return result && result->check.passed; }
    // "horner (try-hard)", "lht / lft": the method, the route, and tryHardMark when it searched.
    std::string label(const std::string& tryHardMark = " (try-hard)") const;
};

struct Comparison {
    std::vector<ComparisonRow> rows;
    int best = -1;  // the best verified row (by the objective of the minimized LFR, then of the unminimized); -1: none
    std::optional<OrderBound> bound;  // matrix models
    std::string boundNote;
    std::string wellPosedness;  // checked once for all rows
    bool interrupted = false;   // Ctrl-C: the rows not started were not run
    std::string objective = "order";
    // --linearize: the rows realize this Jacobian model (their blocks are its parameters).
    std::optional<cas::Linearization> linearization;
    const cas::Model& compared(const cas::Model& model) const { return linearization ? linearization->model : model; }
};

// How rows are ranked (--objective): the total order, the largest block (the balance [Marcos et
// al., §2.1] values when a parameter may later be fixed), or a weighted order sum w_p r_p.
struct Objective {
    enum class Kind { Order, MaxBlock, Weighted } kind = Kind::Order;
    std::vector<double> weights;  // Weighted: per parameter (1 where not given)
    double score(const Lfr& lfr) const;
};
// "order", "max-block" or "weights:V=2,gamma=1" (InputError otherwise).
Objective parseObjective(const std::string& text, const cas::Model& model);

// compare's default --budget: each try-hard search of a row scores its first kCompareBudget candidates
// per group (the deep search of best: its plain starts and as many more), so the table stays quick;
// --deep runs them whole.
constexpr long kCompareBudget = 16;

// compare's defaults (its table of options starts from them): every row minimized n-D
// (minimize nd), each search within kCompareBudget candidates per group.
RealizeOptions compareDefaults();

// The table's compare options of `options` (kForCompare); the row's method, normalization and
// searches are compare's own.
Comparison compareMethods(const cas::Model& model, const RealizeOptions& options);

// How compare realizes one method's row (normalized, minimized, try-hard where the method has it
// unless quick).
RealizeOptions rowOptions(const Method& method, const RealizeOptions& options);

}  // namespace lfrc::realize
