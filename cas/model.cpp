#include "cas/model.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "cas/error.hpp"
#include "cas/expression.hpp"
#include "cas/poles.hpp"

namespace lfrc::cas {
using namespace GiNaC;
using Json = nlohmann::ordered_json;

const char* toString(EntryKind kind) {
    switch (kind) {
        case EntryKind::Constant: return "constant";
        case EntryKind::Polynomial: return "polynomial";
        case EntryKind::Laurent: return "Laurent polynomial";
        case EntryKind::Rational: return "rational";
    }
    return "?";
}

namespace {
// A long text shown around a column: at most ~60 characters, the cut marked with "...", control
// bytes (a NUL) shown as '?', so a message is never cut or flooded by the text it quotes.
std::string excerpt(const std::string& text, std::size_t column) {
    constexpr std::size_t kWidth = 60;
    std::size_t begin = 0, end = text.size();
    if (text.size() > kWidth) {
        const std::size_t at = std::min(column > 0 ? column - 1 : 0, text.size());
        begin = at > kWidth / 2 ? at - kWidth / 2 : 0;
        end = std::min(text.size(), begin + kWidth);
    }
    std::string out = (begin > 0 ? "..." : "") + text.substr(begin, end - begin) + (end < text.size() ? "..." : "");
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20) c = '?';
    return out;
}
}  // namespace

Model::Model(std::string name) : name_(std::move(name)) {}

void Model::declare(const std::string& name, const ex& value, const char* what) {
    if (!isIdentifier(name)) throw InputError(std::string(what) + " name '" + name + "' is not an identifier");
    if (names_.count(name)) throw InputError(std::string(what) + " '" + name + "' is declared twice");
    names_[name] = value;
}

void Model::addParameter(const std::string& name, const numeric& min, const numeric& max) {
    addParameter(name, min, max, (min + max) / 2);
}

void Model::addParameter(const std::string& name, const numeric& min, const numeric& max, const numeric& nominal) {
    if (!(min < max)) throw InputError("parameter '" + name + "': min must be less than max");
    if (nominal < min || nominal > max)
        throw InputError("parameter '" + name + "': nominal value lies outside [min, max]");
    Parameter p{name, symbol(name), min, max, nominal};
    declare(name, p.symbol, "parameter");
    parameters_.push_back(p);
}

void Model::addConstant(const std::string& name, const std::string& value) {
    ex v = parse(value, "constant '" + name + "'");
    if (!is_a<numeric>(v)) throw InputError("constant '" + name + "' = \"" + value + "\" is not a number");
    declare(name, v, "constant");
}

void Model::addConstant(const std::string& name, const numeric& value) { declare(name, value, "constant"); }

void Model::addDefinition(const std::string& name, const std::string& value) {
    declare(name, parse(value, "definition '" + name + "'"), "definition");
}

ex Model::parse(const std::string& text, const std::string& where) const {
    try {
        return parseExpression(text, names_);
    } catch (const ParseError& e) {
        const std::string prefix = origin.empty() ? "" : origin + ": ";
        throw InputError(prefix + where + " \"" + excerpt(text, e.column()) + "\": " + e.what());
    }
}

GiNaC::matrix Model::parseMatrix(const std::vector<std::vector<std::string>>& rows, const std::string& label) const {
    if (rows.empty() || rows[0].empty()) throw InputError(label + " is empty");
    GiNaC::matrix out(rows.size(), rows[0].size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].size() != rows[0].size())
            throw InputError(label + ": row " + std::to_string(i + 1) + " has " + std::to_string(rows[i].size()) +
                             " entries, row 1 has " + std::to_string(rows[0].size()));
        for (std::size_t j = 0; j < rows[i].size(); ++j)
            out(i, j) =
                parse(rows[i][j], label + " entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")");
    }
    return out;
}

void Model::setMatrix(const std::vector<std::vector<std::string>>& entries) {
    matrix_ = parseMatrix(entries, "matrix");
}

