#include "lfrc/realize/driver/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/driver/best.hpp"
#include "lfrc/realize/driver/options.hpp"
#include "lfrc/realize/lfr/descriptor.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/normalize.hpp"
#include "lfrc/reduce/scalar.hpp"

namespace lfrc::realize {

namespace {

// Options given to a method that does not take them are errors that say which methods do.
void checkMethodOptions(const Method& method, const RealizeOptions& options) {
    const RealizeOptions defaults;
    for (const auto& spec : optionTable())
        if (spec.methods && spec.differs(options, defaults) && !method.accepts(static_cast<MethodOption>(spec.methods)))
            throw OptionError("{" + std::string(spec.name) + "} applies to the methods " +
                              methodsTaking(static_cast<MethodOption>(spec.methods)) + ", not to " + method.name);
    if (options.tryHard && !options.ordering.empty()) throw OptionError("choose one of {order} and {tryhard}");
    if (options.reduceNodes && !method.rewrite)
        throw OptionError(
            std::string("{reduce-nodes} applies to the symbolic methods (their forms have nodes), not to ") +
            method.name);
    if (options.normalize && options.normalizeFirst)
        throw OptionError("choose one of {normalize} and {normalize-first}");
}

// A search of orders of one group stops at the model's lower bound [Hecker, §3.6]: no LFR is
// smaller (the bound of a descriptor system bounds its descriptor matrix's parameter blocks too).
// With substitutions the method sees parameters the model's bound does not count: no floor then.
reduce::SearchSpace withFloor(reduce::SearchSpace space, const cas::Model& model, std::optional<long> known) {
    if (space.groups != 1 || !space.scoresAreOrders || space.candidates < 2 || model.hasSubstitutions()) return space;
    if (known) {
        space.floor = *known;
        return space;
    }
    try {
        space.floor = orderBound(model).lowerBound;
    } catch (const Error&) {  // no bound, no floor: the search runs whole
    }
    return space;
}

// Step 2 of a numerical method: its LFR of the matrix (with --tryhard, for the order the search chose).
Lfr numericalLfr(const Method& method, const GiNaC::matrix& m, const cas::Model& model, const RealizeOptions& options,
                 RealizeResult& result) {
    reduce::PassOptions pass = passOptions(model, options);
    if (options.tryHard) {
        SearchOutcome outcome = runSearch(method.search(m, pass), options.search);
        result.search = outcome.summary;
        result.choices = std::move(outcome.rewritten.choices);
        if (outcome.summary.cutShort()) {
            // Cut short: the order found so far against the method's own (no worse than no search).
            NumericalRealization own = method.numerical(m, pass);
            reduce::PassOptions searched = pass;
            searched.ordering = result.choices.parameterOrder;
            NumericalRealization found = method.numerical(m, searched);
            NumericalRealization& kept = found.lfr.order() <= own.lfr.order() ? found : own;
            if (&kept == &own) result.choices.parameterOrder.clear();
            result.methodNote = std::move(kept.note);
            if (!model.hasMatrix() && options.descriptor == DescriptorProcedure::Invertible)
                return mergeBlocks(leftFraction(kept.lfr, m.rows()));
            return kept.lfr;
        }
        pass.ordering = result.choices.parameterOrder;
    }
    NumericalRealization realization = method.numerical(m, pass);
    result.methodNote = std::move(realization.note);
    if (!model.hasMatrix() && options.descriptor == DescriptorProcedure::Invertible)
        return mergeBlocks(leftFraction(realization.lfr, m.rows()));  // [Hecker, Corollary 2.3], as below
    return realization.lfr;
}

// Step 2: the method's LFR of that matrix (symbolic: its form realized; numerical: directly).
Lfr methodLfr(const Method& method, const GiNaC::matrix& m, const cas::Model& model, const RealizeOptions& options,
              RealizeResult& result) {
    if (method.numerical) return numericalLfr(method, m, model, options, result);
    const reduce::PassOptions pass = passOptions(model, options);
    // The form realized from the method's: a descriptor system's [N D] as diag(E, I)^-1 [A B; C D]
    // [Hecker, Corollary 2.3].
    const bool leftFraction = !model.hasMatrix() && options.descriptor == DescriptorProcedure::Invertible;
    auto realized = [leftFraction, rows = m.rows()](reduce::Form form) {
        return leftFraction ? reduce::Form::fraction(reduce::Form::Kind::LeftFraction, form, rows) : form;
    };
    reduce::Rewritten rewritten;
    if (options.tryHard) {
        reduce::SearchSpace space = method.search(m, pass);
        // A one-group search of a command that minimizes by n-D reduction optimizes that order (its
        // floor, the lower bound, is then reached by the reduced order).
        const bool byReducedOrder = space.groups == 1 && space.orderUnit == 1 && space.scoresAreOrders &&
                                    space.candidates > 1 && !options.reduceNodes &&
                                    options.minimize.kind == Minimization::Kind::Nd;
        // The floor of m bounds the LFRs of m, not of the fraction a descriptor system realizes.
        const long floor = leftFraction ? 0 : reduce::matrixOrderFloor(m, pass.parameters);
        if (byReducedOrder) space = scoredByReducedOrder(std::move(space), pass, realized, floor);
        space = withFloor(std::move(space), model, options.knownLowerBound);
        SearchOutcome outcome = runSearch(space, options.search);
        rewritten = std::move(outcome.rewritten);
        if (!rewritten.choices.split.empty()) rewritten.choices.splitsSearched = outcome.summary.evaluated;
        result.search = outcome.summary;
        if (outcome.summary.cutShort() && space.groups == 1 && (space.orderUnit == 1 || byReducedOrder)) {
            // Cut short by the time limit or the budget: no worse than the method without the search
            // (its own searches score their first candidates whatever the budget: reduce::ownSearch;
            // best's starts are among its mandatory candidates; an entry-wise search keeps the pass's
            // own ordering for each entry it did not reach).
            reduce::Rewritten own = method.rewrite(m, pass);
            auto score = [&](const reduce::Form& form) {
                return byReducedOrder ? reducedOrder(realized(form), pass, false, floor)
                                      : reduce::totalWrittenOrder(form, pass.parameters);
            };
            // The winner's score is its order already (its form realized once, not twice).
            const long found = outcome.bestScore >= 0 ? outcome.bestScore / space.orderUnit : score(rewritten.form);
            if (score(own.form) < found) {
                rewritten = std::move(own);
                result.search->ownResultKept = true;
            }
        }
    } else {
        rewritten = method.rewrite(m, pass);
    }
    result.choices = std::move(rewritten.choices);
    rewritten.form = realized(rewritten.form);
    result.form = rewritten.form;
    if (options.exact) {  // the form realized once, in rationals; the double LFR is its rounding
        result.exact = realizeFormExactly(*result.form, pass.parameters, options.maxOrder);
        return rounded(*result.exact);
    }
    if (!options.reduceNodes && !result.choices.reduceNodes)
        return realizeForm(*result.form, pass.parameters, options.maxOrder);
    return realizeReducingNodes(*result.form, pass, options.maxOrder, result.nodeReduction);
}

// Step 2b [Marcos et al., Lemma 2]: every substituted parameter's definition realized by the same
// method and substituted, the last declared first (its definition may use the earlier ones).
Lfr substituteDefinitions(const Method& method, const cas::Model& model, const RealizeOptions& options, Lfr lfr,
                          RealizeResult& result) {
    RealizeOptions own = options;
    own.split.clear();  // a split names the outer matrix's parameters
    const auto& parameters = model.parameters();
    for (int k = static_cast<int>(parameters.size()) - 1; k >= 0; --k) {
        if (parameters[k].role != cas::Role::Substituted) continue;
        RealizeResult scratch;
        const Lfr by = methodLfr(method, GiNaC::matrix{{parameters[k].definition}}, model, own, scratch);
        result.substitutions.push_back({k, lfr.parameterSize(k), by});
        lfr = substitute(lfr, k, by);
    }
    std::reverse(result.substitutions.begin(), result.substitutions.end());
    return lfr;
}

}  // namespace

Lfr realizeReducingNodes(const reduce::Form& form, const reduce::PassOptions& pass, long maxOrder,
                         NodeReductionSummary& summary) {
    summary.ran = true;
    return realizeForm(form, pass.parameters, maxOrder, [&](const Lfr& node) {
        Lfr reduced = minimizeNdChecked(node, pass.ranges, [&](int p) { return pass.magnitudes.at(p); });
        ++summary.nodes;
        if (reduced.order() < node.order()) {
            ++summary.reduced;
            summary.removed += node.order() - reduced.order();
        }
        return reduced;
    });
}

// The user's words turned into the pass's inputs: names into symbols, texts into expressions.
reduce::PassOptions passOptions(const cas::Model& model, const RealizeOptions& options) {
    reduce::PassOptions out;
    out.parameters = model.symbols();
    for (const auto& name : options.ordering) {
        const int p = model.parameterIndex(name);
        if (p < 0) throw OptionError("{order}: '" + name + "' is not a parameter of the model");
        if (std::count(options.ordering.begin(), options.ordering.end(), name) > 1)
            throw OptionError("{order}: '" + name + "' is given more than once");
        out.ordering.push_back(out.parameters[p]);
    }
    for (const auto& c : options.coefficients) out.coefficients.push_back(model.parse(c, "--coefficients"));
    out.split = options.split;
    out.svdTolerance = options.exact ? 0 : options.svdTolerance;  // 0: exact rank factorizations
    for (const auto& p : model.parameters()) {
        out.magnitudes.push_back(p.magnitude());
        out.ranges.push_back({p.min.to_double(), p.max.to_double()});
    }
    if (!options.allowPoles) {
        // The box of the matrix the method sees: normalized first, its parameters range over [-1, 1].
        cas::Box box = model.box();
        if (options.normalizeFirst) {
            std::fill(box.min.begin(), box.min.end(), GiNaC::numeric(-1));
            std::fill(box.max.begin(), box.max.end(), GiNaC::numeric(1));
        }
        out.box = box;
    }
    out.deadline = deadlineOf(options.search);
    // A pass's own large search stops at the lower bound (the floor withFloor gives try-hard searches).
    if (!model.hasSubstitutions()) {
        if (options.knownLowerBound) out.lowerBound = [known = *options.knownLowerBound] { return known; };
        else
            out.lowerBound = [&model] {
                try {
                    return orderBound(model).lowerBound;
                } catch (const Error&) {  // no bound, no floor
                    return -1L;
                }
            };
    }
    out.searchBudget = options.search.budget;
    out.besideMethodRows = options.besideMethodRows;
    out.beam = options.beam;
    out.exhaustive = options.exhaustive;
    return out;
}

// Step 1: the matrix the method sees (the descriptor matrix of a system, normalized first if asked).
GiNaC::matrix methodMatrix(const cas::Model& model, const RealizeOptions& options) {
    GiNaC::matrix m =
        model.hasMatrix() ? model.structuredMatrix() : descriptorMatrix(*model.system(), options.descriptor);
    return options.normalizeFirst ? normalizeExpressions(m, model) : m;
}

namespace {
Minimization parseMinimization(const std::string& how) {
    if (how == "none") return {Minimization::Kind::None, 0};
    if (how == "nd") return {Minimization::Kind::Nd, 0};
    if (how == "1d") return {Minimization::Kind::OneD, 0};
    if (how == "nasa1d") return {Minimization::Kind::OneSweep, 0};
    if (how == "approx") return {Minimization::Kind::Approximate, 0};  // the lowest order within max-error
    if (how.rfind("approx:", 0) == 0) {
        double tolerance = -1;
        try {
            tolerance = std::stod(how.substr(7));
        } catch (const std::exception&) {
        }
        if (!(tolerance > 0 && tolerance < 1))
            throw OptionError("{minimize} approx:TOL needs a tolerance 0 < TOL < 1, not '" + how.substr(7) + "'");
        return {Minimization::Kind::Approximate, tolerance};
    }
    throw OptionError("{minimize} takes none, 1d, nasa1d, nd, approx:TOL or approx (with {max-error}), not '" + how +
                      "'");
}
}  // namespace

Minimization::Minimization(const char* words) : Minimization(parseMinimization(words)) {}

std::string Minimization::words() const {
    switch (kind) {
        case Kind::None: return "none";
        case Kind::Nd: return "nd";
        case Kind::OneD: return "1d";
        case Kind::OneSweep: return "nasa1d";
        case Kind::Approximate: return tolerance > 0 ? "approx:" + cas::shortest(tolerance) : "approx";
    }
    LFRC_ASSERT(false, "unknown minimization");
    return "";
}

Lfr minimizeLfr(const Lfr& lfr, const Minimization& m, double rankTolerance, const cas::Model& model, bool normalized) {
    // Normalized LFRs are minimized as they are; others in parameters scaled by their magnitude.
    ParameterScale scale = unitScale;
    if (!normalized) scale = [&model](int p) { return model.parameters().at(p).magnitude(); };
    // An exact minimization cannot go below the matrix's floor: at it, nothing to do (and at order
    // 1500 nothing is seconds saved).
    const bool exact = m.kind != Minimization::Kind::Approximate || m.tolerance == 0;
    if (exact && model.hasMatrix() && !model.hasSubstitutions() &&
        lfr.order() <= reduce::matrixOrderFloor(model.matrix(), model.symbols()))
        return lfr;
    switch (m.kind) {
        case Minimization::Kind::None: return lfr;
        case Minimization::Kind::Nd: return minimizeNd(lfr, rankTolerance, scale);
        case Minimization::Kind::OneD: return minimize1d(lfr, rankTolerance, scale);
        case Minimization::Kind::OneSweep: return minimizeOneSweep(lfr, rankTolerance, scale);
        case Minimization::Kind::Approximate:
            // Without a tolerance (the search of finishRealization) the exact n-D minimization.
            return m.tolerance > 0 ? approximate(lfr, m.tolerance, scale) : minimizeNd(lfr, rankTolerance, scale);
    }
    LFRC_ASSERT(false, "unknown minimization");
    return lfr;
}

void checkRealizeOptions(const RealizeOptions& options) {
    const Method& method = findMethod(options.method);
    checkMethodOptions(method, options);
    checkVerifyOptions(options.verify);
    checkSearchOptions(options.search);
    if (options.maxOrder < 1 || options.maxOrder > kLargestMaxOrder)
        throw OptionError("{max-order} must be 1 to " + std::to_string(kLargestMaxOrder) + ", not " +
                          std::to_string(options.maxOrder));
    const Minimization& how = options.minimize;
    if (how.kind == Minimization::Kind::Approximate && !(how.tolerance >= 0 && how.tolerance < 1))
        throw OptionError("{minimize} approx:TOL needs a tolerance 0 < TOL < 1, not " + cas::shortest(how.tolerance));
    if (how.kind == Minimization::Kind::Approximate && how.tolerance == 0 && options.approximationBudget == 0)
        throw OptionError("{minimize} approx: give the error budget with {max-error} (e.g. {max-error} 1e-3)");
    if (options.approximationBudget != 0 && !(options.approximationBudget > 0 && options.approximationBudget < 1))
        throw OptionError("{max-error} must be a number in (0, 1), not " + cas::shortest(options.approximationBudget));
    if (!(options.rankTolerance > 0 && options.rankTolerance < 1))
        throw OptionError("{rank-tol} must be a number in (0, 1), not " + cas::shortest(options.rankTolerance));
    if (options.exhaustive && options.beam != 1) throw OptionError("choose one of {beam} and {exhaustive}");
    if (options.beam < 1 || options.beam > kMaxBeam)
        throw OptionError("{beam} must be 1 (the greedy ETD) to " + std::to_string(kMaxBeam) + ", not " +
                          std::to_string(options.beam));
    if (!(options.svdTolerance > 0 && options.svdTolerance < 1))
        throw OptionError("{svd-tol} must be a number in (0, 1), not " + cas::shortest(options.svdTolerance));
    if (options.exact) {
        if (!method.rewrite)
            throw OptionError(std::string("{exact}: ") + method.name +
                              " is a numerical method (its LFR comes from floating-point ranks); {exact} takes the "
                              "symbolic methods");
        if (options.reduceNodes) throw OptionError("{exact}: {reduce-nodes} is a numerical reduction");
        if (how.kind != Minimization::Kind::None && how.kind != Minimization::Kind::Nd)
            throw OptionError("{exact} takes {minimize} none or nd (the n-D reduction in rationals), not " +
                              how.words());
    }
}

namespace {
void checkExactModel(const cas::Model& model) {
    if (!model.hasMatrix() && !model.system())
        throw OptionError("{exact}: a nonlinear model is not realized exactly (its Jacobian by `lfrc linearize` is)");
    if (model.hasSubstitutions())
        throw OptionError("{exact}: the model has substitutions ({expand} all realizes it as one matrix)");
}

// What an exact LFR is proved against, in the LFR's coordinates: the model's matrix, or a
// descriptor system's G in 1/s and the parameters (proveEqual's last variable).
Proof proveModel(const ExactLfr& lfr, const cas::Model& model, const RealizeOptions& options) {
    std::vector<GiNaC::symbol> variables = model.symbols();
    GiNaC::matrix expected;
    if (model.hasMatrix()) {
        expected = model.structuredMatrix();
    } else {
        variables.emplace_back("inverse_s");
        expected = transferMatrix(*model.system(), variables.back());
    }
    const bool normalized = options.normalize || options.normalizeFirst;
    return proveEqual(lfr, normalized ? normalizeExpressions(expected, model) : expected, variables);
}

std::vector<ExactNormalizationMap> exactNormalizationMaps(const cas::Model& model) {
    std::vector<ExactNormalizationMap> maps;
    for (const auto& p : model.parameters()) maps.push_back(exactNormalizationMap(p));
    return maps;
}
}  // namespace

RealizeResult realizeModel(const cas::Model& model, const RealizeOptions& given) {
    model.checkComplete();
    model.checkRepresentable();
    RealizeOptions options = given;
    options.search = withDeadline(given.search);  // one budget for every search of this realization
    const Method& method = findMethod(options.method);
    checkRealizeOptions(options);
    if (options.normalizeFirst && model.hasSubstitutions())
        throw OptionError(
            "{normalize-first}: the model has substitutions, which are realized in their own "
            "parameters and substituted before normalizing (normalization last [Marcos et al., §3, "
            "guideline vi]): use {normalize}, or {expand} all");
    if (options.normalize || options.normalizeFirst) model.checkNominalPoint();
    RealizeResult result;
    if (!options.allowPoles) result.wellPosedness = model.checkPolesInBox();
    const auto start = std::chrono::steady_clock::now();
    result.method = method.name;
    const GiNaC::matrix m = methodMatrix(model, options);
    if (options.exact) checkExactModel(model);
    result.lfr = methodLfr(method, m, model, options, result);
    if (model.hasSubstitutions()) {
        result.beforeSubstitution = result.lfr;
        result.lfr = substituteDefinitions(method, model, options, result.lfr, result);
    }
    if (!model.hasMatrix()) {
        const Index states = model.system()->A.rows();
        const DescriptorProcedure procedure = options.descriptor;
        if (result.exact) {
            result.exact = closeDescriptorLoops(*result.exact, states, procedure);
            result.lfr = rounded(*result.exact);
        } else {
            result.lfr = closeDescriptorLoops(result.lfr, states, procedure);
        }
    }
    finishRealization(model, options, result,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return result;
}

namespace {
struct ApproximationChoice {
    Lfr lfr;
    Verification check;
    std::string note;
};

// --minimize approx --max-error E: truncation levels from 1e-1 down to 1e-12 (half decades), each
// approximation's worst error estimated; the lowest order within E wins (ties: the smaller error).
// `exact` is the exact n-D minimization, kept when no approximation is within E.
ApproximationChoice lowestOrderWithin(const Lfr& exact, const cas::Model& model, const Reference& reference,
                                      bool normalized, const VerifyOptions& check) {
    ParameterScale scale = unitScale;
    if (!normalized) scale = [&model](int p) { return model.parameters().at(p).magnitude(); };
    ApproximationChoice best{exact, worstError(exact, model, reference, normalized, check), ""};
    double bestLevel = 0;
    int tried = 0;
    Index previousOrder = -1;
    for (int k = 2; k <= 24; ++k) {
        const double level = std::pow(10.0, -k / 2.0);
        Lfr candidate = exact;
        try {
            candidate = approximate(exact, level, scale);
        } catch (const NumericalError&) {
            continue;
        }
        if (candidate.order() == previousOrder || candidate.order() >= best.lfr.order()) continue;
        previousOrder = candidate.order();
        ++tried;
        Verification estimate = worstError(candidate, model, reference, normalized, check);
        if (estimate.passed &&
            (candidate.order() < best.lfr.order() || estimate.maxRelativeError < best.check.maxRelativeError)) {
            best = {std::move(candidate), estimate, ""};
            bestLevel = level;
        }
    }
    char text[256];
    if (bestLevel > 0)
        std::snprintf(text, sizeof text,
                      "the lowest order within --max-error %.3g of %d approximations: truncation level %.3g, "
                      "estimated worst error %.3g",
                      check.tolerance, tried, bestLevel, best.check.maxRelativeError);
    else
        std::snprintf(text, sizeof text,
                      "no approximation of %d within --max-error %.3g: the exact n-D minimization is kept", tried,
                      check.tolerance);
    best.note = text;
    return best;
}
}  // namespace

// --exact --normalize --minimize nd: above this order the LFR is reduced before its exact
// normalization too (the dense rational solve of Lemma 2.8 takes seconds from about 500 on).
constexpr Index kExactNormalizationOrder = 500;

void finishRealization(const cas::Model& model, const RealizeOptions& options, RealizeResult& result,
                       double secondsSoFar) {
    const auto start = std::chrono::steady_clock::now();
    result.normalized = options.normalize || options.normalizeFirst;
    const Minimization& how = options.minimize;
    // Step 3: normalization last; minimization after it (the normalized LFR is well scaled).
    if (options.normalize && result.exact && how.kind == Minimization::Kind::Nd &&
        result.exact->n() > kExactNormalizationOrder) {
        // A large LFR in rationals: the n-D reduction runs before Lemma 2.8 too (no scaling to
        // protect), so that its dense exact solve is of the reduced order (generic's `none`, 1091:
        // 50 s -> 0.1 s), and after it (below). (Not below that order: the reduction is not
        // canonical, and on the normalized LFR it can go lower: a29 `written` 21, reduced first 24.)
        // The LFR before the minimization is reported as the double path has it.
        result.lfr = normalize(result.lfr, normalizationMaps(model));
        result.exact = normalize(minimizeNd(*result.exact), exactNormalizationMaps(model));
    } else if (options.normalize && result.exact) {
        result.exact = normalize(*result.exact, exactNormalizationMaps(model));
        result.lfr = rounded(*result.exact);
    } else if (options.normalize) {
        result.lfr = normalize(result.lfr, normalizationMaps(model));
    }
    result.unminimized = result.lfr;
    const Reference reference = modelReference(model);
    double seconds = secondsSoFar + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Before a minimization the LFR is checked by lfrc's own solve only: the LFR handed on is the
    // minimized one, checked whole (a user's dense solve of an order-400 LFR was a third of a row).
    const bool minimizing = how.kind != Minimization::Kind::None;
    result.unminimizedCheck = verify(result.unminimized, model, reference, result.normalized, options.verify,
                                     minimizing ? DenseCheck::Skipped : DenseCheck::Checked);
    result.check = result.unminimizedCheck;
    bool minimizedKept = false;
    // A realization that failed its check is not minimized; a minimization that loses accuracy is undone.
    // (An exact LFR is judged by its proof: its reduction goes on whatever the double check said.)
    if (minimizing && (result.unminimizedCheck.passed || result.exact)) {
        const auto minimizeStart = std::chrono::steady_clock::now();
        Lfr minimized = result.lfr;
        std::optional<ExactLfr> minimizedExact;  // --exact: the n-D reduction in rationals
        Verification minimizedCheck;
        std::string impossible;  // why the minimization could not be made
        try {
            if (result.exact) {
                minimizedExact = minimizeNd(*result.exact);
                minimized = rounded(*minimizedExact);
            } else {
                minimized = minimizeLfr(result.lfr, options.minimize, options.rankTolerance, model, result.normalized);
            }
        } catch (const NumericalError& e) {
            // The approximation's Gramians need the spectral radius of A below 1, which a fraction's
            // realization need not have without --normalize: the exact LFR stands.
            impossible = e.what();
        }
        if (!impossible.empty()) {
            minimizedCheck.failure = impossible;
        } else if (how.kind == Minimization::Kind::Approximate) {
            // An approximation has no error bound: it is judged by an estimate of its worst error
            // (sampling and local maximization) against the budget.
            VerifyOptions check = options.verify;
            check.tolerance =
                options.approximationBudget > 0 ? options.approximationBudget : std::min(0.5, 100 * how.tolerance);
            if (how.tolerance > 0) {
                minimizedCheck = worstError(minimized, model, reference, result.normalized, check);
            } else {
                ApproximationChoice choice = lowestOrderWithin(minimized, model, reference, result.normalized, check);
                minimized = std::move(choice.lfr);
                minimizedCheck = choice.check;
                result.approximationNote = choice.note;
            }
        } else {
            minimizedCheck = verify(minimized, model, reference, result.normalized, options.verify);
        }
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - minimizeStart).count();
        if (minimizedCheck.passed) {
            result.lfr = minimized;
            result.check = minimizedCheck;
            minimizedKept = true;
            if (minimizedExact) result.exact = std::move(minimizedExact);
        } else {
            result.minimizationNote = std::string(impossible.empty() ? "the minimization lost accuracy ("
                                                                     : "the minimization could not be made (") +
                                      minimizedCheck.failure + "): the LFR before minimization is kept";
            if (result.exact) result.lfr = rounded(*result.exact);  // the printed LFR is the exact one's rounding
        }
    }
    if (minimizing && !minimizedKept) {
        // The LFR before the minimization is the result after all: its check whole.
        result.unminimizedCheck = verify(result.unminimized, model, reference, result.normalized, options.verify);
        result.check = result.unminimizedCheck;
    }
    result.seconds = seconds;
    if (result.exact) {
        result.proof = proveModel(*result.exact, model, options);
        if (result.proof->refuted) {
            result.check.passed = false;
            result.check.failure = "the exact LFR is not the model: " + result.proof->failure;
        }
    }
    if (!result.check.passed && options.normalize && result.check.samples == options.verify.samples)
        result.check.failure +=
            " (normalization can be ill-conditioned for wide ranges and high degrees: try "
            "without --normalize)";
}

}  // namespace lfrc::realize
