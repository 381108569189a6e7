// The Python module `lfrc` (pybind11): models from strings or files, realize, compare, bound and
// the exports, with the command line's JSON schema for every result (one schema, realize/cli/report).
//
//   import lfrc
//   model = lfrc.read_model("examples/hecker_rcam_a29.json")
//   r = lfrc.realize(model, method="vs_etd", normalize=True, reduce="nd")
//   r.M, r.blocks, r.order, r.max_error, r.evaluate({"m": 120000, "V": 80})
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <algorithm>
#include <cmath>
#include <list>
#include <sstream>
#include <type_traits>
#include <variant>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/cas/interconnection.hpp"
#include "lfrc/cas/interrupt.hpp"
#include "lfrc/cas/model.hpp"
#include "lfrc/cas/rational.hpp"
#include "lfrc/cas/suggest.hpp"
#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/realize/driver/linearize.hpp"
#include "lfrc/realize/driver/options.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/export/export.hpp"
#include "lfrc/realize/export/output_file.hpp"
#include "lfrc/realize/lfr/normalize.hpp"
#include "lfrc/realize/lfr/system.hpp"
#include "lfrc/realize/report/report.hpp"

namespace py = pybind11;
using namespace lfrc;

namespace {

// A JSON value of the report as the Python object json.loads gives.
py::object toPython(const nlohmann::ordered_json& j) {
    // Not cached in a static: it would outlive the interpreter.
    return py::module_::import("json").attr("loads")(report::jsonText(j, -1));
}

// An option as the keyword argument of the same meaning spells it, by the options table (the command
// line's --minimize is realize's reduce=, --rank-tol is rank_tol=).
std::string keywordName(const std::string& option) {
    if (const auto* spec = realize::findOption(option)) return spec->keywordName();
    std::string name = option;
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

// Raises the Python exception of an lfrc error. Its message may quote bytes of the user's that are
// not UTF-8 (a binary model file): they are kept as \xHH, where PyErr_SetString would lose the
// whole message.
void raise(const py::object& type, const Error& e) {
    const auto* option = dynamic_cast<const OptionError*>(&e);
    const std::string text = option ? option->message(&keywordName) : std::string(e.what());
    py::handle message(PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "backslashreplace"));
    PyErr_SetObject(type.ptr(), message.ptr());
    message.dec_ref();
}

// A number given as a string ("0.061601", read exactly) or a Python number (by its shortest repr).
// A number given as a Python number or an exact string: a float as Python prints it (0.1 is 1/10).
std::string numberText(const py::handle& value, const std::string& what) {
    if (py::isinstance<py::bool_>(value) ||
        !(py::isinstance<py::str>(value) || py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)))
        throw InputError(what + " is not a number or a string");
    return py::str(value);
}

using Rows = std::vector<std::vector<std::string>>;

struct Realization {
    cas::Model model;
    realize::RealizeResult result;

    // G at physical parameter values (a dict name -> value; missing ones at their nominal value) and,
    // for descriptor models, at s.
    // Real for a static model, complex for a descriptor one (at complex s).
    py::object evaluate(const std::map<std::string, double>& at, std::optional<std::complex<double>> s) const {
        std::vector<double> values;
        for (const auto& p : model.parameters()) values.push_back(p.nominal.to_double());
        for (const auto& [name, value] : at) {
            const int index = model.parameterIndex(name);
            if (index < 0) throw InputError("evaluate: '" + name + "' is not a parameter of the model " + model.name());
            if (!std::isfinite(value)) throw InputError("evaluate: the value of '" + name + "' is not a finite number");
            const auto& p = model.parameters()[index];
            if (value < p.min.to_double() || value > p.max.to_double()) {
                std::ostringstream note;
                note << "evaluate: " << name << " = " << value << " is outside its range [" << p.min << ", " << p.max
                     << "], where the LFR was not checked";
                if (PyErr_WarnEx(PyExc_RuntimeWarning, note.str().c_str(), 1) != 0) throw py::error_already_set();
            }
            values[index] = value;
        }
        // evaluateAtValues refuses a missing s (a descriptor model), an s where there is none, and s = 0.
        const Eigen::MatrixXcd G =
            realize::evaluateAtValues(result.lfr, realize::coordinateMaps(model, result.normalized), values, s);
        if (result.lfr.integratorSize() > 0) return py::cast(G);
        return py::cast(Eigen::MatrixXd(G.real()));
    }

    void write(const std::string& path, const std::string& format) const {
        const auto f = realize::exportFormat(path, format);
        if (f == realize::ExportFormat::Json) {
            realize::writeFileAtomically(path, report::jsonText(report::resultJson(model, result, {})) + "\n");
            return;
        }
        auto exported = realize::exportedLfr(model, result.lfr, result.normalized, result.method,
                                             result.check.maxRelativeError, {});
        exported.proof = result.proof;
        if (f == realize::ExportFormat::Matlab)
            realize::writeFileAtomically(path, realize::matlabFunction(exported, realize::matlabFunctionName(path)));
        else realize::writeMatFile(path, exported, f);
    }
};