void Model::setSystem(const std::vector<std::vector<std::string>>& E, const std::vector<std::vector<std::string>>& A,
                      const std::vector<std::vector<std::string>>& B, const std::vector<std::vector<std::string>>& C,
                      const std::vector<std::vector<std::string>>& D) {
    DescriptorSystem s{parseMatrix(E, "system E"), parseMatrix(A, "system A"), parseMatrix(B, "system B"),
                       parseMatrix(C, "system C"), parseMatrix(D, "system D")};
    const unsigned n = s.A.rows();
    auto check = [&](bool ok, const std::string& why) {
        if (!ok) throw InputError((origin.empty() ? "" : origin + ": ") + "system: " + why);
    };
    check(s.A.cols() == n, "A must be square");
    check(s.E.rows() == n && s.E.cols() == n, "E must have the size of A");
    check(s.B.rows() == n, "B must have as many rows as A");
    check(s.C.cols() == n, "C must have as many columns as A");
    check(s.D.rows() == s.C.rows() && s.D.cols() == s.B.cols(), "D must be (rows of C) x (columns of B)");
    system_ = s;
}

const GiNaC::matrix& Model::matrix() const {
    if (!matrix_) throw InputError("model '" + name_ + "' is a descriptor system, not a matrix");
    return *matrix_;
}

int Model::parameterIndex(const ex& s) const {
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        if (parameters_[i].symbol == s) return static_cast<int>(i);
    return -1;
}

int Model::parameterIndex(const std::string& name) const {
    for (std::size_t i = 0; i < parameters_.size(); ++i)
        if (parameters_[i].name == name) return static_cast<int>(i);
    return -1;
}

std::vector<symbol> Model::symbols() const {
    std::vector<symbol> out;
    for (const auto& p : parameters_) out.push_back(p.symbol);
    return out;
}

void Model::forEachMatrix(const std::function<void(const GiNaC::matrix&, const std::string&)>& visit) const {
    if (matrix_) visit(*matrix_, "matrix");
    if (system_)
        for (auto [m, label] : {std::pair{&system_->E, "system E"},
                                {&system_->A, "system A"},
                                {&system_->B, "system B"},
                                {&system_->C, "system C"},
                                {&system_->D, "system D"}})
            visit(*m, label);
}

void Model::checkNominalPoint() const {
    exmap nominal;
    for (const auto& p : parameters_) nominal[p.symbol] = p.nominal;
    auto check = [&](const GiNaC::matrix& m, const std::string& label) {
        for (unsigned i = 0; i < m.rows(); ++i)
            for (unsigned j = 0; j < m.cols(); ++j) {
                try {
                    m(i, j).subs(nominal);
                } catch (const std::domain_error&) {
                    throw InputError((origin.empty() ? "" : origin + ": ") + label + " entry (" +
                                     std::to_string(i + 1) + "," + std::to_string(j + 1) +
                                     ") has a pole at the nominal point, so the model cannot be "
                                     "normalized there (choose another nominal value)");
                }
            }
    };
    forEachMatrix(check);
}

