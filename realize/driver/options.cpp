#include "lfrc/realize/driver/options.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "lfrc/cas/format.hpp"
#include "lfrc/reduce/pass.hpp"

namespace lfrc::realize {

namespace {

// The field of an entry: `+[](RealizeOptions& o) -> auto& { return o.search.timeLimit; }` as a plain function.
#define LFRC_FIELD(path)               \
    +[](RealizeOptions & o) -> auto& { \
        return o.path;                 \
    }

constexpr unsigned kBoth = kForRealize | kForCompare;
constexpr double kNoLimit = std::numeric_limits<double>::infinity();

std::vector<OptionSpec> makeTable() {
    std::vector<OptionSpec> t;
    // An entry; `methods`: the MethodOption of the methods that take it (0: every method).
    auto add = [&t](const char* name, OptionField field, unsigned commands, unsigned methods,
                    std::string help) -> OptionSpec& {
        t.emplace_back(name, field, commands, std::move(help));
        t.back().methods = methods;
        return t.back();
    };
    std::vector<std::string> methodWords;
    for (const auto& m : methods()) methodWords.push_back(m.name);
    add("method", LFRC_FIELD(method), kForRealize, 0,
        "the rewriting method, one of the methods (realize --help lists them, as lfrc.methods() does)")
        .shortName = 'm';
    t.back().choices = methodWords;
    add("normalize", LFRC_FIELD(normalize), kForRealize, 0,
        "normalize the parameters to [-1, 1] as the last step [Hecker, Lemma 2.8]; removes the constant block");
    add("normalize-first", LFRC_FIELD(normalizeFirst), kForRealize, 0,
        "substitute the normalized parameters symbolically before realizing (usually a higher order)");
    add("exact", LFRC_FIELD(exact), kForRealize, 0,
        "M in rationals: the form realized, normalized and n-D reduced in exact arithmetic (ranks decided "
        "exactly), and proved equal to the model on an exact grid (symbolic methods; descriptor systems in 1/s "
        "too)");
    add("allow-poles", LFRC_FIELD(allowPoles), kBoth, 0,
        "go on even when a denominator of the model vanishes in the parameter box (checked otherwise)");
    add("samples", LFRC_FIELD(verify.samples), kBoth, 0, "random points of the parameter box for the accuracy check")
        .range = {{1, kMostSamples}};
    add("seed", LFRC_FIELD(verify.seed), kBoth, 0, "seed of the random points").range = {{0, kNoLimit}};
    add("tolerance", LFRC_FIELD(verify.tolerance), kBoth, 0,
        "relative error above which the LFR has failed its check (exit status 3), in (0, 1)");
    add("max-order", LFRC_FIELD(maxOrder), kForRealize, 0, "refuse realizations above this order");
    add("order", LFRC_FIELD(ordering), kForRealize, kTakesOrder,
        "ordering of the parameters (nasa: the order of the blocks of P), e.g. V,m,Xcg (others follow)");
    add("minimize", LFRC_FIELD(minimize), kBoth, 0,
        "numerical minimization (after the normalization when asked): none, 1d (repeated 1-D), nasa1d (one 1-D sweep, "
        "Belcastro et al. 2.2.3), nd (exact n-D, structured Kalman decomposition), approx:TOL (per-block balanced "
        "truncation below TOL) or approx (the lowest order whose estimated worst error is within {max-error}); "
        "compare: its minimized column")
        .alias = "reduce";
    t.back().keyword = "reduce";
    add("max-error", LFRC_FIELD(approximationBudget), kBoth, 0,
        "with {minimize} approx:TOL: the relative error the approximation may have (default 100 TOL, at most 0.5), "
        "judged by sampling and local maximization; above it the LFR before the approximation is kept; with "
        "{minimize} approx: the budget of the lowest order searched");
    add("rank-tol", LFRC_FIELD(rankTolerance), kForRealize, 0, "relative rank tolerance of the exact minimization");
    add("tryhard", LFRC_FIELD(tryHard), kForRealize, kTakesTryHard,
        "search the method's choices (orderings of each entry's parameters, the 8 with the highest powers when "
        "there are more; splits of parameters and reciprocals; nasa: parameter orders; lht: tie-breaks) in "
        "parallel; Ctrl-C keeps the best so far");
    add("descriptor", LFRC_FIELD(descriptor), kBoth, 0,
        "descriptor (system) models: general (2.4.1, any E) or invertible (2.4.2: the passes see [N D] of the "
        "whole system); the integrator block 1/s comes first in Delta")
        .choices = {"general", "invertible"};
    add("coefficients", LFRC_FIELD(coefficients), kForRealize, kTakesCoefficients,
        "the coefficient functions c_i, comma-separated (default: the distinct monomials)");
    add("svd-tol", LFRC_FIELD(svdTolerance), kForRealize, 0,
        "rank of the SVD factorizations of the matrix decompositions, relative to the largest singular value");
    add("split", LFRC_FIELD(split), kForRealize, kTakesSplit,
        "the variable split, v side / u side, e.g. m,V/Xcg,Zcg (x^- puts the reciprocal of x on that side), or a "
        "chain of factors a/b/c,d; default: the best split of the parameters, {tryhard}: of parameters and "
        "reciprocals, and the chains");
    add("beam", LFRC_FIELD(beam), kForRealize, kTakesBeam,
        "the ETD's steps (affine factorizations, weighted sums) tried at each of its first " +
            std::to_string(reduce::kBeamDepth) +
            " decisions, each decomposed to the end, the smallest kept (1: "
            "the greedy step)");
    add("reduce-nodes", LFRC_FIELD(reduceNodes), kForRealize, 0,
        "symbolic methods: exact n-D reduction of the realization of every node of the form as it is built (kept "
        "where it agrees with the node in the box), before {minimize}");
    add("exhaustive", LFRC_FIELD(exhaustive), kForRealize, kTakesExhaustive,
        "every step at every node of the ETD, the least written order kept; a branch is cut when its order so far "
        "plus a lower bound of the rest cannot beat the best (after " +
            std::to_string(reduce::kExhaustiveNodeLimit) + " sub-matrices, the greedy step)");
    add("workers", LFRC_FIELD(search.workers), kBoth, 0,
        "worker processes of the searches (0: one per core, at most 4 per core)");
    add("time-limit", LFRC_FIELD(search.timeLimit), kBoth, 0,
        "seconds a search (try-hard, splits) may take; then it stops with the best so far");
    add("budget", LFRC_FIELD(search.budget), kBoth, 0,
        "candidates each try-hard search scores per group (per entry of the entry-wise searches), the most "
        "promising first, beyond those it always scores (a one-group search's first, best's plain starts); 0: "
        "all. Unlike {time-limit}, the same result on every run");
    add("quick", LFRC_FIELD(compare.quick), kForCompare, 0, "no try-hard searches");
    add("deep", LFRC_FIELD(compare.deep), kForCompare, 0,
        "the whole try-hard searches ({budget} 0): the deep search of best, every tie-break, split and ordering; can "
        "take minutes");
    add("linearize", LFRC_FIELD(compare.linearize), kForCompare, 0,
        "a nonlinear model: compare the LFRs of its Jacobian, every method by both routes of linearize (symbolic "
        "and lft)");
    add("objective", LFRC_FIELD(compare.objective), kForCompare, 0,
        "how the best row is chosen: order (the total), max-block (the largest block: balanced blocks), "
        "weights:V=2,gamma=1 (a weighted order; parameters not named weigh 1)");
    return t;
}

#undef LFRC_FIELD

}  // namespace

const std::vector<OptionSpec>& optionTable() {
    static const std::vector<OptionSpec> table = makeTable();
    return table;
}

const OptionSpec* findOption(const std::string& name) {
    for (const auto& spec : optionTable())
        if (name == spec.name || name == spec.keywordName() || (spec.alias && name == spec.alias)) return &spec;
    return nullptr;
}

template <>
Minimization fromWords<Minimization>(const std::string& words) {
    return Minimization(words);
}
template <>
DescriptorProcedure fromWords<DescriptorProcedure>(const std::string& words) {
    return descriptorProcedure(words);
}
std::string optionWords(const Minimization& minimization) { return minimization.words(); }
std::string optionWords(DescriptorProcedure procedure) {
    return procedure == DescriptorProcedure::General ? "general" : "invertible";
}

std::string OptionSpec::keywordName() const {
    if (keyword) return keyword;
    std::string out = name;
    std::replace(out.begin(), out.end(), '-', '_');
    return out;
}

std::string OptionSpec::fullHelp() const {
    return methods ? methodsTaking(static_cast<MethodOption>(methods)) + ": " + help : help;
}

namespace {
// An accessor only points into the object it is given: reading a const object through it changes
// nothing (the table's accessors are non-const so that the program and Python can set the field).
RealizeOptions& readOnly(const RealizeOptions& options) { return const_cast<RealizeOptions&>(options); }
}  // namespace

std::string OptionSpec::valueText(const RealizeOptions& options) const {
    return std::visit(
        [&](auto get) -> std::string {
            const auto& value = get(readOnly(options));
            using T = std::decay_t<decltype(value)>;
            if constexpr (std::is_same_v<T, bool>) return value ? "true" : "false";
            else if constexpr (std::is_same_v<T, double>) return cas::shortest(value);
            else if constexpr (std::is_same_v<T, std::string>) return value;
            else if constexpr (kWordOption<T>) return optionWords(value);
            else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
                std::string out;
                for (const auto& item : value) out += (out.empty() ? "" : ",") + item;
                return out;
            } else return std::to_string(value);
        },
        field);
}

std::string OptionSpec::rangeText() const {
    if (!range) return "";
    auto number = [](double x) {  // whole numbers in full: 1000000, not 1e+06
        return x == std::round(x) && std::abs(x) < 1e15 ? std::to_string(static_cast<long long>(x)) : cas::shortest(x);
    };
    if (std::isinf(range->second)) return "at least " + number(range->first);
    return number(range->first) + " to " + number(range->second);
}

bool OptionSpec::differs(const RealizeOptions& options, const RealizeOptions& defaults) const {
    return std::visit([&](auto get) { return get(readOnly(options)) != get(readOnly(defaults)); }, field);
}

}  // namespace lfrc::realize