// A row of compare: its method and how it ran, and its result (normalized, minimized) as a Realization.
struct CompareRow {
    cas::Model model;  // the model the row realized (a nonlinear model's Jacobian with linearize=True)
    realize::ComparisonRow row;
};

// The lower bound of a model's order, typed, with the command line's JSON.
struct BoundResult {
    cas::Model model;
    realize::OrderBound bound;
    py::object json() const { return toPython(report::boundJson(model, bound)); }
    std::map<std::string, long> byName(const std::vector<long>& sizes) const {
        std::map<std::string, long> out;
        for (std::size_t p = 0; p < sizes.size() && p < model.parameters().size(); ++p)
            out[model.parameters()[p].name] = sizes[p];
        return out;
    }
};

// A result's JSON (the command line's) as the result's json(), and by key: result["rows"].
template <class Result>
void withJsonAccess(py::class_<Result>& type, const char* what) {
    type.def("json", &Result::json, what)
        .def("__getitem__",
             [](const Result& r, const std::string& key) -> py::object {
                 // A value of its own: the accessor of the temporary dict would outlive the dict.
                 return py::object(r.json()[py::str(key)]);
             })
        .def("__contains__", [](const Result& r, const std::string& key) { return r.json().contains(key); })
        .def("keys", [](const Result& r) { return r.json().attr("keys")(); });
}

// compare's table: typed rows, and the command line's JSON (json(), or by key as that dict).
struct CompareTable {
    cas::Model model;
    realize::Comparison comparison;
    py::object json() const { return toPython(report::comparisonJson(model, comparison, true)); }
    CompareRow row(std::size_t k) const { return {comparison.compared(model), comparison.rows.at(k)}; }
};

// A system's blocks as dicts: name (the parameter's, "1" or "1/s") and size.
py::list systemBlocks(const realize::System& system) {
    py::list out;
    for (const auto& b : system.lfr.blocks()) {
        py::dict block;
        block["name"] = b.ofParameter() ? system.parameters.at(b.param).name : std::string(kindInfo(b.kind).name);
        block["kind"] = kindInfo(b.kind).word;
        block["size"] = b.size;
        out.append(block);
    }
    return out;
}

py::list systemParameters(const realize::System& system) {
    py::list out;
    for (const auto& p : system.parameters) {
        py::dict d;
        d["name"] = p.name;
        d["min"] = p.min;
        d["max"] = p.max;
        d["nominal"] = p.nominalImag != 0 ? py::cast(p.complexNominal()) : py::cast(p.nominal);
        d["normalized"] = p.normalization.has_value();
        d["kind"] = kindInfo(p.kind).word;
        if (p.kind == realize::BlockKind::Complex) d["radius"] = p.radius();
        if (p.kind == realize::BlockKind::Full) d["size"] = py::make_tuple(p.rows, p.cols);
        out.append(d);
    }
    return out;
}

bool hasComplexParameter(const realize::System& system) {
    return std::any_of(system.parameters.begin(), system.parameters.end(),
                       [](const auto& p) { return p.kind != realize::BlockKind::Real; });
}

// G at a point: real for a static system of real parameters, complex otherwise.
py::object systemValue(const realize::System& system, const realize::ParameterValues& at,
                       std::optional<std::complex<double>> s, const realize::FullBlockValues& full) {
    const Eigen::MatrixXcd G = realize::evaluate(system, at, s, full);
    if (system.dynamic() || hasComplexParameter(system)) return py::cast(G);
    return py::cast(Eigen::MatrixXd(G.real()));
}

// A keyword argument's value as the type of its option's field: numbers as numbers (a bool is not
// one), lists as lists of strings (or one comma-separated string).
template <class T>
T optionValue(const py::handle& value, const std::string& keyword) {
    const bool isBool = py::isinstance<py::bool_>(value);
    const bool isInt = py::isinstance<py::int_>(value) && !isBool;
    try {
        if constexpr (std::is_same_v<T, bool>) {
            if (isBool) return value.cast<bool>();
            throw InputError(keyword + " must be True or False");
        } else if constexpr (std::is_same_v<T, double>) {
            if (isInt || py::isinstance<py::float_>(value)) return value.cast<double>();
            throw InputError(keyword + " must be a number");
        } else if constexpr (std::is_integral_v<T>) {
            if (isInt) return value.cast<T>();
            throw InputError(keyword + " must be a whole number");
        } else if constexpr (std::is_same_v<T, std::string>) {
            if (py::isinstance<py::str>(value)) return value.cast<std::string>();
            throw InputError(keyword + " must be a string");
        } else if constexpr (realize::kWordOption<T>) {
            if (py::isinstance<py::str>(value)) return realize::fromWords<T>(value.cast<std::string>());
            throw InputError(keyword + " must be a string");
        } else {
            if (py::isinstance<py::str>(value)) {
                std::vector<std::string> items;
                std::stringstream list(value.cast<std::string>());
                for (std::string item; std::getline(list, item, ',');) items.push_back(item);
                return items;
            }
            if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value))
                for (const auto& item : value)
                    if (!py::isinstance<py::str>(item)) throw InputError(keyword + " must be a list of strings");
            return value.cast<std::vector<std::string>>();
        }
    } catch (const py::cast_error&) {
        throw InputError(keyword + " is out of range or of the wrong type: " + std::string(py::repr(value)));
    }
}

