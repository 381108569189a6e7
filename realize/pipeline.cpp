#include "realize/pipeline.hpp"

#include <algorithm>
#include <chrono>

#include "cas/error.hpp"
#include "realize/normalize.hpp"
#include "reduce/direct.hpp"
#include "reduce/scalar.hpp"

namespace lfrc {

const std::vector<std::string>& methodNames() {
    static const std::vector<std::string> names{"none", "written", "horner", "parfrac", "confrac"};
    return names;
}

namespace {

reduce::Form rewrite(const std::string& method, const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters,
                     const RealizeOptions& options, RealizeResult& result) {
    if (method == "none") return reduce::directForm(m, parameters);
    if (method == "written") return reduce::writtenForm(m);
    if (auto entryRewrite = reduce::scalarRewrite(method)) {
        if (options.tryHard) {
            if (!options.ordering.empty()) throw Error("choose one of --order and --tryhard");
            result.tryHard = tryHardScalar(m, entryRewrite, parameters, options.tryHardOptions);
            return result.tryHard->form;
        }
        reduce::Ordering preferred;
        for (const auto& name : options.ordering) {
            auto found = std::find_if(parameters.begin(), parameters.end(), [&](const GiNaC::symbol& s) { return s.get_name() == name; });
            if (found == parameters.end()) throw Error("--order: '" + name + "' is not a parameter of the model");
            preferred.push_back(*found);
        }
        return reduce::scalarPass(m, entryRewrite, [&](unsigned i, unsigned j) {
            return preferred.empty() ? reduce::defaultOrdering(m(i, j), parameters)
                                     : reduce::restrictOrdering(preferred, m(i, j), parameters);
        }, parameters);
    }
    std::string known;
    for (const auto& name : methodNames()) known += (known.empty() ? "" : ", ") + name;
    throw Error("unknown method '" + method + "' (known: " + known + ")");
}

}  // namespace

RealizeResult realizeModel(const cas::Model& model, const RealizeOptions& options) {
    if (!model.hasMatrix())
        throw Error(model.origin + ": descriptor ('system') models are read and checked, but their realization "
                    "(section 2.4) is not available yet; give the model as a 'matrix'");
    if (options.normalize && options.normalizeFirst) throw Error("choose one of --normalize and --normalize-first");
    if (options.normalize || options.normalizeFirst) model.checkNominalPoint();
    const auto start = std::chrono::steady_clock::now();
    RealizeResult result;
    result.method = options.method;
    const auto parameters = model.symbols();
    GiNaC::matrix m = options.normalizeFirst ? normalizeExpressions(model.matrix(), model) : model.matrix();
    if (options.tryHard && !reduce::scalarRewrite(options.method))
        throw Error("--tryhard applies to the methods horner, parfrac and confrac");
    result.form = rewrite(options.method, m, parameters, options, result);
    result.lfr = realizeForm(result.form, parameters, options.maxOrder);
    if (options.normalize) result.lfr = normalize(result.lfr, normalizationMaps(model));
    result.normalized = options.normalize || options.normalizeFirst;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.check = verify(result.lfr, model, matrixReference(model), result.normalized, options.samples, options.seed);
    return result;
}

}  // namespace lfrc
