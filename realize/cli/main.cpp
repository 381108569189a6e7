// lfrc: symbolic parametric matrices to low-order LFRs. Stages: the command line is parsed into
// one Command, the command runs, and one policy turns every error into its message and exit status.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <type_traits>
#include <variant>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/cas/interconnection.hpp"
#include "lfrc/cas/model.hpp"
#include "lfrc/cas/suggest.hpp"
#include "lfrc/cas/workers.hpp"
#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/cli/distributed.hpp"
#include "lfrc/realize/draw/draw.hpp"
#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/realize/driver/linearize.hpp"
#include "lfrc/realize/driver/options.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/export/blocks.hpp"
#include "lfrc/realize/export/export.hpp"
#include "lfrc/realize/export/output_file.hpp"
#include "lfrc/realize/report/report.hpp"

namespace {
using namespace lfrc;

// Where a result goes besides standard output: -o files (format from the extension or --format).
struct OutputOptions {
    std::vector<std::string> files;
    std::string format;
};

// How the model file is read: --substitute and --expand, comma-separated names.
struct ReadCommand {
    std::string substitute, expand;
    cas::ReadOptions options() const;
};

struct RealizeCommand {
    std::string modelPath, expression, parameterList;
    ReadCommand read;
    realize::RealizeOptions options;
    report::ReportOptions report;
    OutputOptions output;
    std::string tree;
    bool json = false, noTiming = false, printMatrix = false;
    bool primary = true;  // under mpirun: the rank that prints and writes files
};

struct BoundCommand {
    std::string modelPath;
    bool json = false;
    std::uint64_t seed = 1;
};

struct CompareCommand {
    std::string modelPath;
    ReadCommand read;
    bool json = false, noTiming = false;
    realize::RealizeOptions options = realize::compareDefaults();
    OutputOptions output;  // the best row's LFR
    std::string plot, tree;
};

struct MetricsCommand {
    std::string modelPath, by = "none";
    bool json = false;
};

struct LinearizeCommand {
    RealizeCommand realize;  // the model and how each LFR is realized
    std::string route = "symbolic", at;
    bool showJacobian = false;
};

struct EvalCommand {
    std::string modelPath, lfrPath, at, s;
    RealizeCommand realize;  // the LFR realized here when no --lfr is given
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
        auto number = [&](const std::string& text) { return model.parseNumber(text, "--parameters value"); };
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

cas::ReadOptions ReadCommand::options() const { return {splitList(substitute, ','), splitList(expand, ',')}; }

void addReadOptions(CLI::App& app, ReadCommand& r) {
    app.add_option(
        "--substitute", r.substitute,
        "realize these definitions (comma-separated) as LFTs of their own and substitute them [Marcos et al., "
        "Lemma 2] instead of expanding them");
    app.add_option("--expand", r.expand,
                   "expand these substitutions (comma-separated, or all) where they are used instead of substituting");
}

std::string methodList(const std::string& heading = "Methods (--method):") {
    std::string out = heading + "\n";
    std::size_t width = 0;
    for (const auto& m : realize::methods()) width = std::max(width, std::strlen(m.name));
    for (const auto& m : realize::methods()) {
        std::string line = std::string("  ") + m.name;
        line.resize(width + 4, ' ');  // the longest name and two spaces
        out += line + m.summary + "\n";
    }
    return out;
}

// The options table's entries of one command (realize::OptionCommand), bound to the command's options.
void addTableOptions(CLI::App& app, realize::RealizeOptions& options, unsigned command) {
    for (const auto& spec : realize::optionTable()) {
        if (!(spec.commands & command)) continue;
        std::string names = std::string("--") + spec.name;
        if (spec.alias) names += std::string(",--") + spec.alias;
        if (spec.shortName) names += std::string(",-") + spec.shortName;
        std::string help = report::commandLineText(spec.fullHelp());
        if (!spec.choices.empty() && spec.choices.size() <= 3) {
            help += " (";
            for (const auto& word : spec.choices) help += (&word == &spec.choices.front() ? "" : "|") + word;
            help += ")";
        }
        std::visit(
            [&](auto get) {
                auto& value = get(options);
                using T = std::decay_t<decltype(value)>;
                if constexpr (std::is_same_v<T, bool>) {
                    app.add_flag(names, value, help);
                } else if constexpr (realize::kWordOption<T>) {
                    // Parsed as it is read: a word the option does not take is a bad command line.
                    app.add_option_function<std::string>(
                           names,
                           [&value](const std::string& text) {
                               try {
                                   value = realize::fromWords<T>(text);
                               } catch (const OptionError& e) {
                                   throw CLI::ValidationError(report::commandLineText(e.text()));
                               }
                           },
                           help)
                        ->default_str(realize::optionWords(value));
                } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
                    // One argument, comma-separated: a model path after it stays a path.
                    app.add_option_function<std::string>(
                        names, [&value](const std::string& text) { value = splitList(text, ','); }, help);
                } else {
                    auto* option = app.add_option(names, value, help)->capture_default_str();
                    if (spec.range)
                        option->check(CLI::Validator(
                            [&spec](std::string& text) -> std::string {
                                double number = 0;
                                const bool read = CLI::detail::lexical_cast(text, number);
                                if (read && spec.range->first <= number && number <= spec.range->second) return "";
                                return "must be " + spec.rangeText() + ", not " + text;
                            },
                            ""));
                }
            },
            spec.field);
    }
}

void addOutputOptions(CLI::App& app, OutputOptions& o, const std::string& what) {
    app.add_option("--output,-o", o.files,
                   "write " + what +
                       " to FILE, by its extension: .json (as --json), .m (a MATLAB/Octave function named as the "
                       "file), .mat (MAT-file v5); "
                       "repeatable");
    app.add_option("--format", o.format, "the format of every --output file: json, m, mat or mat73 (MAT-file v7.3)");
}

void addRealizeOptions(CLI::App& app, RealizeCommand& c) {
    auto& o = c.options;
    app.add_option("model", c.modelPath, "model file (JSON model format, see README)");
    app.add_option("--expression,-e", c.expression, "realize one expression instead of a model file");
    app.add_option("--parameters,-p", c.parameterList,
                   "with --expression: parameters as name or name:min:max[:nominal], comma-separated");
    addReadOptions(app, c.read);
    app.add_flag("--json", c.json, "print one JSON object instead of the summary");
    addTableOptions(app, o, realize::kForRealize);
    app.footer(methodList());
}

// What realize and linearize write and print of their LFR (eval prints values only, and takes none).
void addResultOptions(CLI::App& app, RealizeCommand& c) {
    app.add_flag("--show-form", c.report.showForm, "print the rewritten form that was realized");
    app.add_flag("--no-timing", c.noTiming, "omit the timing (seconds: null), so output is identical on every run");
    addOutputOptions(app, c.output, "the LFR");
    app.add_option("--tree", c.tree,
                   "draw the rewritten form as a tree, each node with its order per parameter (Graphviz): FILE.svg, "
                   ".png, .pdf or .dot");
    app.add_flag("--print-matrix", c.printMatrix, "print M with the block of each row and column");
}

// Every --output file of a result; the list of what was written.
std::vector<std::string> writeOutputs(const cas::Model& model, const realize::RealizeResult& result,
                                      const std::string& method, const OutputOptions& output,
                                      const realize::VerifyOptions& verify, const report::ReportOptions& report) {
    std::vector<std::string> written;
    for (const auto& path : output.files) {
        const auto format = realize::exportFormat(path, output.format);
        const auto exported = [&] {
            auto e = realize::exportedLfr(model, result.lfr, result.normalized, method, result.check.maxRelativeError,
                                          verify);
            e.proof = result.proof;
            return e;
        };
        switch (format) {
            case realize::ExportFormat::Json:
                realize::writeFileAtomically(path, report::jsonText(report::resultJson(model, result, report)) + "\n");
                written.push_back(path + " (JSON)");
                break;
            case realize::ExportFormat::Matlab: {
                const std::string function = realize::matlabFunctionName(path);
                realize::writeFileAtomically(path, realize::matlabFunction(exported(), function));
                written.push_back(path + " (MATLAB/Octave function " + function + ")");
                break;
            }
            case realize::ExportFormat::Mat5:
            case realize::ExportFormat::Mat73:
                realize::writeMatFile(path, exported(), format);
                written.push_back(path +
                                  (format == realize::ExportFormat::Mat5 ? " (MAT-file v5)" : " (MAT-file v7.3)"));
                break;
        }
    }
    return written;
}

// The files a command writes, as (option, path), for checkDistinctOutputs.
std::vector<std::pair<std::string, std::string>> outputPaths(
    const OutputOptions& output, const std::vector<std::pair<std::string, std::string>>& pictures) {
    std::vector<std::pair<std::string, std::string>> paths;
    for (const auto& path : output.files) paths.push_back({"--output", path});
    paths.insert(paths.end(), pictures.begin(), pictures.end());
    return paths;
}

// A run whose LFR failed its check writes no file: an old file of that name is kept.
const char* const kNothingWritten = "; no file was written";

cas::Model commandModel(const RealizeCommand& c) {
    if (c.modelPath.empty() == c.expression.empty())
        throw InputError("give either a model file or --expression (with --parameters)");
    if (!c.expression.empty() && !(c.read.substitute.empty() && c.read.expand.empty()))
        throw InputError("--substitute and --expand apply to model files, not to --expression");
    return c.expression.empty() ? cas::readModelFile(c.modelPath, c.read.options())
                                : modelOfExpression(c.expression, c.parameterList);
}

void prepare(RealizeCommand& c) {
    c.report.timing = !c.noTiming;
    for (const auto& path : c.output.files) realize::exportFormat(path, c.output.format);  // refused before the work
    realize::checkDistinctOutputs(outputPaths(c.output, {{"--tree", c.tree}}));
}

// `lfrc realize` of an interconnection file: its parts realized by the options, connected,
// minimized and checked; written as JSON, a .m function or a MAT-file.
int runInterconnection(const RealizeCommand& c, const cas::Interconnection& x) {
    if (!c.tree.empty() || c.printMatrix || c.options.exact || c.report.showForm)
        throw InputError("an interconnection takes no --tree, --print-matrix, --exact or --show-form");
    const auto result = realize::realizeInterconnection(x, c.options);
    if (!c.primary) return result.check.passed ? kExitSuccess : kExitVerificationFailed;
    const std::string json = report::jsonText(report::interconnectionJson(x, result, c.report));
    std::vector<std::string> written;
    for (const auto& path : c.output.files) {
        if (!result.check.passed) break;
        const auto format = realize::exportFormat(path, c.output.format);
        if (format == realize::ExportFormat::Json) {
            realize::writeFileAtomically(path, json + "\n");
            written.push_back(path + " (JSON)");
        } else if (format == realize::ExportFormat::Matlab) {
            const std::string function = realize::matlabFunctionName(path);
            realize::writeFileAtomically(path,
                                         realize::matlabSystemFunction(x.name, result.system, result.check, function));
            written.push_back(path + " (MATLAB/Octave function " + function + ")");
        } else {
            realize::writeSystemMatFile(path, x.name, result.system, result.check, format);
            written.push_back(path + (format == realize::ExportFormat::Mat5 ? " (MAT-file v5)" : " (MAT-file v7.3)"));
        }
    }
    if (c.json) std::cout << json << "\n";
    else {
        std::cout << report::interconnectionText(x, result, c.report);
        for (const auto& w : written) std::cout << "written   " << w << "\n";
    }
    if (!result.check.passed) {
        std::cerr << "lfrc: verification failed: " << result.check.failure
                  << (c.output.files.empty() ? "" : kNothingWritten) << "\n";
        return kExitVerificationFailed;
    }
    return kExitSuccess;
}

int runRealize(RealizeCommand& c) {
    prepare(c);
    if (!c.modelPath.empty() && c.expression.empty()) {
        auto read = cas::readModelOrInterconnection(c.modelPath, c.read.options());
        if (auto* x = std::get_if<cas::Interconnection>(&read)) return runInterconnection(c, *x);
    }
    const cas::Model model = commandModel(c);
    const auto result = realize::realizeModel(model, c.options);
    if (!c.primary) return result.check.passed ? kExitSuccess : kExitVerificationFailed;
    const bool writes = result.check.passed;
    if (!c.tree.empty() && writes) {
        if (!result.form)
            throw InputError("--tree: the method " + result.method + " hands on no rewritten form (it is numerical)");
        realize::drawFormTree(*result.form, model, result.method, c.tree);
    }
    const auto written = writes ? writeOutputs(model, result, result.method, c.output, c.options.verify, c.report)
                                : std::vector<std::string>{};
    if (c.json) {
        std::cout << report::jsonText(report::resultJson(model, result, c.report)) << "\n";
    } else {
        std::cout << report::resultText(model, result, c.report);
        for (const auto& w : written) std::cout << "written   " << w << "\n";
        if (!c.tree.empty() && writes) std::cout << "written   " << c.tree << " (the form as a tree)\n";
        if (c.printMatrix) std::cout << report::matrixText(model, result.lfr);
    }
    if (!result.check.passed) {
        const bool asked = !c.output.files.empty() || !c.tree.empty();
        std::cerr << "lfrc: verification failed: " << result.check.failure << (asked ? kNothingWritten : "") << "\n";
        return kExitVerificationFailed;
    }
    return kExitSuccess;
}

int runBound(const BoundCommand& c) {
    const auto model = cas::readModelFile(c.modelPath);
    const auto bound = realize::orderBound(model, c.seed);
    if (c.json) std::cout << report::jsonText(report::boundJson(model, bound)) << "\n";
    else std::cout << report::boundText(model, bound);
    return kExitSuccess;
}

int runCompare(const CompareCommand& c) {
    for (const auto& path : c.output.files) realize::exportFormat(path, c.output.format);  // refused before the work
    realize::checkDistinctOutputs(outputPaths(c.output, {{"--tree", c.tree}, {"--plot", c.plot}}));
    const auto model = cas::readModelFile(c.modelPath, c.read.options());
    const auto comparison = realize::compareMethods(model, c.options);
    const cas::Model& compared = comparison.compared(model);
    std::vector<std::string> written;
    if (comparison.best >= 0) {
        const auto& best = comparison.rows[comparison.best];
        report::ReportOptions report;
        report.timing = !c.noTiming;
        for (const auto& w : writeOutputs(compared, *best.result, best.label(), c.output, c.options.verify, report))
            written.push_back(w + ": the best row");
        if (!c.tree.empty()) {
            // The row carries its form (result_text.hpp): nothing is realized again.
            if (best.result->form) {
                realize::drawFormTree(*best.result->form, compared, best.label(), c.tree);
                written.push_back(c.tree + ": the best row's rewritten form as a tree");
            } else {
                std::cerr << "lfrc: --tree: the best row " << best.label()
                          << " hands on no rewritten form (numerical, or M_bar of Lemma 1); no tree drawn\n";
            }
        }
    }
    if (!c.plot.empty()) {
        realize::plotComparison(comparison, model, c.plot);
        written.push_back(c.plot + ": the orders as bars");
    }
    if (c.json) {
        std::cout << report::jsonText(report::comparisonJson(model, comparison, !c.noTiming)) << "\n";
    } else {
        std::cout << report::comparisonText(model, comparison, !c.noTiming, c.options.minimize.words());
        for (const auto& w : written) std::cout << "written " << w << "\n";
    }
    if (comparison.interrupted) {
        std::cerr << "lfrc: interrupted: the rows not started were not run\n";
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

// --at m=120000,V=80 or cA=4,q=4/7: the names and their exact values, as given.
std::vector<std::pair<std::string, GiNaC::numeric>> assignments(const cas::Model& model, const std::string& at) {
    std::vector<std::pair<std::string, GiNaC::numeric>> out;
    for (const auto& item : splitList(at, ',')) {
        const auto equals = item.find('=');
        if (equals == std::string::npos) throw InputError("--at: '" + item + "' is not name=value");
        const std::string name = item.substr(0, equals);
        if (std::any_of(out.begin(), out.end(), [&](const auto& given) { return given.first == name; }))
            throw InputError("--at: '" + name + "' is given more than once in '" + at + "'");
        out.emplace_back(name, model.parseNumber(item.substr(equals + 1), "--at value of " + name));
    }
    return out;
}

// --at m=120000,V=80: one value per parameter, the nominal value for those not given.
std::vector<long double> pointOf(const cas::Model& model, const std::string& at, std::vector<std::string>& notes) {
    std::vector<long double> values;
    std::vector<bool> given(model.parameters().size(), false);
    for (const auto& p : model.parameters()) values.push_back(p.nominal.to_double());
    for (const auto& [name, value] : assignments(model, at)) {
        const int index = model.parameterIndex(name);
        if (index < 0) throw InputError("--at: '" + name + "' is not a parameter of the model " + model.name());
        const auto& p = model.parameters()[index];
        if (value < p.min || value > p.max) notes.push_back(name + " is outside its range");
        values[index] = value.to_double();
        given[index] = true;
    }
    std::string nominal;
    long count = 0;
    for (std::size_t i = 0; i < given.size(); ++i)
        if (!given[i]) nominal += (count++ ? ", " : "") + model.parameters()[i].name;
    if (count) notes.push_back(nominal + (count == 1 ? " at its nominal value" : " at their nominal values"));
    return values;
}

// --s 0.5j, 2, 1+2j, -3.5j, j: a real part and an imaginary part ending in j (or i).
std::complex<double> laplaceOf(const std::string& given) {
    std::string text;
    for (char ch : given)
        if (!std::isspace(static_cast<unsigned char>(ch))) text += ch;
    const auto bad = [&] { return InputError("--s: '" + given + "' is not a number like 2, 0.5j or 1+2j"); };
    auto real = [&](const std::string& t) {
        std::size_t used = 0;
        double x = 0;
        try {
            x = std::stod(t, &used);
        } catch (const std::exception&) {
            throw bad();
        }
        if (used != t.size() || !std::isfinite(x)) throw bad();
        return x;
    };
    std::complex<double> s;
    if (!text.empty() && (text.back() == 'j' || text.back() == 'i')) {
        text.pop_back();
        // The sign that starts the imaginary part: the last + or - not at the start nor after an exponent's e.
        std::size_t split = 0;
        for (std::size_t k = 1; k < text.size(); ++k)
            if ((text[k] == '+' || text[k] == '-') && text[k - 1] != 'e' && text[k - 1] != 'E') split = k;
        const std::string re = text.substr(0, split), im = text.substr(split);
        const double imaginary = im.empty() || im == "+" ? 1 : im == "-" ? -1 : real(im);
        s = {re.empty() ? 0 : real(re), imaginary};
    } else {
        s = real(text);
    }
    if (s == 0.0) throw InputError("--s: s = 0 is a pole of the integrator block 1/s");
    return s;
}

int runEval(EvalCommand& c) {
    prepare(c.realize);
    const cas::Model model = commandModel(c.realize);
    std::vector<std::string> notes;
    const auto values = pointOf(model, c.at, notes);
    const bool dynamic = !model.hasMatrix();
    if (dynamic && c.s.empty()) throw InputError("--s: a descriptor model is evaluated at a Laplace variable s");
    if (!dynamic && !c.s.empty()) throw InputError("--s: the model " + model.name() + " has no Laplace variable");
    const std::complex<double> inverseS = dynamic ? 1.0 / laplaceOf(c.s) : 0.0;
    report::LoadedLfr loaded;
    if (!c.lfrPath.empty()) {
        loaded = report::readLfrFile(c.lfrPath, model);
        for (std::size_t p = 0; p < values.size(); ++p)
            if (const auto& range = loaded.ranges[p];
                range && !(range->first <= values[p] && values[p] <= range->second))
                notes.push_back(model.parameters()[p].name + " = " + cas::shortest(static_cast<double>(values[p])) +
                                " lies outside the range [" + cas::shortest(range->first) + ", " +
                                cas::shortest(range->second) + "] the LFR was made for");
    } else {
        const auto result = realize::realizeModel(model, c.realize.options);
        loaded = {result.lfr, result.normalized, result.method, realize::coordinateMaps(model, result.normalized), {}};
    }
    const Eigen::MatrixXcd G = realize::modelReference(model)(values, inverseS);
    const Eigen::MatrixXcd F =
        realize::evaluateAtValues(loaded.lfr, loaded.maps, std::vector<double>(values.begin(), values.end()),
                                  dynamic ? std::optional<std::complex<double>>(laplaceOf(c.s)) : std::nullopt);
    if (c.realize.json)
        std::cout << report::jsonText(report::evaluationJson(model, values, inverseS, G, F, loaded, notes)) << "\n";
    else std::cout << report::evaluationText(model, values, inverseS, G, F, loaded, notes);
    return kExitSuccess;
}

int runLinearize(LinearizeCommand& c) {
    prepare(c.realize);
    const cas::Model model = commandModel(c.realize);
    std::vector<realize::LinearizationRoute> routes;
    if (c.route == "both") routes = {realize::LinearizationRoute::Symbolic, realize::LinearizationRoute::Lft};
    else routes = {realize::parseRoute(c.route)};
    if (routes.size() > 1 && (!c.realize.output.files.empty() || !c.realize.tree.empty()))
        throw InputError("--output and --tree take one route: give --route symbolic or --route lft");
    const auto fixed = assignments(model, c.at);
    std::vector<realize::LinearizeResult> results;
    for (auto route : routes) results.push_back(realize::linearizeModel(model, route, fixed, c.realize.options));
    nlohmann::ordered_json json = nlohmann::ordered_json::array();
    bool passed = true;
    for (const auto& r : results) {
        const cas::Model& jacobian = r.linearization.model;
        passed &= r.result.check.passed;
        const bool writes = r.result.check.passed;
        if (!c.realize.tree.empty() && writes) {
            if (!r.result.form)
                throw InputError("--tree: the lft route assembles M_bar of Lemma 1 and hands on no rewritten form");
            realize::drawFormTree(*r.result.form, jacobian, r.result.method, c.realize.tree);
        }
        const auto written = writes ? writeOutputs(jacobian, r.result, r.result.method, c.realize.output,
                                                   c.realize.options.verify, c.realize.report)
                                    : std::vector<std::string>{};
        if (c.realize.json) {
            json.push_back(report::linearizationJson(model, r, c.realize.report));
            continue;
        }
        std::cout << report::linearizationText(model, r, c.showJacobian)
                  << report::resultText(jacobian, r.result, c.realize.report);
        for (const auto& w : written) std::cout << "written   " << w << "\n";
        if (!c.realize.tree.empty() && writes) std::cout << "written   " << c.realize.tree << " (the form as a tree)\n";
        if (c.realize.printMatrix) std::cout << report::matrixText(jacobian, r.result.lfr);
        if (&r != &results.back()) std::cout << "\n";
    }
    if (c.realize.json) std::cout << report::jsonText(results.size() == 1 ? json[0] : json) << "\n";
    if (!passed) {
        const bool asked = !c.realize.output.files.empty() || !c.realize.tree.empty();
        std::cerr << "lfrc: verification failed" << (asked ? kNothingWritten : "") << "\n";
        return kExitVerificationFailed;
    }
    return kExitSuccess;
}

// The one error policy: typed errors give their own exit status, anything else is internal.
int guarded(const std::function<int()>& command) {
    try {
        return command();
    } catch (const OptionError& e) {
        std::cerr << "lfrc: error: " << report::commandLineText(e.text()) << "\n";
        return e.exitStatus();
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

// "Did you mean" for a mistyped command or option: CLI11 says only what it did not expect.
void suggestCorrections(CLI::App& app, int argc, char** argv) {
    if (argc < 2) return;
    const std::string first = argv[1];
    std::vector<std::string> commands;
    CLI::App* command = nullptr;
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        commands.push_back(sub->get_name());
        if (sub->get_name() == first) command = sub;
    }
    if (!command) {
        if (first.rfind('-', 0) != 0)
            if (const std::string hint = cas::didYouMean(first, commands); !hint.empty())
                std::cerr << "lfrc: '" << first << "' is not a command" << hint << "\n";
        return;
    }
    std::vector<std::string> options;
    for (const CLI::Option* option : command->get_options())
        for (const auto& name : option->get_lnames()) options.push_back("--" + name);
    for (int k = 2; k < argc; ++k) {
        std::string argument = argv[k];
        if (argument.rfind("--", 0) != 0) continue;
        argument = argument.substr(0, argument.find('='));
        if (std::find(options.begin(), options.end(), argument) != options.end()) continue;
        if (const std::string hint = cas::didYouMean(argument, options); !hint.empty())
            std::cerr << "lfrc: " << first << " has no option '" << argument << "'" << hint << "\n";
    }
}

}  // namespace

int main(int argc, char** argv) {
    lfrc::cas::tuneProgramForWorkers();
    CLI::App app{
        "lfrc: turns symbolic parametric matrices into Linear Fractional Representations of low order.\n"
        "Convention: G(delta) = Fu(M, Delta) = D + C*Delta*(I - A*Delta)^-1*B, M = [A B; C D],\n"
        "Delta = diag(1/s, 1, delta_1 I, ..., delta_k I) (constant block `1` and integrator `1/s` only when "
        "present)."};
    app.set_version_flag("--version", std::string("lfrc ") + LFRC_VERSION + cli::buildFeatures());
    app.require_subcommand(1);
    app.footer(
        "Exit status: 0 success, 1 bad input, 2 bad command line, 3 verification failed (error above --tolerance), 4 "
        "numerical failure, 5 internal error, 130 interrupted before any result.");

    RealizeCommand realizeCommand;
    auto* realizeApp = app.add_subcommand("realize", "realize one model as an LFR, verified against the model");
    addRealizeOptions(*realizeApp, realizeCommand);
    addResultOptions(*realizeApp, realizeCommand);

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
    addReadOptions(*compareApp, compareCommand.read);
    compareApp->add_flag("--json", compareCommand.json, "the same table as JSON");
    addTableOptions(*compareApp, compareCommand.options, realize::kForCompare);
    compareApp->get_option("--deep")->excludes(compareApp->get_option("--budget"));
    compareApp->add_flag("--no-timing", compareCommand.noTiming, "omit the times, so output is identical on every run");
    addOutputOptions(*compareApp, compareCommand.output, "the best row's LFR (normalized, minimized)");
    compareApp->add_option(
        "--plot", compareCommand.plot,
        "draw the orders as bars, stacked by parameter, with the lower bound: FILE.svg, .png or .pdf");
    compareApp->add_option("--tree", compareCommand.tree,
                           "draw the best row's rewritten form as a tree (Graphviz): FILE.svg, .png, .pdf or .dot");
    compareApp->footer(methodList("Methods (compare runs every one, a row each):"));

    MetricsCommand metricsCommand;
    auto* metricsApp = app.add_subcommand(
        "metrics",
        "the Logic-Horner-Tree metrics sigma, fac, red, red_pos [Marcos et al., §2.1] and the decomposition list");
    metricsApp->add_option("model", metricsCommand.modelPath, "model file (a Laurent polynomial matrix)")->required();
    metricsApp->add_flag("--json", metricsCommand.json, "print one JSON object (variables, lines, decomposition_list)");
    metricsApp
        ->add_option("--by", metricsCommand.by,
                     "also list the metrics of every row, column, entry, or all of them (none: the summary)")
        ->check(CLI::IsMember({"none", "row", "column", "entry", "all"}));

    LinearizeCommand linearizeCommand;
    auto* linearizeApp = app.add_subcommand(
        "linearize",
        "an LFR of the Jacobian [A B; C D] of a nonlinear model at a general equilibrium [Marcos et al., Lemma 1]");
    addRealizeOptions(*linearizeApp, linearizeCommand.realize);
    addResultOptions(*linearizeApp, linearizeCommand.realize);
    linearizeApp
        ->add_option("--route", linearizeCommand.route,
                     "symbolic (GiNaC's exact Jacobian, then the method), lft (the nonlinear LFT of Eq. (11), the "
                     "derivative of its Delta part, M_bar of Lemma 1) or both")
        ->capture_default_str()
        ->check(CLI::IsMember({"symbolic", "lft", "both"}));
    linearizeApp->add_option("--at", linearizeCommand.at,
                             "fix states or inputs at the equilibrium, e.g. cA=4,q=4/7 (the others stay symbolic, "
                             "as the parameters cA_eq, ...)");
    linearizeApp->add_flag("--show-jacobian", linearizeCommand.showJacobian, "print the exact Jacobian, row by row");

    EvalCommand evalCommand;
    auto* evalApp = app.add_subcommand(
        "eval", "the model and its LFR at one point, side by side (the LFR from --lfr FILE.json or realized here)");
    addRealizeOptions(*evalApp, evalCommand.realize);
    evalApp
        ->add_option("--at", evalCommand.at,
                     "parameter values, e.g. m=120000,V=80 (parameters not given: their nominal value)")
        ->required();
    evalApp->add_option("--s", evalCommand.s, "descriptor models: the Laplace variable, e.g. 0.5j, 2 or 1+2j");
    evalApp->add_option("--lfr", evalCommand.lfrPath, "an LFR written by realize --json or -o FILE.json");

    // Under mpirun the ranks share realize's searches; the other commands run on rank 0 alone.
    std::unique_ptr<cli::MpiSession> mpi;
    if (const int status = guarded([&] {
            mpi = std::make_unique<cli::MpiSession>(argc, argv);
            return kExitSuccess;
        }))
        return status;
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        suggestCorrections(app, argc, argv);
        return kExitCommandLine;
    }
    if (!mpi->primary() && !*realizeApp) return kExitSuccess;
    realizeCommand.options.search.distribution = mpi->distribution();
    realizeCommand.primary = mpi->primary();
    if (*compareApp) return guarded([&] { return runCompare(compareCommand); });
    if (*evalApp) return guarded([&] { return runEval(evalCommand); });
    if (*linearizeApp) return guarded([&] { return runLinearize(linearizeCommand); });
    if (*metricsApp)
        return guarded([&] {
            const auto model = cas::readModelFile(metricsCommand.modelPath);
            const auto m = realize::methodMatrix(model, realize::RealizeOptions{});
            if (metricsCommand.json) std::cout << report::jsonText(report::metricsJson(model, m)) << "\n";
            else std::cout << report::metricsText(model, m, metricsCommand.by);
            return kExitSuccess;
        });
    if (*boundApp) return guarded([&] { return runBound(boundCommand); });
    return guarded([&] { return runRealize(realizeCommand); });
}
