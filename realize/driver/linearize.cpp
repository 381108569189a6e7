#include "lfrc/realize/driver/linearize.hpp"

#include <chrono>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/realize/lfr/jacobian.hpp"

namespace lfrc::realize {

LinearizationRoute parseRoute(const std::string& name) {
    if (name == "symbolic") return LinearizationRoute::Symbolic;
    if (name == "lft") return LinearizationRoute::Lft;
    throw OptionError("{route} takes symbolic or lft, not '" + name + "'");
}

const char* routeName(LinearizationRoute route) { return route == LinearizationRoute::Symbolic ? "symbolic" : "lft"; }

namespace {

// The steps before Lemma 1 are exact LFRs, not the result: realized as written, checked, kept.
RealizeOptions stepOptions(const RealizeOptions& options) {
    RealizeOptions o = options;
    o.normalize = o.normalizeFirst = false;
    o.minimize = "none";
    return o;
}

void requireVerified(const RealizeResult& step, const std::string& what) {
    if (!step.check.passed) throw NumericalError(what + " failed its check: " + step.check.failure);
}

// L has one row per Delta coordinate of the nonlinear LFT, each entry a polynomial in the equilibrium
// values: its decomposition costs about rows x terms (measured, vs_etd on a CSTR with (cA+cB+q)^k:
// 72 x 1002 in 6 s, 114 x 2134 in 22 s, 147 x 3177 in 75 s and 1.3 GB; x^1000 + u: 999 x 1998, 42 s). Above
// kLftRouteWork the route is refused before that work, naming the symbolic route, which realizes the same Jacobian
// directly (those models: under 1 s).
constexpr double kLftRouteWork = 250000;
void checkDeltaPartSize(const GiNaC::matrix& L) {
    double terms = 0;
    for (unsigned k = 0; k < L.nops(); ++k) terms += cas::expandedTermBound(L.op(k));
    const double work = terms * L.rows();
    if (work <= kLftRouteWork) return;
    throw OptionError("{route} lft: L = dw/dv of the nonlinear LFT's Delta part has " + std::to_string(L.rows()) +
                      " rows and about " + std::to_string(static_cast<long>(terms)) +
                      " terms, above the route's limit of " + std::to_string(static_cast<long>(kLftRouteWork)) +
                      " rows x terms (its realization would take minutes and gigabytes); --route symbolic "
                      "realizes the same Jacobian directly");
}

// The lft route [Marcos et al., Lemma 1, Appendix B].
LinearizeResult lftRoute(const cas::Model& model, LinearizeResult out, const RealizeOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const cas::NonlinearSystem& system = *model.nonlinear();
    const Method& method = findMethod(options.method);
    if (method.numerical)
        throw OptionError("{route} lft: " + std::string(method.name) +
                          " is numerical: its nonlinear LFT has floating-point coefficients with round-off, which the "
                          "symbolic derivative of Lemma 1 would take as exact (use a symbolic method, or {route} "
                          "symbolic)");
    // Step 1: the nonlinear LFT of Eq. (11), its Delta holding parameters and signals.
    out.nonlinearLft = realizeModel(model, stepOptions(options));
    requireVerified(*out.nonlinearLft, "the nonlinear LFT");
    const Lfr& nonlinear = out.nonlinearLft->lfr;
    // Step 2: L = d/dv (I - Delta A)^-1 Delta B v at the equilibrium, v = [x; u; u_f].
    std::vector<GiNaC::symbol> variables;
    for (int k : system.states) variables.push_back(model.parameters()[k].symbol);
    for (int k : system.inputs) variables.push_back(model.parameters()[k].symbol);
    GiNaC::matrix v(nonlinear.cols(), 1);
    for (std::size_t k = 0; k < variables.size(); ++k) v(k, 0) = variables[k];
    if (system.fictitiousInput) v(variables.size(), 0) = 1;
    const GiNaC::matrix L = deltaPartDerivative(
        nonlinear, [&](int p) { return GiNaC::ex(model.parameters()[p].symbol); }, v, variables);
    GiNaC::matrix atEquilibrium(L.rows(), L.cols());
    for (unsigned i = 0; i < L.rows(); ++i)
        for (unsigned j = 0; j < L.cols(); ++j) atEquilibrium(i, j) = out.linearization.atEquilibrium(L(i, j));
    Lfr lLfr = constantLfr(MatrixXd::Zero(0, static_cast<Index>(variables.size())));
    checkDeltaPartSize(atEquilibrium);
    if (nonlinear.n() > 0) {
        cas::Model lModel = out.linearization.model;
        lModel.setMatrix(atEquilibrium);
        out.deltaPart = realizeModel(lModel, stepOptions(options));
        requireVerified(*out.deltaPart, "the LFR of L (the derivative of the Delta part)");
        lLfr = out.deltaPart->lfr;
    }
    // Step 3: M_bar of Eq. (3); then normalization, minimization and the check against the Jacobian.
    out.result.method = out.nonlinearLft->method;
    out.result.lfr = mergeBlocks(linearizedLft(nonlinear, static_cast<Index>(variables.size()), lLfr));
    out.assembled = out.result.lfr;
    out.result.wellPosedness = out.nonlinearLft->wellPosedness;
    // M_bar has one row of L per Delta coordinate of the nonlinear LFT, so it is often large, and a
    // large LFR normalizes badly: an exact minimization asked for runs once before normalization
    // too, kept when it passes the check against the Jacobian (not against L, whose scale C L hides).
    const cas::Model& jacobian = out.linearization.model;
    const Minimization::Kind asked = options.minimize.kind;
    if (options.normalize && asked != Minimization::Kind::None && asked != Minimization::Kind::Approximate) {
        const Lfr reduced = minimizeLfr(out.result.lfr, options.minimize, options.rankTolerance, jacobian, false);
        if (verify(reduced, jacobian, modelReference(jacobian), false, options.verify).passed) out.result.lfr = reduced;
    }
    finishRealization(jacobian, options, out.result,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return out;
}

}  // namespace

LinearizeResult linearizeModel(const cas::Model& model, LinearizationRoute route,
                               const std::vector<std::pair<std::string, GiNaC::numeric>>& fixed,
                               const RealizeOptions& given) {
    checkRealizeOptions(given);
    RealizeOptions options = given;
    options.search = withDeadline(given.search);  // one budget for both realizations of the lft route
    LinearizeResult out{cas::linearization(model, fixed), route, {}, std::nullopt, std::nullopt, std::nullopt};
    if (route == LinearizationRoute::Symbolic) {
        out.result = realizeModel(out.linearization.model, options);
        return out;
    }
    // The nonlinear LFT holds states and inputs, which normalizing symbolically would map too, and
    // whose equilibrium values enter the Jacobian only after the derivative: not that route's order.
    if (options.normalizeFirst)
        throw OptionError(
            "{normalize-first} does not go with {route} lft: the lft route realizes the nonlinear "
            "model before the equilibrium is put in, so the Jacobian's parameters cannot be normalized "
            "first; use {normalize} (after the realization) or {route} symbolic");
    if (options.exact)
        throw OptionError(
            "{exact} does not go with {route} lft: Eq. (3)'s M_bar is assembled from the nonlinear LFT in "
            "doubles; {route} symbolic realizes the exact Jacobian in rationals and proves it");
    if (options.normalize) out.linearization.model.checkNominalPoint();
    return lftRoute(model, std::move(out), options);
}

}  // namespace lfrc::realize
