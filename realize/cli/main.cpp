// lfrc: symbolic parametric matrices to low-order LFRs. Stages: the command line is parsed into
// one Command, the command runs, and one policy turns every error into its message and exit status.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <functional>
#include <iostream>

#include "cas/error.hpp"
#include "cas/model.hpp"
#include "realize/check/bound.hpp"
#include "realize/cli/report.hpp"
#include "realize/driver/compare.hpp"
#include "realize/driver/pipeline.hpp"

namespace {
using namespace lfrc;

struct RealizeCommand {
    std::string modelPath, expression, parameterList;
    realize::RealizeOptions options;
    cli::ReportOptions report;
    bool json = false, noTiming = false;
    std::string ordering,
        coefficients;  // comma-separated lists; one argument each, so a model path after them stays a path
};

struct BoundCommand {
    std::string modelPath;
    bool json = false;
    std::uint64_t seed = 1;
};

struct CompareCommand {
    std::string modelPath;
    bool json = false, noTiming = false;
    realize::CompareOptions options;
};

std::vector<std::string> splitList(const std::string& text, char separator) {
    std::vector<std::string> items;
    std::stringstream list(text);
    for (std::string item; std::getline(list, item, separator);) items.push_back(item);
    return items;
}

// --parameters "m:100000:150000,V:70:90:80,d1": name[:min:max[:nominal]]
cas::Model modelOfExpression(const std::string& expression, const std::string& parameters) {
    cas::Model model("expression");
    model.origin = "--expression";
    for (const auto& item : splitList(parameters, ',')) {
        const auto fields = splitList(item, ':');
        auto number = [&](const std::string& text) {
            GiNaC::ex v = model.parse(text, "--parameters value");
            if (!GiNaC::is_a<GiNaC::numeric>(v)) throw InputError("--parameters: '" + text + "' is not a number");
            return GiNaC::ex_to<GiNaC::numeric>(v);
        };
        if (fields.size() == 1) {
            model.addParameter(fields[0]);
        } else if (fields.size() == 3 || fields.size() == 4) {
            const auto min = number(fields[1]), max = number(fields[2]);
            if (!(min < max))
                throw InputError("--parameters: parameter '" + fields[0] + "': min must be less than max");
            model.addParameter(fields[0], min, max, fields.size() == 4 ? number(fields[3]) : (min + max) / 2);
        } else {
            throw InputError("--parameters: '" + item + "' is not name or name:min:max[:nominal]");
        }
    }
    model.setMatrix({{expression}});
    return model;
}

std::string methodList() {
    std::string out = "Methods (--method):\n";
    for (const auto& m : realize::methods()) {
        std::string line = std::string("  ") + m.name;
        line.resize(12, ' ');
        out += line + m.summary + "\n";
    }
    return out;
}

// The accuracy check's options, the same in every command; values that would make it vacuous are refused.
void addVerifyOptions(CLI::App& app, realize::VerifyOptions& v) {
    app.add_option("--samples", v.samples, "random points of the parameter box for the accuracy check")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000000));
    app.add_option("--seed", v.seed, "seed of the random points")->capture_default_str()->check(CLI::NonNegativeNumber);
    app.add_option("--tolerance", v.tolerance,
                   "relative error above which the LFR has failed its check (exit status 3), in (0, 1)")
        ->capture_default_str();
}

void addSearchOptions(CLI::App& app, realize::SearchOptions& s) {
    app.add_option("--workers", s.workers, "worker processes of the searches (0: one per core, at most 4 per core)")
        ->capture_default_str();
    app.add_option("--time-limit", s.timeLimit,
                   "seconds a search (try-hard, splits) may take; then it stops with the best so far")
        ->capture_default_str();
}