std::string Model::checkPolesInBox() const {
    Box box;
    for (const auto& p : parameters_) {
        box.parameters.push_back(p.symbol);
        box.min.push_back(p.min);
        box.max.push_back(p.max);
    }
    std::vector<std::string> sampled;
    auto check = [&](const GiNaC::matrix& m, const std::string& label) {
        for (unsigned i = 0; i < m.rows(); ++i)
            for (unsigned j = 0; j < m.cols(); ++j) {
                const ex denominator = m(i, j).normal().numer_denom().op(1);
                if (is_a<numeric>(denominator)) continue;
                const ex factored = factor(denominator);
                const exvector factors =
                    is_a<mul>(factored) ? exvector(factored.begin(), factored.end()) : exvector{factored};
                const std::string entry =
                    label + " entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
                for (const auto& f : factors) {
                    const ex base = is_a<power>(f) ? f.op(0) : f;
                    if (is_a<numeric>(base)) continue;
                    const ZeroSearch z = findZero(base, box);
                    if (z.outcome == ZeroSearch::Outcome::Undecided) sampled.push_back(entry);
                    if (z.outcome != ZeroSearch::Outcome::Zero) continue;
                    std::string at;
                    for (std::size_t k = 0; k < parameters_.size(); ++k)
                        if (base.has(parameters_[k].symbol)) {
                            char value[32];
                            std::snprintf(value, sizeof value, "%.6g", z.point[k].to_double());
                            at += (at.empty() ? "" : ", ") + parameters_[k].name + " = " + value;
                        }
                    const ex shown = canonical(base).sign < 0 ? ex(-base) : base;
                    throw InputError((origin.empty() ? "" : origin + ": ") + entry +
                                     " has a pole in the parameter box: " + "its denominator factor " + toText(shown) +
                                     " vanishes at " + at + " (found by " + z.how +
                                     "); narrow the range, or give --allow-poles");
                }
            }
    };
    forEachMatrix(check);
    if (sampled.empty()) return "proven: no denominator vanishes in the box";
    std::string list;
    for (const auto& e : sampled) list += (list.empty() ? "" : ", ") + e;
    return "sampled: no zero of the denominators of " + list + " found at " +
           "random points after interval bounds could not decide (not proven)";
}

EntryKind Model::classify(const ex& entry) const {
    ex nd = entry.normal().numer_denom();
    exset used;
    bool hasParameter = false;
    for (const auto& p : parameters_) hasParameter |= entry.has(p.symbol);
    if (!hasParameter) return EntryKind::Constant;
    ex den = nd.op(1);
    if (is_a<numeric>(den)) return EntryKind::Polynomial;
    // A Laurent polynomial has a monomial denominator.
    bool monomial = is_a<symbol>(den) || (is_a<power>(den) && is_a<symbol>(den.op(0)));
    if (is_a<mul>(den)) {
        monomial = true;
        for (const auto& f : den)
            monomial &= is_a<numeric>(f) || is_a<symbol>(f) || (is_a<power>(f) && is_a<symbol>(f.op(0)));
    }
    return monomial ? EntryKind::Laurent : EntryKind::Rational;
}

namespace {

// An exact rational from a JSON number or a string. JSON numbers arrive as doubles; the shortest
// decimal that reads back as the same double is the literal the user wrote (up to 15 digits).
numeric exactNumber(const Json& value, const std::string& where, const Model& model) {
    if (value.is_number_integer()) return numeric(std::to_string(value.get<long long>()).c_str());
    if (value.is_number_unsigned()) return numeric(std::to_string(value.get<unsigned long long>()).c_str());
    if (value.is_number_float()) {
        char buf[64];
        double d = value.get<double>();
        auto res = std::to_chars(buf, buf + sizeof buf, d);
        std::string text(buf, res.ptr);
        ex v = model.parse(text, where);
        return ex_to<numeric>(v);
    }
    if (value.is_string()) {
        ex v = model.parse(value.get<std::string>(), where);
        if (!is_a<numeric>(v)) throw InputError(where + " \"" + value.get<std::string>() + "\" is not a number");
        return ex_to<numeric>(v);
    }
    throw InputError(where + " must be a number, not " + std::string(value.type_name()) + " " + value.dump());
}

std::vector<std::vector<std::string>> stringMatrix(const Json& j, const std::string& label) {
    if (!j.is_array() || j.empty()) throw InputError(label + " must be a non-empty list of rows");
    if (j[0].is_array() && j.size() * j[0].size() > kMaxMatrixEntries)
        throw InputError(label + " has " + std::to_string(j.size()) + " x " + std::to_string(j[0].size()) +
                         " entries, more than a model may have (" + std::to_string(kMaxMatrixEntries) + ")");
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < j.size(); ++i) {
        if (!j[i].is_array()) throw InputError(label + ": row " + std::to_string(i + 1) + " is not a list");
        std::vector<std::string> row;
        for (std::size_t k = 0; k < j[i].size(); ++k) {
            const Json& e = j[i][k];
            if (e.is_string()) row.push_back(e.get<std::string>());
            else if (e.is_number()) row.push_back(e.dump());
            else
                throw InputError(label + " entry (" + std::to_string(i + 1) + "," + std::to_string(k + 1) +
                                 ") must be a string");
        }
        rows.push_back(row);
    }
    return rows;
}

