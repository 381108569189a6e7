#include "realize/pipeline.hpp"

#include <algorithm>
#include <chrono>

#include "cas/error.hpp"
#include "realize/descriptor.hpp"
#include "realize/minimize.hpp"
#include "realize/normalize.hpp"
#include "reduce/direct.hpp"
#include "reduce/matrix.hpp"
#include "reduce/scalar.hpp"

namespace lfrc {

const std::vector<std::string>& methodNames() {
    static const std::vector<std::string> names{"none", "written", "horner", "parfrac", "confrac", "morton", "td", "etd", "vs_etd"};
    return names;
}

namespace {

// vs_etd: the given split, or the best over all splits (parameters with their reciprocals; with
// --tryhard every variable and every reciprocal separately, in worker processes).
reduce::Form splitForm(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters, const RealizeOptions& options,
                       RealizeResult& result) {
    std::vector<reduce::Split> splits = options.split.empty()
                                            ? reduce::allSplits(parameters.size(), options.tryHard)
                                            : std::vector<reduce::Split>{reduce::parseSplit(options.split, parameters)};
    auto formOf = [&](const reduce::Split& split) {
        return reduce::rationalDecomposition(m, parameters, false, [&](const reduce::TermMatrix& t) {
            return reduce::variableSplitting(t, split, parameters, {true, true, options.svdTolerance});
        });
    };
    SearchOptions search = options.tryHardOptions;
    if (!options.tryHard) search.workers = 1;
    SearchResult best = parallelMinimum(static_cast<long>(splits.size()), 1, [](long) { return std::size_t{0}; },
                                        [&](long k) { return reduce::totalWrittenOrder(formOf(splits[k]), parameters); },
                                        search, "splits");
    if (best.best[0] < 0) throw Error("variable splitting: no split could be evaluated");
    result.split = reduce::describeSplit(splits[best.best[0]], parameters);
    result.splitsSearched = best.evaluated;
    return formOf(splits[best.best[0]]);
}

reduce::Form rewrite(const std::string& method, const GiNaC::matrix& m, const cas::Model& model,
                     const RealizeOptions& options, RealizeResult& result) {
    const auto parameters = model.symbols();
    if (method == "none") return reduce::directForm(m, parameters);
    if (method == "written") return reduce::writtenForm(m);
    if (method == "morton") {
        if (options.coefficients.empty()) return reduce::mortonForm(m, parameters, options.svdTolerance);
        std::vector<GiNaC::ex> functions;
        for (const auto& c : options.coefficients) functions.push_back(model.parse(c, "--coefficients"));
        return reduce::mortonForm(m, parameters, functions, options.svdTolerance);
    }
    if (method == "etd") return reduce::treeDecomposition(m, parameters, {true, true, options.svdTolerance});
    if (method == "td") return reduce::treeDecomposition(m, parameters, {false, false, options.svdTolerance, false});
    if (method == "vs_etd") return splitForm(m, parameters, options, result);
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

// Normalized LFRs are reduced as they are; otherwise in parameters scaled by their magnitude.
Lfr reduceLfr(const Lfr& lfr, const RealizeOptions& options, const cas::Model& model, bool normalized) {
    const std::string& how = options.reduce;
    ParameterScale scale = unitScale;
    if (!normalized)
        scale = [&model](int p) {
            const auto& q = model.parameters().at(p);
            return std::max({std::abs(q.min.to_double()), std::abs(q.max.to_double()), 1e-300});
        };
    if (how == "none") return lfr;
    if (how == "nd") return reduceNd(lfr, options.rankTolerance, scale);
    if (how == "1d") return reduce1d(lfr, options.rankTolerance, scale);
    if (how.rfind("approx:", 0) == 0) {
        double tolerance = 0;
        try {
            tolerance = std::stod(how.substr(7));
        } catch (const std::exception&) {
            tolerance = -1;
        }
        if (!(tolerance > 0 && tolerance < 1)) throw Error("--reduce approx:TOL needs a tolerance 0 < TOL < 1, not '" + how.substr(7) + "'");
        return approximate(lfr, tolerance, scale);
    }
    throw Error("--reduce takes none, 1d, nd or approx:TOL, not '" + how + "'");
}

}  // namespace

Reference modelReference(const cas::Model& model) {
    return model.hasMatrix() ? matrixReference(model) : descriptorReference(model);
}

RealizeResult realizeModel(const cas::Model& model, const RealizeOptions& options) {
    if (options.normalize && options.normalizeFirst) throw Error("choose one of --normalize and --normalize-first");
    if (options.normalize || options.normalizeFirst) model.checkNominalPoint();
    const auto start = std::chrono::steady_clock::now();
    RealizeResult result;
    result.method = options.method;
    const auto parameters = model.symbols();
    const bool descriptor = !model.hasMatrix();
    const DescriptorProcedure procedure = descriptorProcedure(options.descriptor);
    GiNaC::matrix m = descriptor ? descriptorMatrix(*model.system(), procedure) : model.matrix();
    if (options.normalizeFirst) m = normalizeExpressions(m, model);
    if (options.tryHard && !reduce::scalarRewrite(options.method) && options.method != "vs_etd")
        throw Error("--tryhard applies to the methods horner, parfrac, confrac and vs_etd");
    if (!options.split.empty() && options.method != "vs_etd") throw Error("--split applies to the method vs_etd");
    if (!options.coefficients.empty() && options.method != "morton") throw Error("--coefficients applies to the method morton");
    result.form = rewrite(options.method, m, model, options, result);
    if (descriptor && procedure == DescriptorProcedure::Invertible)  // Corollary 2.3: diag(E, I)^-1 [A B; C D]
        result.form = reduce::Form::fraction(reduce::Form::Kind::LeftFraction, result.form, m.rows());
    result.lfr = realizeForm(result.form, parameters, options.maxOrder);
    if (descriptor) result.lfr = closeDescriptorLoops(result.lfr, model.system()->A.rows(), procedure);
    result.normalized = options.normalize || options.normalizeFirst;
    // Reduction after normalization: the normalized LFR is well scaled and has no constant block.
    if (options.normalize) result.lfr = normalize(result.lfr, normalizationMaps(model));
    result.unreduced = result.lfr;
    result.lfr = reduceLfr(result.lfr, options, model, result.normalized);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.check = verify(result.lfr, model, modelReference(model), result.normalized, options.samples, options.seed);
    return result;
}

}  // namespace lfrc
