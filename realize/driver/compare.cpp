#include "lfrc/realize/driver/compare.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interrupt.hpp"
#include "lfrc/realize/driver/result_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace lfrc::realize {

RealizeOptions compareDefaults() {
    RealizeOptions o;
    o.minimize = "nd";
    o.search.budget = kCompareBudget;
    return o;
}

RealizeOptions rowOptions(const Method& method, const RealizeOptions& options) {
    RealizeOptions o;
    o.method = method.name;
    o.normalize = true;
    o.minimize = options.minimize;
    o.approximationBudget = options.approximationBudget;
    o.verify = options.verify;
    o.descriptor = options.descriptor;
    o.tryHard = !options.compare.quick && method.accepts(kTakesTryHard);
    o.search = options.search;
    o.allowPoles = true;  // the box was checked for poles once, before the rows
    o.besideMethodRows = o.tryHard && method.multiStart;
    return o;
}

namespace {

// One method, normalized last and then minimized. Any failure of the method (bad input for it, a
// numerical failure, GiNaC's own exceptions, a broken invariant) fails its row, not the table.
ComparisonRow compareRow(const cas::Model& model, const Method& method, const RealizeOptions& options,
                         std::optional<long> lowerBound, std::optional<LinearizationRoute> route) {
    ComparisonRow row;
    row.method = method.name;
    RealizeOptions o = rowOptions(method, options);
    o.knownLowerBound = lowerBound;
    row.tryHard = o.tryHard;
    // best without --tryhard starts from the other methods' forms only: the other rows are its starts.
    if (method.multiStart && !o.tryHard) return row;
    try {
        row.result = route ? linearizeModel(model, *route, {}, o).result : realizeModel(model, o);
    } catch (const OptionError& e) {
        row.result.reset();
        row.failure = e.text();  // each API spells the options its way
    } catch (const std::exception& e) {
        row.result.reset();
        row.failure = e.what();
    }
    return row;
}

// Rows of the methods whose pass only reads the entries (none, written) realize one LFR where their
// forms are equal: for each row, the earlier row whose form it has (-1: its own). On the generic and
// F-16 models both are the expanded entries, an order-1091 (765) realization, reduction and check.
std::vector<long> sameFormRows(const cas::Model& model, const RealizeOptions& options, std::size_t routes) {
    const auto& list = methods();
    std::vector<long> same(list.size() * routes, -1);
    if (routes != 1 || !model.hasMatrix() || model.hasSubstitutions()) return same;
    std::vector<std::optional<reduce::Form>> forms(list.size());
    for (std::size_t k = 0; k < list.size(); ++k) {
        if (!list[k].readsEntries) continue;
        try {
            const RealizeOptions o = rowOptions(list[k], options);
            forms[k] = list[k].rewrite(methodMatrix(model, o), passOptions(model, o)).form;
        } catch (const std::exception&) {
            continue;  // its own row says why
        }
        for (std::size_t j = 0; j < k && same[k] < 0; ++j)
            if (forms[j] && *forms[j] == *forms[k]) same[k] = static_cast<long>(j);
    }
    return same;
}

bool betterRow(const RealizeResult& a, const RealizeResult& b, const Objective& objective) {
    const double x = objective.score(a.lfr), y = objective.score(b.lfr);
    return x < y || (x == y && objective.score(a.unminimized) < objective.score(b.unminimized));
}

// A multi-start row (best) ran only the starts no other row computes (none without --tryhard): it
// takes the lowest of its own and the rows of the symbolic methods it starts from, of its route,
// as its search over all of them would. Its seconds and search summary stay its own.
void mergeMultiStartRows(Comparison& out, const std::vector<std::string>& labels, const Objective& objective,
                         std::size_t routes) {
    const auto& methodList = methods();
    for (std::size_t k = 0; k < out.rows.size(); ++k) {
        if (!methodList[k / routes].multiStart) continue;
        ComparisonRow& row = out.rows[k];
        long from = -1;
        for (std::size_t j = 0; j < out.rows.size(); ++j) {
            const Method& method = methodList[j / routes];
            if (j % routes != k % routes || method.multiStart || !method.rewrite || !out.rows[j].verified()) continue;
            const RealizeResult& kept = from >= 0 ? *out.rows[from].result : *row.result;
            if ((from < 0 && !row.verified()) || betterRow(*out.rows[j].result, kept, objective))
                from = static_cast<long>(j);
        }
        if (from < 0) {
            if (!row.result && row.failure.empty())
                row.failure = "no row of the methods it starts from gave a verified LFR";
            continue;
        }
        RealizeResult taken = *out.rows[from].result;
        taken.method = row.method;
        taken.choices.start = "the " + labels[from] + " row";
        if (row.result) {
            taken.seconds = row.result->seconds;
            taken.search = row.result->search;
        } else {
            taken.seconds = 0;
            taken.search.reset();
        }
        if (!row.failure.empty()) taken.methodNote = "its own starts failed: " + row.failure;
        row.result = std::move(taken);
        row.failure.clear();
    }
}

}  // namespace