// A call's keyword arguments into the options object, by the options table: every entry of the
// call's command is a keyword, any other keyword is refused with the nearest ones.
realize::RealizeOptions optionsOf(const py::kwargs& kwargs, unsigned command, realize::RealizeOptions options,
                                  const std::string& call) {
    options.search.progress = false;
    for (const auto& [key, value] : kwargs) {
        const std::string keyword = py::str(key);
        const realize::OptionSpec* spec = realize::findOption(keyword);
        if (!spec || !(spec->commands & command) || keyword.find('-') != std::string::npos) {
            std::vector<std::string> known;
            for (const auto& entry : realize::optionTable())
                if (entry.commands & command) known.push_back(entry.keywordName());
            throw py::type_error(call + "() got an unexpected keyword argument '" + keyword + "'" +
                                 cas::didYouMean(keyword, known));
        }
        std::visit(
            [&](auto get) {
                auto& field = get(options);
                using T = std::decay_t<decltype(field)>;
                const bool number = (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) &&
                                    !py::isinstance<py::bool_>(value);
                if (spec->range && number) {  // before the conversion, which would wrap a negative seed
                    const double given = value.cast<double>();
                    if (!(spec->range->first <= given && given <= spec->range->second))
                        throw InputError(spec->keywordName() + " must be " + spec->rangeText() + ", not " +
                                         std::string(py::repr(value)));
                }
                field = optionValue<T>(value, spec->keywordName());
            },
            spec->field);
    }
    return options;
}

// The keyword arguments of a call as its docstring lists them, each with its default and help (kept
// for the module's life: pybind11 keeps the pointer).
const char* optionsDoc(const std::string& summary, unsigned command, const realize::RealizeOptions& defaults) {
    static std::list<std::string> docs;
    std::string doc = summary + "\n\nKeyword arguments (as the command line's options of the same names):\n";
    for (const auto& spec : realize::optionTable()) {
        if (!(spec.commands & command)) continue;
        const std::string value = spec.valueText(defaults);
        doc += "  " + spec.keywordName() + " (default " + (value.empty() ? "none" : value) +
               "): " + OptionError::spelled(spec.fullHelp(), &keywordName) + "\n";
    }
    return docs.emplace_back(std::move(doc)).c_str();
}

}  // namespace

// lfrc.Interrupted, a KeyboardInterrupt that carries what the interrupted call had (set at import).
py::handle interruptedType;

[[noreturn]] void raiseInterrupted(const py::object& result) {
    py::object error = py::reinterpret_borrow<py::object>(interruptedType)(
        result.is_none() ? "interrupted (Ctrl-C)"
                         : "interrupted (Ctrl-C): the search stopped, its best so far is this exception's .result");
    error.attr("result") = result;
    PyErr_SetObject(interruptedType.ptr(), error.ptr());
    throw py::error_already_set();
}

// Ctrl-C during a call: lfrc's searches stop at the request (their workers end with them), and the
// call raises lfrc.Interrupted, a KeyboardInterrupt as Python code expects, whose .result holds what
// the search had (verified like any result), or None when the interruption ended the call.
template <class Call, class Convert>
py::object interruptible(Call&& call, Convert&& convert) {
    // A Ctrl-C that came before (in Python, or in a call that does not watch for it, as read_model)
    // is Python's pending signal, which the guard below would hide until the call returned.
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    const cas::InterruptGuard guard;  // the outermost: the request stays set until it is read here
    try {
        py::object result = convert(call());
        if (cas::InterruptGuard::requested()) raiseInterrupted(result);
        return result;
    } catch (const py::error_already_set&) {
        throw;
    } catch (...) {
        if (cas::InterruptGuard::requested()) raiseInterrupted(py::none());  // a failure caused by it is it
        throw;
    }
}

template <class Call>
py::object interruptible(Call&& call) {
    return interruptible(std::forward<Call>(call), [](auto&& result) { return py::cast(std::move(result)); });
}