void addRealizeOptions(CLI::App& app, RealizeCommand& c) {
    auto& o = c.options;
    o.method = realize::methods().front().name;
    app.add_option("model", c.modelPath, "model file (JSON model format, see README)");
    app.add_option("--expression,-e", c.expression, "realize one expression instead of a model file");
    app.add_option("--parameters,-p", c.parameterList,
                   "with --expression: parameters as name or name:min:max[:nominal], comma-separated");
    app.add_option("--method,-m", o.method, "rewriting method: " + realize::methodNames("|"))->capture_default_str();
    app.add_flag(
        "--normalize", o.normalize,
        "normalize the parameters to [-1, 1] as the last step [Hecker, Lemma 2.8]; removes the constant block");
    app.add_flag("--normalize-first", o.normalizeFirst,
                 "substitute the normalized parameters symbolically before realizing (usually a higher order)");
    app.add_flag("--json", c.json, "print one JSON object instead of the summary");
    app.add_flag("--allow-poles", o.allowPoles,
                 "realize even when a denominator of the model vanishes in the parameter box (checked otherwise)");
    addVerifyOptions(app, o.verify);
    app.add_option("--max-order", o.maxOrder, "refuse realizations above this order")->capture_default_str();
    app.add_flag("--show-form", c.report.showForm, "print the rewritten form that was realized");
    app.add_option(
        "--order", c.ordering,
        realize::methodsTaking(realize::kTakesOrder) +
            ": ordering of the parameters (nasa: the order of the blocks of P), e.g. --order V,m,Xcg (others follow)");
    app.add_option("--minimize,--reduce", o.minimize,
                   "numerical minimization (after --normalize when given): none, 1d (repeated 1-D), nasa1d (one 1-D "
                   "sweep, Belcastro et al. 2.2.3), nd (exact n-D, "
                   "structured Kalman decomposition) or approx:TOL (per-block balanced truncation below TOL)")
        ->capture_default_str();
    app.add_option("--max-error", o.approximationBudget,
                   "with --minimize approx:TOL: the relative error the approximation may have (default 100 TOL, at "
                   "most 0.5); above it the LFR before the approximation is kept");
    app.add_option("--rank-tol", o.rankTolerance, "relative rank tolerance of the exact minimization")
        ->capture_default_str();
    app.add_flag("--tryhard", o.tryHard,
                 realize::methodsTaking(realize::kTakesTryHard) +
                     ": search the method's choices (orderings of each entry's parameters, the 8 with the highest "
                     "powers when there are more; splits of parameters and reciprocals; nasa: parameter orders) in "
                     "parallel; Ctrl-C keeps "
                     "the best so far");
    app.add_option("--descriptor", o.descriptor,
                   "descriptor (system) models: general (2.4.1, any E) or invertible (2.4.2: the passes see [N D] "
                   "of the whole system); the integrator block 1/s comes first in Delta")
        ->capture_default_str();
    app.add_option("--coefficients", c.coefficients,
                   realize::methodsTaking(realize::kTakesCoefficients) +
                       ": the coefficient functions c_i, comma-separated (default: the distinct monomials)");
    app.add_option(
           "--svd-tol", o.svdTolerance,
           "rank of the SVD factorizations of the matrix decompositions, relative to the largest singular value")
        ->capture_default_str();
    app.add_option("--split", o.split,
                   realize::methodsTaking(realize::kTakesSplit) +
                       ": the variable split, v side / u side, e.g. m,V/Xcg,Zcg (x^- puts the reciprocal of x on "
                       "that side); default: the best split of the parameters, --tryhard: of parameters and "
                       "reciprocals");
    addSearchOptions(app, o.search);
    app.add_flag("--no-timing", c.noTiming, "omit the timing (seconds: null), so output is identical on every run");
    app.footer(methodList());
}

int runRealize(RealizeCommand& c) {
    c.report.timing = !c.noTiming;
    c.options.ordering = splitList(c.ordering, ',');
    c.options.coefficients = splitList(c.coefficients, ',');
    if (c.modelPath.empty() == c.expression.empty())
        throw InputError("give either a model file or --expression (with --parameters)");
    const cas::Model model =
        c.expression.empty() ? cas::readModelFile(c.modelPath) : modelOfExpression(c.expression, c.parameterList);
    const auto result = realize::realizeModel(model, c.options);
    if (c.json) std::cout << cli::resultJson(model, result, c.report).dump(2) << "\n";
    else std::cout << cli::resultText(model, result, c.report);
    if (!result.check.passed) {
        std::cerr << "lfrc: verification failed: " << result.check.failure << "\n";
        return kExitVerificationFailed;
    }
    return kExitSuccess;
}

int runBound(const BoundCommand& c) {
    const auto model = cas::readModelFile(c.modelPath);
    const auto bound = realize::orderBound(model, c.seed);
    if (c.json) std::cout << cli::boundJson(model, bound).dump(2) << "\n";
    else std::cout << cli::boundText(model, bound);
    return kExitSuccess;
}

