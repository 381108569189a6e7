#include "realize/driver/best.hpp"

#include <algorithm>
#include <cstring>

#include "cas/error.hpp"
#include "realize/driver/methods.hpp"
#include "realize/driver/pipeline.hpp"
#include "realize/lfr/minimize.hpp"
#include "realize/lfr/realize_form.hpp"

namespace lfrc::realize {

namespace {
bool isBest(const Method& method) { return std::strcmp(method.name, "best") == 0; }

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
        if (method.rewrite && !isBest(method)) points.push_back({method.name});
    if (!deep) return points;
    for (const auto& method : methods()) {
        if (!method.rewrite || !method.search || isBest(method)) continue;
        const reduce::SearchSpace space = method.search(m, options);
        if (space.groups != 1) {
            points.push_back({method.name, -1, true});
            continue;
        }
        for (long k = 0; k < space.candidates; ++k) points.push_back({method.name, k});
    }
    // The ETD's choices: its beams, on the methods whose search is not already over their splits.
    for (const auto& method : methods())
        if (method.rewrite && method.accepts(kTakesBeam) && !method.search)
            for (int beam = 2; beam <= kDeepBeam; ++beam) points.push_back({method.name, -1, false, beam});
    for (const auto& method : methods())
        if (method.rewrite && method.accepts(kTakesExhaustive))
            points.push_back({method.name, -1, false, 0, StartingPoint::Blocks::Whole, true});
    // Row and column blocks, each by the method's own pass.
    for (auto blocks : {StartingPoint::Blocks::Rows, StartingPoint::Blocks::Columns}) {
        if ((blocks == StartingPoint::Blocks::Rows ? m.rows() : m.cols()) < 2) continue;
        for (const auto& method : methods())
            if (method.rewrite && !method.entrywise && !isBest(method))
                for (bool reduceNodes : {false, true})
                    points.push_back({method.name, -1, false, 0, blocks, false, reduceNodes});
    }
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
        out = reduce::searchInProcess(method.search(m, own), own.deadline);
    } else if (start.blocks != StartingPoint::Blocks::Whole) {
        const bool rows = start.blocks == StartingPoint::Blocks::Rows;
        std::vector<reduce::Form> parts;
        for (unsigned k = 0; k < (rows ? m.rows() : m.cols()); ++k) {
            GiNaC::matrix block(rows ? 1 : m.rows(), rows ? m.cols() : 1);
            for (unsigned l = 0; l < (rows ? m.cols() : m.rows()); ++l)
                (rows ? block(0, l) : block(l, 0)) = rows ? m(k, l) : m(l, k);
            parts.push_back(method.rewrite(block, own).form);
        }
        out.form = reduce::Form::combine(rows ? reduce::Form::Kind::Rows : reduce::Form::Kind::Columns, parts);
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

long reducedOrder(const reduce::Form& form, const reduce::PassOptions& options, bool reduceNodes) {
    NodeReductionSummary unused;
    const Lfr lfr = reduceNodes ? realizeReducingNodes(form, options, kDefaultMaxOrder, unused)
                                : realizeForm(form, options.parameters);
    return minimizeNdChecked(lfr, options.ranges, [&](int p) { return options.magnitudes.at(p); }).order();
}

namespace {
constexpr long kWrittenOrderTieBreak = 1L << 24;

reduce::SearchSpace startSpace(const GiNaC::matrix& m, const reduce::PassOptions& options, bool deep) {
    auto points = std::make_shared<std::vector<StartingPoint>>(startingPoints(m, options, deep));
    reduce::SearchSpace space;
    space.candidates = static_cast<long>(points->size());
    space.what = "starting points";
    space.groupOf = [](long) { return std::size_t{0}; };
    // Equal orders after the reduction go to the smaller realization before it.
    space.orderUnit = kWrittenOrderTieBreak;
    space.score = [m, options, points](long k) {
        const reduce::Form form = startingForm(m, options, (*points)[k]).form;
        const long written = std::min(reduce::totalWrittenOrder(form, options.parameters), kWrittenOrderTieBreak - 1);
        return reducedOrder(form, options, (*points)[k].reduceNodes) * kWrittenOrderTieBreak + written;
    };
    // The starts of best without --tryhard come first in the deep search: both score them all.
    space.mandatory = deep ? static_cast<long>(startingPoints(m, options, false).size()) : space.candidates;
    space.assemble = [m, options, points](const reduce::Winners& won) {
        if (won.best[0] < 0) throw InputError("best: no starting point could be realized: " + won.failureReason());
        reduce::Rewritten out = startingForm(m, options, (*points)[won.best[0]]);
        out.choices.startsSearched = static_cast<long>(points->size());
        return out;
    };
    return space;
}
}  // namespace

reduce::Rewritten best(const GiNaC::matrix& m, const reduce::PassOptions& options) {
    return reduce::ownSearch(startSpace(m, options, false), options.deadline);
}

reduce::SearchSpace bestSearch(const GiNaC::matrix& m, const reduce::PassOptions& options) {
    return startSpace(m, options, true);
}

}  // namespace lfrc::realize
