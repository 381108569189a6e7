// lfrc: symbolic parametric matrices to low-order LFRs.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cas/error.hpp"
#include "cas/model.hpp"
#include "realize/bound.hpp"
#include "realize/pipeline.hpp"
#include "realize/report.hpp"

namespace {

constexpr int kExitInputError = 1;
constexpr int kExitToleranceExceeded = 3;

// --parameters "m:100000:150000,V:70:90:80,d1": name[:min:max[:nominal]]
lfrc::cas::Model modelOfExpression(const std::string& expression, const std::string& parameters) {
    lfrc::cas::Model model("expression");
    model.origin = "--expression";
    std::stringstream list(parameters);
    std::string item;
    while (std::getline(list, item, ',')) {
        std::vector<std::string> fields;
        std::stringstream parts(item);
        std::string field;
        while (std::getline(parts, field, ':')) fields.push_back(field);
        if (fields.size() == 1) model.addParameter(fields[0]);
        else if (fields.size() == 3 || fields.size() == 4) {
            auto number = [&](const std::string& text) {
                GiNaC::ex v = model.parse(text, "--parameters value");
                if (!GiNaC::is_a<GiNaC::numeric>(v)) throw lfrc::Error("--parameters: '" + text + "' is not a number");
                return GiNaC::ex_to<GiNaC::numeric>(v);
            };
            auto min = number(fields[1]), max = number(fields[2]);
            if (!(min < max)) throw lfrc::Error("--parameters: parameter '" + fields[0] + "': min must be less than max");
            model.addParameter(fields[0], min, max, fields.size() == 4 ? number(fields[3]) : (min + max) / 2);
        } else {
            throw lfrc::Error("--parameters: '" + item + "' is not name or name:min:max[:nominal]");
        }
    }
    model.setMatrix({{expression}});
    return model;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"lfrc: turns symbolic parametric matrices into Linear Fractional Representations of low order.\n"
                 "Convention: G(delta) = Fu(M, Delta) = D + C*Delta*(I - A*Delta)^-1*B, M = [A B; C D],\n"
                 "Delta = diag(1/s, 1, delta_1 I, ..., delta_k I) (constant block `1` and integrator `1/s` only when present)."};
    app.require_subcommand(1);

    auto* realize = app.add_subcommand("realize", "realize one model as an LFR, verified against the model");
    std::string modelPath, expression, parameterList;
    lfrc::RealizeOptions options;
    lfrc::ReportOptions report;
    bool json = false;
    double tolerance = -1;
    realize->add_option("model", modelPath, "model file (JSON model format, see README)");
    realize->add_option("--expression,-e", expression, "realize one expression instead of a model file");
    realize->add_option("--parameters,-p", parameterList,
                        "with --expression: parameters as name or name:min:max[:nominal], comma-separated");
    std::string methods;
    for (const auto& m : lfrc::methodNames()) methods += (methods.empty() ? "" : "|") + m;
    realize->add_option("--method,-m", options.method, "rewriting method: " + methods)->capture_default_str();
    realize->add_flag("--normalize", options.normalize,
                      "normalize the parameters to [-1, 1] as the last step (Lemma 2.8); removes the constant block");
    realize->add_flag("--normalize-first", options.normalizeFirst,
                      "substitute the normalized parameters symbolically before realizing (usually a higher order)");
    realize->add_flag("--json", json, "print one JSON object instead of the summary");
    realize->add_option("--samples", options.samples, "random points of the parameter box for the accuracy check")
        ->capture_default_str()->check(CLI::Range(1, 1000000));
    realize->add_option("--seed", options.seed, "seed of the random points")->capture_default_str();
    realize->add_option("--tolerance", tolerance, "exit with status 3 when the relative error exceeds this");
    realize->add_option("--max-order", options.maxOrder, "refuse realizations above this order")->capture_default_str();
    realize->add_flag("--show-form", report.showForm, "print the rewritten form that was realized");
    realize->add_option("--order", options.ordering,
                        "horner/parfrac/confrac: ordering of the parameters, e.g. --order V,m,Xcg (others follow)")
        ->delimiter(',');
    realize->add_option("--reduce", options.reduce,
                        "numerical order reduction (after --normalize when given): none, 1d (repeated 1-D), nd (exact "
                        "n-D, structured Kalman decomposition) or approx:TOL (per-block balanced truncation below TOL)")
        ->capture_default_str();
    realize->add_option("--rank-tol", options.rankTolerance, "relative rank tolerance of the exact reductions")
        ->capture_default_str();
    realize->add_flag("--tryhard", options.tryHard,
                      "horner/parfrac/confrac: search all orderings of each entry's parameters (the 8 with the highest "
                      "powers when there are more); vs_etd: all splits of parameters and reciprocals; in parallel, "
                      "Ctrl-C keeps the best so far");
    realize->add_option("--descriptor", options.descriptor,
                        "descriptor (system) models: general (2.4.1, any E) or invertible (2.4.2: the passes see [N D] "
                        "of the whole system); the integrator block 1/s comes first in Delta")
        ->capture_default_str();
    realize->add_option("--coefficients", options.coefficients,
                        "morton: the coefficient functions c_i, comma-separated (default: the distinct monomials)")
        ->delimiter(',');
    realize->add_option("--svd-tol", options.svdTolerance,
                        "morton/td/etd/vs_etd: rank of the SVD factorizations, relative to the largest singular value")
        ->capture_default_str();
    realize->add_option("--split", options.split,
                        "vs_etd: the variable split, v side / u side, e.g. m,V/Xcg,Zcg (x^- puts the reciprocal of x on "
                        "that side); default: the best split of the parameters, --tryhard: of parameters and reciprocals");
    realize->add_option("--workers", options.tryHardOptions.workers, "worker processes of --tryhard (0: one per core)")
        ->capture_default_str();
    bool noTiming = false;
    realize->add_flag("--no-timing", noTiming, "omit the timing (seconds: null), so output is identical on every run");

