#include "realize/compare.hpp"

#include "cas/error.hpp"
#include "reduce/scalar.hpp"

namespace lfrc {

Comparison compareMethods(const cas::Model& model, const CompareOptions& options) {
    Comparison out;
    for (const auto& method : methodNames()) {
        ComparisonRow row;
        row.method = method;
        row.tryHard = !options.quick && (reduce::scalarRewrite(method) || method == "vs_etd");
        RealizeOptions o;
        o.method = method;
        o.normalize = true;  // normalization last, then the exact n-D reduction of the normalized LFR
        o.reduce = options.reduce;
        o.samples = options.samples;
        o.descriptor = options.descriptor;
        o.tryHard = row.tryHard;
        o.tryHardOptions = options.tryHard;
        try {
            row.result = realizeModel(model, o);
            row.unreducedError = verify(row.result->unreduced, model, modelReference(model), true, options.samples, 1).maxRelativeError;
        } catch (const Error& e) {
            row.failure = e.what();
        }
        out.rows.push_back(std::move(row));
    }
    for (std::size_t k = 0; k < out.rows.size(); ++k) {
        const auto& r = out.rows[k].result;
        if (!r) continue;
        if (out.best < 0) {
            out.best = static_cast<int>(k);
            continue;
        }
        const auto& b = *out.rows[out.best].result;
        if (r->lfr.order() < b.lfr.order() || (r->lfr.order() == b.lfr.order() && r->unreduced.order() < b.unreduced.order()))
            out.best = static_cast<int>(k);
    }
    if (model.hasMatrix()) {
        try {
            out.bound = orderBound(model);
        } catch (const Error& e) {
            out.boundNote = e.what();
        }
    } else {
        out.boundNote = "the lower bound of section 3.6 is computed for matrix models";
    }
    return out;
}

}  // namespace lfrc