// The keys a model file may have; any other key is an error naming the closest known one.
const std::vector<std::string> kModelKeys{"name",      "source",      "parameters",
                                          "constants", "definitions", "matrix",
                                          "system",    "published",   "published_standard_form"};
const std::vector<std::string> kParameterKeys{"name", "min", "max", "nominal"};
const std::vector<std::string> kDefinitionKeys{"name", "value"};
const std::vector<std::string> kSystemKeys{"E", "A", "B", "C", "D"};

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), 0);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

void checkKeys(const Json& object, const std::vector<std::string>& known, const std::string& where) {
    for (const auto& item : object.items()) {
        const std::string key = item.key();  // a name, not a structured binding: lambdas capture it
        if (std::find(known.begin(), known.end(), key) != known.end()) continue;
        // A known key the unknown one abbreviates ("nom") is the closest; else the fewest edits.
        auto distance = [&](const std::string& k) { return k.rfind(key, 0) == 0 ? 0 : editDistance(key, k); };
        const auto closest = std::min_element(known.begin(), known.end(),
                                              [&](const auto& a, const auto& b) { return distance(a) < distance(b); });
        std::string known_list;
        for (const auto& k : known) known_list += (known_list.empty() ? "'" : ", '") + k + "'";
        throw InputError(where + ": unknown key '" + key + "' (did you mean '" + *closest + "'? known: " + known_list +
                         ")");
    }
}

Json parseJson(const std::string& text, const std::string& origin) {
    try {
        return Json::parse(text);
    } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for huge numbers
        const std::string what = e.what();
        const auto cut = what.find("] ");
        throw InputError(origin + ": invalid JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
    }
}

// Names first, so ranges given as strings cannot refer to parameters.
void readParameters(const Json& list, Model& model) {
    if (!list.is_array()) throw InputError("'parameters' must be a list");
    for (const auto& p : list) {
        if (p.is_string()) {
            model.addParameter(p.get<std::string>());
            continue;
        }
        const std::string where = "parameters[" + std::to_string(&p - &list[0]) + "]";
        if (!p.is_object())
            throw InputError(where + " must be a name or an object with 'name', 'min', 'max', not " + p.dump());
        if (!p.contains("name") || !p["name"].is_string())
            throw InputError(where + ".name must be a string" +
                             (p.contains("name") ? ", not " + p["name"].dump() : ""));
        const std::string name = p["name"].get<std::string>();
        checkKeys(p, kParameterKeys, "parameter '" + name + "'");
        for (const char* key : {"min", "max"})
            if (!p.contains(key)) throw InputError("parameter '" + name + "': '" + key + "' is missing");
        const numeric min = exactNumber(p["min"], "parameter '" + name + "' min", model);
        const numeric max = exactNumber(p["max"], "parameter '" + name + "' max", model);
        if (!(min < max)) throw InputError("parameter '" + name + "': min must be less than max");
        const numeric nominal = p.contains("nominal")
                                    ? exactNumber(p["nominal"], "parameter '" + name + "' nominal", model)
                                    : (min + max) / 2;
        model.addParameter(name, min, max, nominal);
    }
}

void readConstants(const Json& object, Model& model) {
    if (!object.is_object()) throw InputError("'constants' must be an object");
    for (const auto& [name, value] : object.items()) {
        if (value.is_string()) model.addConstant(name, value.get<std::string>());
        else if (value.is_number()) model.addConstant(name, exactNumber(value, "constant '" + name + "'", model));
        else throw InputError("constant '" + name + "' must be a number or a string");
    }
}