    auto* bound = app.add_subcommand("bound", "lower bounds of the LFR order (section 3.6) and the simple bound");
    std::string boundPath;
    bool boundJson = false;
    std::uint64_t boundSeed = 1;
    bound->add_option("model", boundPath, "model file")->required();
    bound->add_flag("--json", boundJson, "print one JSON object (lower_bound, blocks, simple_bound)");
    bound->add_option("--seed", boundSeed, "seed of the random points")->capture_default_str();

    auto* compare = app.add_subcommand("compare", "every method on one model side by side (order, n-D reduced order, error, time)");
    std::string comparePath;
    bool compareJson = false, compareNoTiming = false;
    lfrc::CompareOptions compareOptions;
    compare->add_option("model", comparePath, "model file")->required();
    compare->add_flag("--quick", compareOptions.quick, "no try-hard searches");
    compare->add_flag("--json", compareJson, "the same table as JSON");
    compare->add_option("--reduce", compareOptions.reduce, "the reduced column: nd, 1d, approx:TOL or none")->capture_default_str();
    compare->add_option("--samples", compareOptions.samples, "random points of each accuracy check")->capture_default_str();
    compare->add_option("--descriptor", compareOptions.descriptor, "descriptor models: general or invertible")->capture_default_str();
    compare->add_option("--workers", compareOptions.tryHard.workers, "worker processes of the try-hard searches")->capture_default_str();
    compare->add_flag("--no-timing", compareNoTiming, "omit the times, so output is identical on every run");

    CLI11_PARSE(app, argc, argv);
    if (*compare) {
        try {
            auto model = lfrc::cas::readModelFile(comparePath);
            auto comparison = lfrc::compareMethods(model, compareOptions);
            if (compareJson) std::cout << lfrc::comparisonJson(model, comparison, !compareNoTiming).dump(2) << "\n";
            else std::cout << lfrc::comparisonText(model, comparison, !compareNoTiming, compareOptions.reduce);
        } catch (const std::exception& e) {
            std::cerr << "lfrc: error: " << e.what() << "\n";
            return kExitInputError;
        }
        return 0;
    }
    if (*bound) {
        try {
            auto model = lfrc::cas::readModelFile(boundPath);
            auto b = lfrc::orderBound(model, boundSeed);
            if (boundJson) std::cout << lfrc::boundJson(model, b).dump(2) << "\n";
            else std::cout << lfrc::boundText(model, b);
        } catch (const std::exception& e) {
            std::cerr << "lfrc: error: " << e.what() << "\n";
            return kExitInputError;
        }
        return 0;
    }
    report.timing = !noTiming;
    try {
        if (modelPath.empty() == expression.empty())
            throw lfrc::Error("give either a model file or --expression (with --parameters)");
        lfrc::cas::Model model = expression.empty() ? lfrc::cas::readModelFile(modelPath)
                                                    : modelOfExpression(expression, parameterList);
        auto result = lfrc::realizeModel(model, options);
        if (json) std::cout << lfrc::resultJson(model, result, report).dump(2) << "\n";
        else std::cout << lfrc::resultText(model, result, report);
        if (tolerance >= 0 && !(result.check.maxRelativeError <= tolerance)) {
            std::cerr << "lfrc: relative error " << lfrc::formatError(result.check.maxRelativeError)
                      << " exceeds the tolerance " << lfrc::formatError(tolerance) << "\n";
            return kExitToleranceExceeded;
        }
    } catch (const lfrc::Error& e) {
        std::cerr << "lfrc: error: " << e.what() << "\n";
        return kExitInputError;
    } catch (const std::exception& e) {
        std::cerr << "lfrc: error: " << e.what() << "\n";
        return kExitInputError;
    }
    return 0;
}
