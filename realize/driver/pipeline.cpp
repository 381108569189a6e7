#include "realize/driver/pipeline.hpp"

#include <algorithm>
#include <chrono>

#include "cas/error.hpp"
#include "realize/lfr/descriptor.hpp"
#include "realize/lfr/minimize.hpp"
#include "realize/lfr/normalize.hpp"

namespace lfrc::realize {

namespace {

// Options given to a method that does not take them are errors that say which methods do.
void checkMethodOptions(const Method& method, const RealizeOptions& options) {
    const std::pair<MethodOption, bool> given[] = {{kTakesTryHard, options.tryHard},
                                                   {kTakesSplit, !options.split.empty()},
                                                   {kTakesOrder, !options.ordering.empty()},
                                                   {kTakesCoefficients, !options.coefficients.empty()}};
    for (const auto& [option, present] : given)
        if (present && !method.accepts(option))
            throw InputError(std::string(optionName(option)) + " applies to the methods " + methodsTaking(option) +
                             ", not to " + method.name);
    if (options.tryHard && !options.ordering.empty()) throw InputError("choose one of --order and --tryhard");
    if (options.normalize && options.normalizeFirst)
        throw InputError("choose one of --normalize and --normalize-first");
}

// Step 2: the method's LFR of that matrix (symbolic: its form realized; numerical: directly).
Lfr methodLfr(const Method& method, const GiNaC::matrix& m, const cas::Model& model, const RealizeOptions& options,
              RealizeResult& result) {
    if (method.numerical) return method.numerical(m, model, options);
    const reduce::PassOptions pass = passOptions(model, options);
    reduce::Rewritten rewritten;
    if (options.tryHard) {
        SearchOutcome outcome = runSearch(method.search(m, pass), options.search);
        rewritten = std::move(outcome.rewritten);
        if (!rewritten.choices.split.empty()) rewritten.choices.splitsSearched = outcome.summary.evaluated;
        result.search = outcome.summary;
    } else {
        rewritten = method.rewrite(m, pass);
    }
    result.choices = std::move(rewritten.choices);
    const bool descriptor = !model.hasMatrix();
    if (descriptor && descriptorProcedure(options.descriptor) == DescriptorProcedure::Invertible)
        // [Hecker, Corollary 2.3]: diag(E, I)^-1 [A B; C D] from the rewritten [N D].
        rewritten.form = reduce::Form::fraction(reduce::Form::Kind::LeftFraction, rewritten.form, m.rows());
    result.form = rewritten.form;
    return realizeForm(*result.form, pass.parameters, options.maxOrder);
}

}  // namespace

// The user's words turned into the pass's inputs: names into symbols, texts into expressions.
reduce::PassOptions passOptions(const cas::Model& model, const RealizeOptions& options) {
    reduce::PassOptions out;
    out.parameters = model.symbols();
    for (const auto& name : options.ordering) {
        const int p = model.parameterIndex(name);
        if (p < 0) throw InputError("--order: '" + name + "' is not a parameter of the model");
        out.ordering.push_back(out.parameters[p]);
    }
    for (const auto& c : options.coefficients) out.coefficients.push_back(model.parse(c, "--coefficients"));
    out.split = options.split;
    out.svdTolerance = options.svdTolerance;
    return out;
}

// Step 1: the matrix the method sees (the descriptor matrix of a system, normalized first if asked).
GiNaC::matrix methodMatrix(const cas::Model& model, const RealizeOptions& options) {
    GiNaC::matrix m =
        model.hasMatrix() ? model.matrix() : descriptorMatrix(*model.system(), descriptorProcedure(options.descriptor));
    return options.normalizeFirst ? normalizeExpressions(m, model) : m;
}

Lfr minimizeLfr(const Lfr& lfr, const std::string& how, double rankTolerance, const cas::Model& model,
                bool normalized) {
    // Normalized LFRs are minimized as they are; others in parameters scaled by their magnitude.
    ParameterScale scale = unitScale;
    if (!normalized)
        scale = [&model](int p) {
            const auto& q = model.parameters().at(p);
            return std::max({std::abs(q.min.to_double()), std::abs(q.max.to_double()), 1e-300});
        };
    if (how == "none") return lfr;
    if (how == "nd") return minimizeNd(lfr, rankTolerance, scale);
    if (how == "1d") return minimize1d(lfr, rankTolerance, scale);
    if (how.rfind("approx:", 0) == 0) {
        double tolerance = -1;
        try {
            tolerance = std::stod(how.substr(7));
        } catch (const std::exception&) {
        }
        if (!(tolerance > 0 && tolerance < 1))
            throw InputError("--minimize approx:TOL needs a tolerance 0 < TOL < 1, not '" + how.substr(7) + "'");
        return approximate(lfr, tolerance, scale);
    }
    throw InputError("--minimize takes none, 1d, nd or approx:TOL, not '" + how + "'");
}

RealizeResult realizeModel(const cas::Model& model, const RealizeOptions& options) {
    const Method& method = findMethod(options.method);
    checkMethodOptions(method, options);
    if (options.normalize || options.normalizeFirst) model.checkNominalPoint();
    const auto start = std::chrono::steady_clock::now();
    RealizeResult result;
    result.method = method.name;
    const GiNaC::matrix m = methodMatrix(model, options);
    result.lfr = methodLfr(method, m, model, options, result);
    if (!model.hasMatrix())
        result.lfr =
            closeDescriptorLoops(result.lfr, model.system()->A.rows(), descriptorProcedure(options.descriptor));
    result.normalized = options.normalize || options.normalizeFirst;
    // Step 3: normalization last; minimization after it (the normalized LFR is well scaled).
    if (options.normalize) result.lfr = normalize(result.lfr, normalizationMaps(model));
    result.unminimized = result.lfr;
    result.lfr = minimizeLfr(result.lfr, options.minimize, options.rankTolerance, model, result.normalized);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.check = verify(result.lfr, model, modelReference(model), result.normalized, options.samples, options.seed);
    return result;
}

}  // namespace lfrc::realize
