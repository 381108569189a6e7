#include "lfrc/realize/driver/best.hpp"

#include <algorithm>
#include <memory>
#include <optional>

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/driver/methods.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/realize_form.hpp"
#include "lfrc/reduce/scalar.hpp"

namespace lfrc::realize {

namespace {
bool isBest(const Method& method) { return method.multiStart; }

// What a starting point chose, for the report: "vs_etd, split Xcg,Zcg/m,V".
std::string describeStart(const StartingPoint& start, const reduce::PassChoices& choices) {
    std::string out = start.method + (start.tryHard ? " (try-hard)" : "") +
                      (start.beam > 0 ? ", beam " + std::to_string(start.beam) : "") +
                      (start.exhaustive ? ", exhaustive" : "") +
                      (start.blocks == StartingPoint::Blocks::Rows      ? ", row by row"
                       : start.blocks == StartingPoint::Blocks::Columns ? ", column by column"
                                                                        : "") +
                      (start.reduceNodes ? ", n-D at every node" : "");
    if (!choices.split.empty()) out += ", split " + choices.split;
    else if (start.choice >= 0 && !choices.parameterOrder.empty()) {
        out += ", tie-break " + std::to_string(start.choice) + " (parameter order ";
        for (std::size_t k = 0; k < choices.parameterOrder.size(); ++k)
            out += (k ? "," : "") + choices.parameterOrder[k].get_name();
        out += ")";
    }
    return out;
}
}  // namespace

std::vector<StartingPoint> startingPoints(const GiNaC::matrix& m, const reduce::PassOptions& options, bool deep) {
    std::vector<StartingPoint> points;
    for (const auto& method : methods())
        if (method.rewrite && !isBest(method) && !options.besideMethodRows) points.push_back({method.name});
    if (!deep) return points;
    // The deep search's sources, each a list of starts; taken in turns (the first of each list, then
    // the second, ...), so that a search cut by a budget has tried every kind of start.
    std::vector<std::vector<StartingPoint>> sources;
    for (const auto& method : methods()) {
        if (!method.rewrite || !method.search || isBest(method)) continue;
        const reduce::SearchSpace space = method.search(m, options);
        sources.emplace_back();
        if (space.groups != 1) {
            if (!options.besideMethodRows) sources.back().push_back({method.name, -1, true});
            continue;
        }
        // Beside the method's row: the candidates its search leaves unscored under the budget.
        const long scoredByRow =
            options.besideMethodRows ? reduce::budgeted(space, options.searchBudget).candidates : 0;
        for (long k = scoredByRow; k < space.candidates; ++k) sources.back().push_back({method.name, k});
    }
    // The ETD's choices: its beams, on the methods whose search is not already over their splits.
    for (const auto& method : methods()) {
        if (method.rewrite && method.accepts(kTakesBeam) && !method.search) {
            sources.emplace_back();
            for (int beam = 2; beam <= kDeepBeam; ++beam) sources.back().push_back({method.name, -1, false, beam});
        }
        if (method.rewrite && method.accepts(kTakesExhaustive))
            sources.push_back({{method.name, -1, false, 0, StartingPoint::Blocks::Whole, true}});
    }
    // Row and column blocks, each by the method's own pass.
    for (auto blocks : {StartingPoint::Blocks::Rows, StartingPoint::Blocks::Columns}) {
        if ((blocks == StartingPoint::Blocks::Rows ? m.rows() : m.cols()) < 2) continue;
        for (const auto& method : methods())
            if (method.rewrite && !method.entrywise && !isBest(method)) {
                sources.emplace_back();
                // --exact (rank tolerance 0) realizes forms in rationals, without the numerical
                // reduction at every node: its starts would be scored by an order it cannot give.
                for (bool reduceNodes : {false, true})
                    if (!reduceNodes || options.svdTolerance > 0)
                        sources.back().push_back({method.name, -1, false, 0, blocks, false, reduceNodes});
            }
    }
    std::size_t longest = 0;
    for (const auto& source : sources) longest = std::max(longest, source.size());
    for (std::size_t turn = 0; turn < longest; ++turn)
        for (const auto& source : sources)
            if (turn < source.size()) points.push_back(source[turn]);
    return points;
}

reduce::Rewritten startingForm(const GiNaC::matrix& m, const reduce::PassOptions& options, const StartingPoint& start) {
    const Method& method = findMethod(start.method);
    reduce::PassOptions own = options;
    if (start.beam > 0) own.beam = start.beam;
    if (start.exhaustive) {
        own.beam = 1;
        own.exhaustive = true;
    }
    reduce::Rewritten out;
    if (start.choice >= 0) {
        reduce::Winners chosen(1);
        chosen.best[0] = start.choice;
        out = method.search(m, own).assemble(chosen);
    } else if (start.tryHard) {
        out = reduce::searchInProcess(method.search(m, own), own.deadline, own.searchBudget);
    } else if (start.blocks != StartingPoint::Blocks::Whole) {
        const bool rows = start.blocks == StartingPoint::Blocks::Rows;
        std::vector<reduce::Form> parts;
        for (unsigned k = 0; k < (rows ? m.rows() : m.cols()); ++k) {
            GiNaC::matrix block(rows ? 1 : m.rows(), rows ? m.cols() : 1);
            for (unsigned l = 0; l < (rows ? m.cols() : m.rows()); ++l)
                (rows ? block(0, l) : block(l, 0)) = rows ? m(k, l) : m(l, k);
            parts.push_back(method.rewrite(block, own).form);
        }
        out.form =
            reduce::Form::combine(rows ? reduce::Form::Kind::Rows : reduce::Form::Kind::Columns, std::move(parts));
    } else {
        out = method.rewrite(m, own);
    }
    out.choices.start = describeStart(start, out.choices);
    out.choices.reduceNodes = start.reduceNodes;
    // The split searches' own counts describe their search, not this one.
    out.choices.split.clear();
    out.choices.splitsSearched = 0;
    out.choices.splitsSkipped = 0;
    out.choices.parameterOrder.clear();
    return out;
}

long reducedOrder(const reduce::Form& form, const reduce::PassOptions& options, bool reduceNodes, long floor) {
    const long written = reduce::totalWrittenOrder(form, options.parameters);
    if (written <= floor) return written;
    NodeReductionSummary unused;
    const Lfr lfr = reduceNodes ? realizeReducingNodes(form, options, kDefaultMaxOrder, unused)
                                : realizeForm(form, options.parameters);
    return minimizeNdChecked(lfr, options.ranges, [&](int p) { return options.magnitudes.at(p); }).order();
}

namespace {
constexpr long kWrittenOrderTieBreak = 1L << 24;

// The reduced order, then the written order below it.
long reducedScore(const reduce::Form& form, const reduce::PassOptions& options, bool reduceNodes, long floor) {
    const long written = std::min(reduce::totalWrittenOrder(form, options.parameters), kWrittenOrderTieBreak - 1);
    return reducedOrder(form, options, reduceNodes, floor) * kWrittenOrderTieBreak + written;
}

// The starts' forms, each computed once (best without --tryhard: a handful, held by both phases).
struct StartForms {
    GiNaC::matrix m;
    reduce::PassOptions options;
    std::vector<StartingPoint> points;
    bool cached;
    std::vector<std::optional<reduce::Rewritten>> forms;
    reduce::Rewritten form(long k) {
        if (!cached) return startingForm(m, options, points[k]);
        if (!forms[k]) forms[k] = startingForm(m, options, points[k]);
        return *forms[k];
    }
};

reduce::SearchSpace startSpace(const std::shared_ptr<StartForms>& starts, bool deep) {
    reduce::SearchSpace space;
    space.candidates = static_cast<long>(starts->points.size());
    space.what = "starting points";
    space.groupOf = [](long) { return std::size_t{0}; };
    // Equal orders after the reduction go to the smaller realization before it.
    space.orderUnit = kWrittenOrderTieBreak;
    // The starts stop at the matrix's floor; a try-hard search's driver puts the lower bound instead.
    space.floor = reduce::matrixOrderFloor(starts->m, starts->options.parameters);
    space.score = [starts, floor = space.floor](long k) {
        return reducedScore(starts->form(k).form, starts->options, starts->points[k].reduceNodes, floor);
    };
    // The starts of best without --tryhard come first in the deep search: both score them all.
    space.mandatory =
        deep ? static_cast<long>(startingPoints(starts->m, starts->options, false).size()) : space.candidates;
    space.assemble = [starts](const reduce::Winners& won) {
        if (won.best[0] < 0) throw InputError("best: no starting point could be realized: " + won.failureReason());
        reduce::Rewritten out = starts->form(won.best[0]);
        out.choices.startsSearched = static_cast<long>(starts->points.size());
        return out;
    };
    return space;
}

std::shared_ptr<StartForms> startForms(const GiNaC::matrix& m, const reduce::PassOptions& options, bool deep) {
    return std::make_shared<StartForms>(StartForms{m, options, startingPoints(m, options, deep), !deep, {}});
}

}  // namespace

reduce::SearchSpace scoredByReducedOrder(reduce::SearchSpace space, const reduce::PassOptions& options,
                                         std::function<reduce::Form(reduce::Form)> finish, long floor) {
    LFRC_ASSERT(space.groups == 1 && space.orderUnit == 1, "a one-group search of written orders");
    space.orderUnit = kWrittenOrderTieBreak;
    space.score = [assemble = space.assemble, options, finish, floor](long k) {
        reduce::Winners one(1);
        one.best[0] = k;
        return reducedScore(finish(assemble(one).form), options, false, floor);
    };
    return space;
}

reduce::Rewritten best(const GiNaC::matrix& m, const reduce::PassOptions& options) {
    LFRC_ASSERT(!options.besideMethodRows, "best beside the other rows is its deep search (their forms are the rows)");
    const auto starts = startForms(m, options, false);
    starts->forms.resize(starts->points.size());
    const reduce::SearchSpace space = startSpace(starts, false);
    // First by written order alone: the first start written at the floor has the lowest score there
    // is (no earlier one does), and wins without any n-D reduction (at order 1500 one takes seconds).
    reduce::SearchSpace written = space;
    written.orderUnit = 1;
    written.score = [starts](long k) {
        return reduce::totalWrittenOrder(starts->form(k).form, starts->options.parameters);
    };
    for (long k = 0; k < written.candidates; ++k)
        if (const long order = reduce::scoreOrFailed(written, k); order >= 0 && order <= written.floor) {
            reduce::Winners won(1);
            won.best[0] = k;
            reduce::Rewritten out = space.assemble(won);
            out.choices.startsSearched = k + 1;
            return out;
        }
    return reduce::ownSearch(space, options.deadline);
}

reduce::SearchSpace bestSearch(const GiNaC::matrix& m, const reduce::PassOptions& options) {
    return startSpace(startForms(m, options, true), true);
}

}  // namespace lfrc::realize