std::string ComparisonRow::label(const std::string& tryHardMark) const {
    return method + (route ? std::string(" / ") + routeName(*route) : "") + (tryHard ? tryHardMark : "");
}

double Objective::score(const Lfr& lfr) const {
    double total = 0, largest = 0;
    for (std::size_t p = 0; p < std::max<std::size_t>(weights.size(), 1); ++p) {
        const double size = static_cast<double>(lfr.parameterSize(static_cast<int>(p)));
        largest = std::max(largest, size);
        total += (kind == Kind::Weighted ? weights[p] : 1.0) * size;
    }
    if (kind == Kind::Order) return static_cast<double>(lfr.order());
    return kind == Kind::MaxBlock ? largest : total;
}

Objective parseObjective(const std::string& text, const cas::Model& model) {
    Objective o;
    o.weights.assign(model.parameters().size(), 1.0);
    if (text == "order") return o;
    if (text == "max-block") {
        o.kind = Objective::Kind::MaxBlock;
        return o;
    }
    const std::string prefix = "weights:";
    if (text.rfind(prefix, 0) != 0)
        throw OptionError("{objective} '" + text + "': not order, max-block or weights:NAME=W,...");
    o.kind = Objective::Kind::Weighted;
    std::stringstream list(text.substr(prefix.size()));
    for (std::string item; std::getline(list, item, ',');) {
        const auto equals = item.find('=');
        const int p = equals == std::string::npos ? -1 : model.parameterIndex(item.substr(0, equals));
        if (p < 0) throw OptionError("{objective}: '" + item + "' is not PARAMETER=WEIGHT of the model's parameters");
        char* end = nullptr;
        const std::string value = item.substr(equals + 1);
        const double w = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !(w >= 0) || !std::isfinite(w))
            throw OptionError("{objective}: the weight of " + item.substr(0, equals) + " must be a number >= 0");
        o.weights[p] = w;
    }
    return o;
}