int runCompare(const CompareCommand& c) {
    const auto model = cas::readModelFile(c.modelPath);
    const auto comparison = realize::compareMethods(model, c.options);
    if (c.json) std::cout << cli::comparisonJson(model, comparison, !c.noTiming).dump(2) << "\n";
    else std::cout << cli::comparisonText(model, comparison, !c.noTiming, c.options.minimize);
    if (comparison.interrupted) {
        std::cerr << "lfrc: interrupted: the rows after the interrupted one were not run\n";
        const bool anyRow = std::any_of(comparison.rows.begin(), comparison.rows.end(),
                                        [](const auto& row) { return row.result.has_value(); });
        if (!anyRow) return kExitInterrupted;
    }
    if (comparison.best < 0) {
        std::cerr << "lfrc: no method gave a verified LFR\n";
        return kExitVerificationFailed;
    }
    return kExitSuccess;
}

// The one error policy: typed errors give their own exit status, anything else is internal.
int guarded(const std::function<int()>& command) {
    try {
        return command();
    } catch (const Error& e) {
        std::cerr << "lfrc: error: " << e.what() << "\n";
        return e.exitStatus();
    } catch (const std::bad_alloc&) {
        std::cerr << "lfrc: error: out of memory\n";
        return kExitNumericalFailure;
    } catch (const std::exception& e) {
        std::cerr << "lfrc: internal error: " << e.what() << "\n";
        return kExitInternalError;
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "lfrc: turns symbolic parametric matrices into Linear Fractional Representations of low order.\n"
        "Convention: G(delta) = Fu(M, Delta) = D + C*Delta*(I - A*Delta)^-1*B, M = [A B; C D],\n"
        "Delta = diag(1/s, 1, delta_1 I, ..., delta_k I) (constant block `1` and integrator `1/s` only when "
        "present)."};
    app.set_version_flag("--version", std::string("lfrc ") + LFRC_VERSION);
    app.require_subcommand(1);
    app.footer(
        "Exit status: 0 success, 1 bad input, 2 bad command line, 3 verification failed (error above --tolerance), 4 "
        "numerical "
        "failure, 5 internal error.");

    RealizeCommand realizeCommand;
    auto* realizeApp = app.add_subcommand("realize", "realize one model as an LFR, verified against the model");
    addRealizeOptions(*realizeApp, realizeCommand);

    BoundCommand boundCommand;
    auto* boundApp = app.add_subcommand("bound", "lower bounds of the LFR order [Hecker, §3.6] and the simple bound");
    boundApp->add_option("model", boundCommand.modelPath, "model file")->required();
    boundApp->add_flag("--json", boundCommand.json, "print one JSON object (lower_bound, blocks, simple_bound)");
    boundApp->add_option("--seed", boundCommand.seed, "seed of the random points")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);

    CompareCommand compareCommand;
    auto* compareApp =
        app.add_subcommand("compare", "every method on one model side by side (order, minimized order, error, time)");
    compareApp->add_option("model", compareCommand.modelPath, "model file")->required();
    compareApp->add_flag("--quick", compareCommand.options.quick, "no try-hard searches");
    compareApp->add_flag("--json", compareCommand.json, "the same table as JSON");
    compareApp
        ->add_option("--minimize,--reduce", compareCommand.options.minimize,
                     "the minimized column: nd, 1d, approx:TOL or none")
        ->capture_default_str();
    addVerifyOptions(*compareApp, compareCommand.options.verify);
    compareApp->add_flag("--allow-poles", compareCommand.options.allowPoles,
                         "compare even when a denominator of the model vanishes in the parameter box");
    compareApp
        ->add_option("--descriptor", compareCommand.options.descriptor, "descriptor models: general or invertible")
        ->capture_default_str();
    addSearchOptions(*compareApp, compareCommand.options.search);
    compareApp->add_flag("--no-timing", compareCommand.noTiming, "omit the times, so output is identical on every run");
    compareApp->footer(methodList());

    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitCommandLine;
    }
    if (*compareApp) return guarded([&] { return runCompare(compareCommand); });
    if (*boundApp) return guarded([&] { return runBound(boundCommand); });
    return guarded([&] { return runRealize(realizeCommand); });
}
