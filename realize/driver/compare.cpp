#include "realize/driver/compare.hpp"

#include "cas/error.hpp"
#include "cas/interrupt.hpp"

namespace lfrc::realize {

namespace {

// One method, normalized last and then minimized. Any failure of the method (bad input for it, a
// numerical failure, GiNaC's own exceptions, a broken invariant) fails its row, not the table.
ComparisonRow compareRow(const cas::Model& model, const Method& method, const CompareOptions& options) {
    // The box was checked for poles once, before the rows.
    ComparisonRow row;
    row.method = method.name;
    row.tryHard = !options.quick && method.accepts(kTakesTryHard);
    RealizeOptions o;
    o.method = method.name;
    o.normalize = true;
    o.minimize = options.minimize;
    o.verify = options.verify;
    o.descriptor = options.descriptor;
    o.tryHard = row.tryHard;
    o.search = options.search;
    o.allowPoles = true;
    try {
        row.result = realizeModel(model, o);
    } catch (const std::exception& e) {
        row.result.reset();
        row.failure = e.what();
    }
    return row;
}

bool betterRow(const RealizeResult& a, const RealizeResult& b) {
    return a.lfr.order() < b.lfr.order() ||
           (a.lfr.order() == b.lfr.order() && a.unminimized.order() < b.unminimized.order());
}

}  // namespace

Comparison compareMethods(const cas::Model& model, const CompareOptions& options) {
    Comparison out;
    if (!options.allowPoles) out.wellPosedness = model.checkPolesInBox();
    const cas::InterruptGuard interrupt;  // Ctrl-C: the rows so far are kept, the rest not run
    for (const auto& method : methods()) {
        if (interrupt.requested()) {
            ComparisonRow skipped;
            skipped.method = method.name;
            skipped.failure = "not run (interrupted)";
            out.rows.push_back(skipped);
            continue;
        }
        out.rows.push_back(compareRow(model, method, options));
        if (interrupt.requested()) out.rows.back().failure = "interrupted (Ctrl-C) during this row";
    }
    out.interrupted = interrupt.requested();
    for (std::size_t k = 0; k < out.rows.size(); ++k) {
        const auto& r = out.rows[k].result;
        if (out.rows[k].verified() && (out.best < 0 || betterRow(*r, *out.rows[out.best].result)))
            out.best = static_cast<int>(k);
    }
    try {
        out.bound = orderBound(model);
    } catch (const Error& e) {
        out.boundNote = e.what();
    }
    return out;
}

}  // namespace lfrc::realize