PYBIND11_MODULE(lfrc, m) {
    m.doc() = "lfrc: low-order Linear Fractional Representations of symbolic parametric matrices";
    // The error kinds of the command line's exit statuses, as Python exceptions.
    static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
    static py::exception<NumericalError> numericalError(m, "NumericalError", PyExc_ArithmeticError);
    static py::exception<InternalError> internalError(m, "InternalError", PyExc_RuntimeError);
    interruptedType = PyErr_NewExceptionWithDoc(
        "lfrc.Interrupted", "Ctrl-C during a call (a KeyboardInterrupt); .result: what the call had, or None",
        PyExc_KeyboardInterrupt, nullptr);  // kept for the interpreter's life
    m.attr("Interrupted") = interruptedType;
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            raise(inputError, e);
        } catch (const NumericalError& e) {
            raise(numericalError, e);
        } catch (const InternalError& e) {
            raise(internalError, e);
        }
    });

    py::class_<cas::Model>(m, "Model", "a parametric model: parameters with ranges, constants and a matrix")
        .def(py::init<std::string>(), py::arg("name") = "model")
        .def_property_readonly("name", &cas::Model::name)
        .def(
            "add_parameter",
            [](cas::Model& self, const std::string& name, const py::object& minValue, const py::object& maxValue,
               const py::object& nominalValue) {
                const std::string min = numberText(minValue, "the min of " + name),
                                  max = numberText(maxValue, "the max of " + name);
                auto number = [&](const std::string& text) { return self.parseNumber(text, "parameter " + name); };
                const auto lo = number(min), hi = number(max);
                self.addParameter(name, lo, hi,
                                  nominalValue.is_none()
                                      ? (lo + hi) / 2
                                      : number(numberText(nominalValue, "the nominal value of " + name)));
            },
            py::arg("name"), py::arg("min") = -1, py::arg("max") = 1, py::arg("nominal") = py::none(),
            "a parameter with its range [min, max] and nominal value (default: the centre); numbers as exact "
            "strings (\"0.061601\") or Python numbers")
        .def(
            "add_constant",
            [](cas::Model& self, const std::string& name, const py::object& value) {
                self.addConstant(name, numberText(value, "the constant " + name));
            },
            py::arg("name"), py::arg("value"))
        .def("add_definition", &cas::Model::addDefinition, py::arg("name"), py::arg("value"))
        .def(
            "set_matrix",
            [](cas::Model& self, const std::vector<std::vector<std::string>>& entries) { self.setMatrix(entries); },
            py::arg("entries"), "the matrix as rows of expression strings")
        .def(
            "set_system",
            [](cas::Model& self, const Rows& E, const Rows& A, const Rows& B, const Rows& C, const Rows& D) {
                self.setSystem(E, A, B, C, D);
            },
            py::arg("E"), py::arg("A"), py::arg("B"), py::arg("C"), py::arg("D"),
            "a descriptor system E x' = A x + B u, y = C x + D u, each matrix as rows of expression strings")
        .def_property_readonly("parameters", [](const cas::Model& self) {
            std::vector<std::string> names;
            for (const auto& p : self.parameters()) names.push_back(p.name);
            return names;
        });
    m.def(
        "read_model",
        [](const std::string& path, const std::vector<std::string>& substitute,
           const std::vector<std::string>& expand) {
            return cas::readModelFile(path, {substitute, expand});
        },
        py::arg("path"), py::arg("substitute") = std::vector<std::string>{},
        py::arg("expand") = std::vector<std::string>{},
        "a model file (the JSON model format); substitute: definitions to realize separately and substitute "
        "[Marcos et al., Lemma 2], expand: substitutions to expand (or [\"all\"])");

    py::class_<Realization>(m, "Realization", "a verified LFR of a model")
        .def_property_readonly("M", [](const Realization& r) { return r.result.lfr.M(); })
        .def_property_readonly("A", [](const Realization& r) { return Eigen::MatrixXd(r.result.lfr.A()); })
        .def_property_readonly("B", [](const Realization& r) { return Eigen::MatrixXd(r.result.lfr.B()); })
        .def_property_readonly("C", [](const Realization& r) { return Eigen::MatrixXd(r.result.lfr.C()); })
        .def_property_readonly("D", [](const Realization& r) { return Eigen::MatrixXd(r.result.lfr.D()); })
        .def_property_readonly("order", [](const Realization& r) { return r.result.lfr.order(); })
        .def_property_readonly("unreduced_order", [](const Realization& r) { return r.result.unminimized.order(); })
        .def_property_readonly("method", [](const Realization& r) { return r.result.method; })
        .def_property_readonly("normalized", [](const Realization& r) { return r.result.normalized; })
        .def_property_readonly("verified", [](const Realization& r) { return r.result.check.passed; })
        .def_property_readonly("max_error", [](const Realization& r) { return r.result.check.maxRelativeError; })
        .def_property_readonly("max_absolute_error",
                               [](const Realization& r) { return r.result.check.maxAbsoluteError; })
        .def_property_readonly(
            "blocks",
            [](const Realization& r) {
                return toPython(report::blocksJson(r.model, r.result.lfr, r.result.normalized));
            },
            "the blocks of Delta in order: name, size (normalized parameter blocks: gamma, alpha, beta)")
        .def_property_readonly(
            "blk", [](const Realization& r) { return realize::mussvBlocks(r.result.lfr.blocks()); },
            "the parameter blocks in mussv's convention, a row [-r 0] each (real, repeated r times)")
        .def_property_readonly(
            "M_exact",
            [](const Realization& r) -> py::object {
                if (!r.result.exact) return py::none();
                const py::object fraction = py::module_::import("fractions").attr("Fraction");
                py::list rows;
                const auto& M = r.result.exact->M();
                for (Eigen::Index i = 0; i < M.rows(); ++i) {
                    py::list row;
                    for (Eigen::Index j = 0; j < M.cols(); ++j) row.append(fraction(cas::text(M(i, j))));
                    rows.append(row);
                }
                return rows;
            },
            "exact=True: M as rows of fractions.Fraction (M is their rounding); None otherwise")
        .def_property_readonly(
            "proved", [](const Realization& r) { return r.result.proof && r.result.proof->proved; },
            "exact=True: Fu(M_exact, Delta) = the model, proved on an exact grid (json()['exact'] says how)")
        .def(
            "json", [](const Realization& r) { return toPython(report::resultJson(r.model, r.result, {})); },
            "the result as `lfrc realize --json` prints it")
        .def("evaluate", &Realization::evaluate, py::arg("at") = std::map<std::string, double>{},
             py::arg("s") = py::none(), "G = Fu(M, Delta) at physical parameter values (and s)")
        .def(
            "system",
            [](const Realization& r, std::vector<std::string> inputs, std::vector<std::string> outputs) {
                return realize::systemOf(r.model, r.result.lfr, r.result.normalized, std::move(inputs),
                                         std::move(outputs));
            },
            py::arg("inputs") = std::vector<std::string>{}, py::arg("outputs") = std::vector<std::string>{},
            "the LFR as an lfrc.System with named inputs and outputs (default u1.., y1..), for interconnection")
        .def("write", &Realization::write, py::arg("path"), py::arg("format") = "",
             "write the LFR as .json, .m or .mat (by the extension, or format json|m|mat|mat73)");

    py::class_<CompareRow>(m, "ComparisonRow", "a row of compare: a method (and route), how it ran, its result")
        .def_property_readonly("method", [](const CompareRow& r) { return r.row.method; })
        .def_property_readonly(
            "label", [](const CompareRow& r) { return r.row.label(); },
            "the method, the route and (try-hard) as the table prints it")
        .def_property_readonly("tryhard", [](const CompareRow& r) { return r.row.tryHard; })
        .def_property_readonly("route",
                               [](const CompareRow& r) -> py::object {
                                   if (!r.row.route) return py::none();
                                   return py::str(realize::routeName(*r.row.route));
                               })
        .def_property_readonly("verified", [](const CompareRow& r) { return r.row.verified(); })
        .def_property_readonly(
            "failure", [](const CompareRow& r) { return r.row.failure; }, "why the method failed ('' when it did not)")
        .def_property_readonly(
            "realization",
            [](const CompareRow& r) -> py::object {
                if (!r.row.result) return py::none();
                return py::cast(Realization{r.model, *r.row.result});
            },
            "the row's LFR (normalized, minimized) as an lfrc.Realization, whole as its worker made it; None "
            "where the method failed")
        .def("__repr__", [](const CompareRow& r) {
            return "<lfrc.ComparisonRow " + r.row.label() +
                   (r.row.result ? ", order " + std::to_string(r.row.result->lfr.order()) : ", " + r.row.failure) +
                   (r.row.verified() ? "" : ", not verified") + ">";
        });
    auto compareTable =
        py::class_<CompareTable>(m, "Comparison",
                                 "compare's table: rows (lfrc.ComparisonRow), best, lower_bound; json() or "
                                 "table[key] give the command line's JSON")
            .def_property_readonly("rows",
                                   [](const CompareTable& t) {
                                       std::vector<CompareRow> rows;
                                       for (std::size_t k = 0; k < t.comparison.rows.size(); ++k)
                                           rows.push_back(t.row(k));
                                       return rows;
                                   })
            .def_property_readonly(
                "best",
                [](const CompareTable& t) -> py::object {
                    if (t.comparison.best < 0) return py::none();
                    return py::cast(t.row(static_cast<std::size_t>(t.comparison.best)));
                },
                "the best verified row (by the objective), None when no row verified")
            .def_property_readonly("lower_bound",
                                   [](const CompareTable& t) -> py::object {
                                       if (!t.comparison.bound) return py::none();
                                       return py::int_(t.comparison.bound->lowerBound);
                                   })
            .def("__repr__", [](const CompareTable& t) {
                const auto& c = t.comparison;
                return "<lfrc.Comparison of " + std::to_string(c.rows.size()) + " rows" +
                       (c.best >= 0 ? ", best " + c.rows[c.best].label() + " order " +
                                          std::to_string(c.rows[c.best].result->lfr.order())
                                    : std::string(", none verified")) +
                       ">";
            });

    withJsonAccess(compareTable, "the table as `lfrc compare --json` prints it");
    py::class_<BoundResult> bound(
        m, "Bound",
        "the lower bound of the LFR order [Hecker, §3.6]: lower_bound, blocks (name -> size), "
        "simple_bound, simple_blocks; json() or bound[key] as `lfrc bound --json`");
    bound.def_property_readonly("lower_bound", [](const BoundResult& b) { return b.bound.lowerBound; })
        .def_property_readonly("blocks", [](const BoundResult& b) { return b.byName(b.bound.blocks); })
        .def_property_readonly("simple_bound", [](const BoundResult& b) { return b.bound.simpleBound; })
        .def_property_readonly("simple_blocks", [](const BoundResult& b) { return b.byName(b.bound.simpleBlocks); })
        .def("__repr__", [](const BoundResult& b) {
            return "<lfrc.Bound " + std::to_string(b.bound.lowerBound) + " of " + b.model.name() + ">";
        });
    withJsonAccess(bound, "the bound as `lfrc bound --json` prints it");

    py::class_<realize::System>(
        m, "System",
        "an uncertain system: an LFR with named parameters, inputs and outputs; combine with +, -, "
        "* (a * b: b first), lfrc.series, parallel, feedback, lft, connect, append, horizontal, "
        "vertical; .minimal() reduces it")
        .def_property_readonly("M", [](const realize::System& x) { return x.lfr.M(); })
        .def_property_readonly("A", [](const realize::System& x) { return Eigen::MatrixXd(x.lfr.A()); })
        .def_property_readonly("B", [](const realize::System& x) { return Eigen::MatrixXd(x.lfr.B()); })
        .def_property_readonly("C", [](const realize::System& x) { return Eigen::MatrixXd(x.lfr.C()); })
        .def_property_readonly("D", [](const realize::System& x) { return Eigen::MatrixXd(x.lfr.D()); })
        .def_property_readonly("order", &realize::System::order)
        .def_property_readonly("dynamic", &realize::System::dynamic)
        .def_property_readonly("blocks", &systemBlocks, "the blocks of Delta in order: name, kind, size")
        .def_property_readonly(
            "parameters", &systemParameters,
            "name, kind (real or complex), min, max, nominal, normalized (its blocks hold t, |t| <= 1); a "
            "complex parameter's radius")
        .def_readonly("inputs", &realize::System::inputs)
        .def_readonly("outputs", &realize::System::outputs)
        .def("evaluate", &systemValue, py::arg("at") = realize::ParameterValues{}, py::arg("s") = py::none(),
             py::arg("full") = realize::FullBlockValues{},
             "G at physical parameter values by name (missing: nominal; a complex parameter's may be complex), "
             "for a dynamic system at s, and with each full block (ultidyn) the matrix full[name] (missing: 0)")
        .def(
            "freqresp",
            [](const realize::System& x, const std::vector<std::complex<double>>& s,
               const std::variant<realize::ParameterValues, std::vector<realize::ParameterValues>>& at,
               const realize::FullBlockValues& full) {
                // One point (a dict), or a list of them: a response per point, stacked.
                const auto* points = std::get_if<std::vector<realize::ParameterValues>>(&at);
                const std::vector<realize::ParameterValues> each =
                    points ? *points : std::vector<realize::ParameterValues>{std::get<realize::ParameterValues>(at)};
                const auto count = static_cast<py::ssize_t>(each.size()),
                           frequencies = static_cast<py::ssize_t>(s.size());
                py::array_t<std::complex<double>> out({count, frequencies, static_cast<py::ssize_t>(x.lfr.rows()),
                                                       static_cast<py::ssize_t>(x.lfr.cols())});
                auto view = out.mutable_unchecked<4>();
                for (py::ssize_t q = 0; q < count; ++q) {
                    const auto response = realize::frequencyResponse(x, s, each[static_cast<std::size_t>(q)], full);
                    for (py::ssize_t k = 0; k < frequencies; ++k)
                        for (Eigen::Index i = 0; i < x.lfr.rows(); ++i)
                            for (Eigen::Index j = 0; j < x.lfr.cols(); ++j)
                                view(q, k, i, j) = response[static_cast<std::size_t>(k)](i, j);
                }
                if (points) return out;
                return py::array_t<std::complex<double>>(out[py::int_(0)]);
            },
            py::arg("s"), py::arg("at") = realize::ParameterValues{}, py::arg("full") = realize::FullBlockValues{},
            "G at each s (an array of len(s) x outputs x inputs), the parameters as in evaluate; with a list of "
            "points `at`, one response per point (len(at) x len(s) x outputs x inputs)")
        .def(
            "mussv",
            [](const realize::System& x, std::optional<std::complex<double>> s) {
                const realize::MuProblem mu = realize::muProblem(x, s);
                const bool real = !x.dynamic() && mu.N.imag().isZero(0);
                py::object N = real ? py::cast(Eigen::MatrixXd(mu.N.real())) : py::cast(mu.N);
                return py::make_tuple(N, mu.blk, mu.blockNames);
            },
            py::arg("s") = py::none(),
            "the hand-off to mu analysis: (N, blk, names): N is M with 1/s closed at s (dynamic systems), the "
            "constant block at 1 and a complex nominal's coordinates centred, G = Fu(N, Delta) over the parameter "
            "blocks, |t| <= 1 (N complex for a dynamic system or a complex nominal); blk mussv's rows ([-r 0] real "
            "repeated, [r 0] complex repeated, [r r] full); the system must be normalized")
        .def("minimal", &realize::minimal, py::arg("tolerance") = cas::kRankTolerance,
             "the n-D reduction of the LFR (after an interconnection)")
        .def(
            "substitute",
            [](const realize::System& x, const std::map<std::string, std::complex<double>>& values) {
                std::map<std::string, double> real;
                for (const auto& [name, value] : values) {
                    if (value.imag() != 0)  // its block closed at a complex t would make M complex
                        throw InputError("usubs: '" + name + "' fixed at " + cas::shortest(value) +
                                         ", not a real number: a system's M is real (evaluate the system there "
                                         "instead)");
                    real[name] = value.real();
                }
                return realize::substitute(x, real);
            },
            py::arg("values"), "usubs: the named parameters fixed at physical (real) values, their blocks closed")
        .def("inverse", [](const realize::System& x) { return realize::inverse(x); })
        .def("__add__", [](const realize::System& a, const realize::System& b) { return a + b; })
        .def("__sub__", [](const realize::System& a, const realize::System& b) { return a - b; })
        .def("__mul__", [](const realize::System& a, const realize::System& b) { return a * b; })
        .def("__neg__", [](const realize::System& a) { return -a; })
        .def("__repr__", [](const realize::System& x) {
            std::ostringstream os;
            os << "<lfrc.System " << x.lfr.rows() << " x " << x.lfr.cols() << ", order " << x.order();
            for (const auto& b : x.lfr.blocks())
                if (b.ofParameter()) os << ", " << x.parameters.at(b.param).name << " " << b.size;
            if (x.dynamic()) os << ", 1/s " << x.lfr.integratorSize();
            os << ">";
            return os.str();
        });
    m.def("ucomplex", &realize::uncertainComplex, py::arg("name"), py::arg("nominal"), py::arg("radius"),
          py::arg("input") = "u1", py::arg("output") = "y1",
          "RCT's ucomplex: the complex parameter nominal + radius t, |t| <= 1, as a 1 x 1 system (normalized; the "
          "nominal may be complex)");
    m.def(
        "ultidyn",
        [](const std::string& name, const py::object& size, double bound, std::vector<std::string> inputs,
           std::vector<std::string> outputs) {
            // size: n (square) or (rows, cols)
            const bool pair = py::isinstance<py::tuple>(size) || py::isinstance<py::list>(size);
            const auto dims = pair ? size.cast<std::pair<Eigen::Index, Eigen::Index>>()
                                   : std::pair{size.cast<Eigen::Index>(), size.cast<Eigen::Index>()};
            return realize::uncertainFull(name, dims.first, dims.second, bound, std::move(inputs), std::move(outputs));
        },
        py::arg("name"), py::arg("size") = 1, py::arg("bound") = 1.0, py::arg("inputs") = std::vector<std::string>{},
        py::arg("outputs") = std::vector<std::string>{},
        "RCT's ultidyn: a full complex block Delta (size n or (rows, cols): unmodelled dynamics), ||Delta|| <= "
        "bound, as a system (normalized); evaluate it with full={name: matrix}");
    m.def(
        "gain",
        [](const Eigen::MatrixXd& D, std::vector<std::string> inputs, std::vector<std::string> outputs) {
            return realize::gain(D, std::move(inputs), std::move(outputs));
        },
        py::arg("D"), py::arg("inputs") = std::vector<std::string>{}, py::arg("outputs") = std::vector<std::string>{},
        "a constant system (a controller gain, a sum junction [[1, -1]]) with named signals");
    m.def("series", &realize::series, py::arg("a"), py::arg("b"), "b after a (MATLAB's series(a, b) = b * a)");
    m.def("parallel", &realize::parallel, py::arg("a"), py::arg("b"));
    m.def("feedback", &realize::feedback, py::arg("forward"), py::arg("back"), py::arg("sign") = -1,
          "the closed loop u = r + sign * back(y), y = forward(u)");
    m.def(
        "lft", &realize::lft, py::arg("a"), py::arg("b"), py::arg("nu"), py::arg("ny"),
        "the star product: a's last nu inputs from b's first nu outputs, b's first ny inputs from a's last ny outputs");
    m.def("append", &realize::append, py::arg("a"), py::arg("b"), "diag(a, b)");
    m.def("horizontal", &realize::horizontal, py::arg("a"), py::arg("b"), "[a b]");
    m.def("vertical", &realize::vertical, py::arg("a"), py::arg("b"), "[a; b]");
    m.def("connect", &realize::connect, py::arg("systems"), py::arg("inputs"), py::arg("outputs"),
          "interconnection by signal names (RCT's connect): an input named as an output is driven by it");

    const realize::RealizeOptions realizeDefaults;
    m.def(
        "realize_interconnection",
        [](const std::string& path, const py::kwargs& kwargs) {
            const cas::Interconnection x = cas::readInterconnectionFile(path);
            const auto o =
                optionsOf(kwargs, realize::kForRealize, realize::RealizeOptions{}, "realize_interconnection");
            return interruptible([&] { return realize::realizeInterconnection(x, o); },
                                 [&](const realize::InterconnectionResult& r) {
                                     return py::make_tuple(r.system, toPython(report::interconnectionJson(x, r, {})));
                                 });
        },
        py::arg("path"),
        optionsDoc("an interconnection file (format 3): its model subsystems realized by the method, connected with "
                   "its uncertainties by signal names and reduced; (System, report): the report as realize --json "
                   "gives it, with the check's points",
                   realize::kForRealize, realizeDefaults));
    m.def(
        "realize",
        [](const cas::Model& model, const py::kwargs& kwargs) {
            const auto o = optionsOf(kwargs, realize::kForRealize, realize::RealizeOptions{}, "realize");
            return interruptible([&] { return Realization{model, realize::realizeModel(model, o)}; });
        },
        py::arg("model"),
        optionsDoc("realize the model with a method (lfrc.methods()), normalized last when asked, reduced, verified "
                   "at `samples` random points within `tolerance` (relative), as `lfrc realize`",
                   realize::kForRealize, realizeDefaults));
    m.def(
        "linearize",
        [](const cas::Model& model, const std::string& route, const std::map<std::string, py::object>& at,
           const py::kwargs& kwargs) {
            std::vector<std::pair<std::string, GiNaC::numeric>> fixed;
            for (const auto& [name, value] : at)
                fixed.emplace_back(name,
                                   model.parseNumber(numberText(value, "linearize: the value of '" + name + "' in at"),
                                                     "at value of " + name));
            const auto o = optionsOf(kwargs, realize::kForRealize, realize::RealizeOptions{}, "linearize");
            return interruptible([&] {
                auto r = realize::linearizeModel(model, realize::parseRoute(route), fixed, o);
                return Realization{r.linearization.model, r.result};
            });
        },
        py::arg("model"), py::arg("route") = "symbolic", py::arg("at") = std::map<std::string, py::object>{},
        optionsDoc("an LFR of the Jacobian of a nonlinear model at a general equilibrium (route symbolic or lft "
                   "[Marcos et al., Lemma 1]); at: states or inputs fixed, as numbers or exact strings (\"4/7\"); "
                   "the result's parameters include x_eq, u_eq",
                   realize::kForRealize, realizeDefaults));
    m.def(
        "compare",
        [](const cas::Model& model, const py::kwargs& kwargs) {
            const auto o = optionsOf(kwargs, realize::kForCompare, realize::compareDefaults(), "compare");
            return interruptible([&] { return realize::compareMethods(model, o); },
                                 [&](realize::Comparison c) {
                                     return py::cast(CompareTable{model, std::move(c)});
                                 });
        },
        py::arg("model"),
        optionsDoc("every method side by side: an lfrc.Comparison (rows, best, lower_bound; json() or table[key] as "
                   "`lfrc compare --json` prints it; rows of linearize carry `route`)",
                   realize::kForCompare, realize::compareDefaults()));
    m.def(
        "bound",
        [](const cas::Model& model) {
            return interruptible([&] { return realize::orderBound(model); },
                                 [&](realize::OrderBound b) {
                                     return py::cast(BoundResult{model, std::move(b)});
                                 });
        },
        py::arg("model"), "the lower bound of the LFR order: an lfrc.Bound (json() as `lfrc bound --json` prints it)");
    m.def(
        "options",
        [] {
            py::list out;
            const realize::RealizeOptions realizeDefaults, compareDefaults = realize::compareDefaults();
            for (const auto& spec : realize::optionTable()) {
                py::dict entry;
                entry["keyword"] = spec.keywordName();
                entry["option"] = std::string("--") + spec.name;
                py::list commands;
                if (spec.commands & realize::kForRealize) commands.append("realize");
                if (spec.commands & realize::kForCompare) commands.append("compare");
                entry["commands"] = commands;
                auto defaults = spec.commands & realize::kForRealize ? realizeDefaults : compareDefaults;
                std::visit(
                    [&](auto get) {
                        const auto& value = get(defaults);
                        if constexpr (realize::kWordOption<std::decay_t<decltype(value)>>)
                            entry["default"] = realize::optionWords(value);
                        else entry["default"] = value;
                    },
                    spec.field);
                if (spec.methods) {
                    py::list takers;
                    for (const auto& method : realize::methods())
                        if (method.accepts(static_cast<realize::MethodOption>(spec.methods)))
                            takers.append(method.name);
                    entry["methods"] = takers;
                } else {
                    entry["methods"] = py::none();
                }
                entry["help"] = OptionError::spelled(spec.help, &keywordName);
                out.append(entry);
            }
            return out;
        },
        "the options table: each keyword of realize, linearize, realize_interconnection (commands: realize) and "
        "compare, its command-line option, default, the methods that take it (None: all) and its help");
    m.def("methods", [] {
        std::vector<std::string> names;
        for (const auto& method : realize::methods()) names.push_back(method.name);
        return names;
    });
}