Comparison compareMethods(const cas::Model& model, const RealizeOptions& options) {
    model.checkComplete();
    checkSearchOptions(options.search);
    checkVerifyOptions(options.verify);
    if (options.compare.quick && options.compare.deep) throw OptionError("choose one of {quick} and {deep}");
    Comparison out;
    if (options.compare.linearize) out.linearization = cas::linearization(model);
    const cas::Model& compared = out.compared(model);
    const Objective objective = parseObjective(options.compare.objective, compared);
    out.objective = options.compare.objective;
    compared.checkNominalPoint();  // every row is normalized: refused once, not in every row
    if (!options.allowPoles) {
        if (options.compare.linearize) model.checkPolesInBox();  // the lft rows realize the nonlinear model
        out.wellPosedness = compared.checkPolesInBox();
    }
    const cas::InterruptGuard interrupt;  // Ctrl-C: the rows done are kept, the rest not run
    const auto& methodList = methods();
    // One row per method, or per method and route: row k is method k / routes, route k % routes.
    const std::size_t routes = options.compare.linearize ? 2 : 1;
    std::vector<std::string> labels;
    out.rows.resize(methodList.size() * routes);
    for (std::size_t k = 0; k < out.rows.size(); ++k) {
        out.rows[k].method = methodList[k / routes].name;
        if (options.compare.linearize)
            out.rows[k].route = k % 2 ? LinearizationRoute::Lft : LinearizationRoute::Symbolic;
        labels.push_back(out.rows[k].label());
    }
    auto methodOf = [&](long k) -> const Method& { return methodList[k / routes]; };
    // On a terminal: the methods running, how many are done, the time so far.
    ProgressLine progress(options.search.progress, 0);
    std::vector<bool> done(out.rows.size(), false);
    std::vector<std::string> running;
    auto showProgress = [&] {
        std::string names;
        for (const auto& name : running) names += (names.empty() ? "" : ", ") + name;
        char text[64];
        std::snprintf(text, sizeof text, "%ld/%ld done, %.1f s",
                      static_cast<long>(std::count(done.begin(), done.end(), true)), static_cast<long>(out.rows.size()),
                      progress.elapsed());
        progress.show("compare: " + std::string(text) + (names.empty() ? "" : "; running " + names));
    };
    // The lower bound first (fast beside the rows): it is printed under the table and is the floor
    // of the one-group order searches, which then need not compute it again.
    running = {"lower bound"};
    showProgress();
    try {
        out.bound = orderBound(compared);
    } catch (const Error& e) {
        out.boundNote = e.what();
    }
    running.clear();
    // The methods in worker processes, one per core; a method's own search runs in its worker.
    RealizeOptions inner = options;
    inner.search.workers = 1;
    if (options.compare.deep) inner.search.budget = 0;
    inner.search = withDeadline(inner.search);  // one budget for the table: the rows run side by side
    inner.search.progress = false;
    const std::optional<long> floor = out.bound ? std::optional<long>(out.bound->lowerBound) : std::nullopt;
    const int workers = workerCount(options.search.workers);
    const std::vector<long> sameForm = sameFormRows(compared, inner, routes);
    std::vector<long> ownRows;  // the rows realized, in list order
    for (long k = 0; k < static_cast<long>(out.rows.size()); ++k)
        if (sameForm[k] < 0) ownRows.push_back(k);
    const long tasks = static_cast<long>(ownRows.size());
    auto started = [&](long k) {
        running.push_back(labels[k]);
        showProgress();
    };
    // A row comes back from its worker process as text (result_text.hpp); rows made in this process
    // take the same road, so the table cannot depend on the number of workers.
    auto runRow = [&](long k) {
        const ComparisonRow row = compareRow(model, methodOf(k), inner, floor, out.rows[k].route);
        return outcomeText(row.failure, row.result);
    };
    auto searches = [&](long k) { return !options.compare.quick && methodOf(k).accepts(kTakesTryHard); };
    auto collect = [&](long k, std::optional<std::string> text) {
        ComparisonRow& row = out.rows[k];
        row.tryHard = searches(k);
        if (text) readOutcome(*text, compared, row.failure, row.result);
        else if (interrupt.requested())
            row.failure = "interrupted (Ctrl-C): its worker did not stop within " +
                          std::to_string(cas::kInterruptGrace.count()) + " s";
        else row.failure = "its worker process died";
        if (interrupt.requested() && row.result) row.failure = "interrupted (Ctrl-C) during this row";
        done[k] = true;
        running.erase(std::remove(running.begin(), running.end(), labels[k]), running.end());
        showProgress();
    };
    if (workers <= 1) {
        for (long t = 0; t < tasks && !interrupt.requested(); ++t) {
            started(ownRows[t]);
            collect(ownRows[t], runRow(ownRows[t]));
        }
    } else {
        // In reverse list order: the methods late in the list search (best's deep search last of all),
        // so the long rows start first and the short ones fill the other cores meanwhile.
        auto row = [&](long t) { return ownRows[tasks - 1 - t]; };
        runForked(
            tasks, workers, [&](long t) { return runRow(row(t)); },
            [&](long t, std::optional<std::string> text) { collect(row(t), std::move(text)); },
            [&](long t) { started(row(t)); });
    }
    for (std::size_t k = 0; k < out.rows.size(); ++k) {
        const long from = sameForm[k];
        if (from < 0 || !done[from]) continue;
        ComparisonRow& row = out.rows[k];
        row.tryHard = searches(static_cast<long>(k));
        row.failure = out.rows[from].failure;
        row.result = out.rows[from].result;
        if (row.result) {
            row.result->method = row.method;
            row.result->methodNote = "the form of the " + labels[from] + " row: its LFR, realized once";
        }
        done[k] = true;
    }
    for (std::size_t k = 0; k < out.rows.size(); ++k)
        if (!done[k]) out.rows[k].failure = "not run (interrupted)";
    out.interrupted = interrupt.requested();
    mergeMultiStartRows(out, labels, objective, routes);
    for (std::size_t k = 0; k < out.rows.size(); ++k) {
        const auto& r = out.rows[k].result;
        if (out.rows[k].verified() && (out.best < 0 || betterRow(*r, *out.rows[out.best].result, objective)))
            out.best = static_cast<int>(k);
    }
    return out;
}

}  // namespace lfrc::realize