void readDefinitions(const Json& list, Model& model) {
    if (!list.is_array()) throw InputError("'definitions' must be a list");
    for (const auto& d : list) {
        const std::string where = "definitions[" + std::to_string(&d - &list[0]) + "]";
        if (!d.is_object() || !d.contains("name") || !d["name"].is_string() || !d.contains("value") ||
            !d["value"].is_string())
            throw InputError(where + " must be an object with a string 'name' and a string 'value', not " +
                             d.dump().substr(0, 80));
        checkKeys(d, kDefinitionKeys, "definition '" + d["name"].get<std::string>() + "'");
        model.addDefinition(d["name"].get<std::string>(), d["value"].get<std::string>());
    }
}

// A descriptor system; E may be left out (the identity).
void readSystem(const Json& s, Model& model) {
    if (!s.is_object()) throw InputError("'system' must be an object with the matrices E, A, B, C, D");
    checkKeys(s, kSystemKeys, "system");
    for (const char* key : {"A", "B", "C", "D"})
        if (!s.contains(key)) throw InputError(std::string("system: matrix '") + key + "' is missing");
    const auto A = stringMatrix(s["A"], "system A");
    std::vector<std::vector<std::string>> E;
    if (s.contains("E")) {
        E = stringMatrix(s["E"], "system E");
    } else {
        E.assign(A.size(), std::vector<std::string>(A.size(), "0"));
        for (std::size_t i = 0; i < A.size(); ++i) E[i][i] = "1";
    }
    model.setSystem(E, A, stringMatrix(s["B"], "system B"), stringMatrix(s["C"], "system C"),
                    stringMatrix(s["D"], "system D"));
}

Model readModelObject(const Json& j, const std::string& origin) {
    if (!j.is_object()) throw InputError("the model must be a JSON object");
    checkKeys(j, kModelKeys, "the model");
    if (j.contains("name") && !j["name"].is_string())
        throw InputError("'name' must be a string, not " + j["name"].dump().substr(0, 40));
    Model model(j.value("name", std::string("model")));
    model.origin = origin;
    if (j.contains("source") && j["source"].is_string()) model.source = j["source"].get<std::string>();
    if (!j.contains("parameters")) throw InputError("'parameters' is missing (a list of parameters)");
    readParameters(j["parameters"], model);
    if (j.contains("constants")) readConstants(j["constants"], model);
    if (j.contains("definitions")) readDefinitions(j["definitions"], model);
    if (j.contains("matrix") == j.contains("system"))
        throw InputError("the model needs exactly one of 'matrix' and 'system'");
    if (j.contains("matrix")) model.setMatrix(stringMatrix(j["matrix"], "matrix"));
    else readSystem(j["system"], model);
    if (j.contains("published")) model.publishedJson = j["published"].dump();
    return model;
}

}  // namespace

Model readModelText(const std::string& text, const std::string& origin) {
    const Json j = parseJson(text, origin);
    try {
        return readModelObject(j, origin);
    } catch (const Error& e) {
        const std::string what = e.what();
        if (what.rfind(origin + ":", 0) == 0) throw;
        throw InputError(origin + ": " + what);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(origin + ": " + e.what());
    }
}

Model readModelFile(const std::string& path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw InputError(path + ": is a directory, not a model file");
    const auto size = std::filesystem::file_size(path, error);
    if (!error && size > kMaxModelFileBytes)
        throw InputError(path + ": the file has " + std::to_string(size) + " bytes, more than a model may have (" +
                         std::to_string(kMaxModelFileBytes) + ")");
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open the file (does it exist?)");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return readModelText(buffer.str(), path);
}

double Parameter::magnitude() const { return std::max({std::abs(min.to_double()), std::abs(max.to_double()), 1e-300}); }

}  // namespace lfrc::cas
