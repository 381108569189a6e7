#include "lfrc/cas/model.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/cas/interconnection.hpp"
#include "lfrc/cas/nonlinear.hpp"
#include "lfrc/cas/poles.hpp"
#include "lfrc/cas/suggest.hpp"
#include "lfrc/cas/tolerances.hpp"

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

const char* toString(Role role) {
    switch (role) {
        case Role::Parameter: return "parameter";
        case Role::State: return "state";
        case Role::Input: return "input";
        case Role::Substituted: return "substitution";
        case Role::Equilibrium: return "equilibrium value";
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

Number::Number(double value) : text_(shortest(value)), finite_(std::isfinite(value)) {}

numeric Number::in(const Model& model, const std::string& where) const {
    if (!finite_) throw InputError(where + " \"" + text_ + "\" is not a number");
    return value_ ? *value_ : model.parseNumber(text_, where);
}

void Model::addParameter(const std::string& name, const Number& min, const Number& max) {
    const numeric lo = min.in(*this, "parameter '" + name + "' min"),
                  hi = max.in(*this, "parameter '" + name + "' max");
    addVariable(name, lo, hi, (lo + hi) / 2, Role::Parameter);
}

void Model::addParameter(const std::string& name, const Number& min, const Number& max, const Number& nominal) {
    const std::string where = "parameter '" + name + "' ";
    addVariable(name, min.in(*this, where + "min"), max.in(*this, where + "max"), nominal.in(*this, where + "nominal"),
                Role::Parameter);
}

void Model::addState(const std::string& name, const Number& min, const Number& max, const Number& nominal) {
    const std::string where = "state '" + name + "' ";
    addVariable(name, min.in(*this, where + "min"), max.in(*this, where + "max"), nominal.in(*this, where + "nominal"),
                Role::State);
}

void Model::addInput(const std::string& name, const Number& min, const Number& max, const Number& nominal) {
    const std::string where = "input '" + name + "' ";
    addVariable(name, min.in(*this, where + "min"), max.in(*this, where + "max"), nominal.in(*this, where + "nominal"),
                Role::Input);
}

void Model::addEquilibrium(const std::string& name, const numeric& min, const numeric& max, const numeric& nominal) {
    addVariable(name, min, max, nominal, Role::Equilibrium);
}

void Model::addVariable(const std::string& name, const numeric& min, const numeric& max, const numeric& nominal,
                        Role role) {
    const std::string what = toString(role);
    if (nonlinear_ && (role == Role::State || role == Role::Input))
        throw InputError(what + " '" + name + "': states and inputs are declared before the dynamics");
    if (!(min < max)) throw InputError(what + " '" + name + "': min must be less than max");
    if (nominal < min || nominal > max)
        throw InputError(what + " '" + name + "': nominal value lies outside [min, max]");
    Parameter p{name, symbol(name), min, max, nominal, role, 0};
    declare(name, p.symbol, what.c_str());
    parameters_.push_back(p);
}

bool Model::hasSubstitutions() const {
    return std::any_of(parameters_.begin(), parameters_.end(),
                       [](const Parameter& p) { return p.role == Role::Substituted; });
}

ex Model::expandSubstitutions(const ex& e) const {
    ex out = e;
    // A definition uses only parameters declared before it: one pass from the last one suffices.
    for (auto p = parameters_.rbegin(); p != parameters_.rend(); ++p)
        if (p->role == Role::Substituted) out = out.subs(p->symbol == p->definition);
    return out;
}

void Model::addSubstitution(const std::string& name, const std::string& value) {
    addSubstitution(name, parse(value, "substitution '" + name + "'"));
}

std::vector<exmap> samplePoints(const std::vector<const Parameter*>& used) {
    std::vector<exmap> points;
    auto add = [&](const std::function<numeric(const Parameter&, std::size_t)>& coordinate) {
        exmap point;
        for (std::size_t k = 0; k < used.size(); ++k) point[used[k]->symbol] = coordinate(*used[k], k);
        points.push_back(point);
    };
    add([](const Parameter& p, std::size_t) { return p.nominal; });
    if (used.size() <= 8)
        for (unsigned corner = 0; corner < (1u << used.size()); ++corner)
            add([&](const Parameter& p, std::size_t k) { return (corner >> k) & 1 ? p.max : p.min; });
    for (unsigned sample = 1; sample <= 64; ++sample)
        add([&](const Parameter& p, std::size_t k) {
            const numeric t = numeric((sample * (2 * k + 3) * 37) % 101, 100);  // in [0, 1]
            return p.min + t * (p.max - p.min);
        });
    return points;
}

void Model::addSubstitution(const std::string& name, const ex& value) {
    const std::string prefix = (origin.empty() ? "" : origin + ": ") + "substitution '" + name + "'";
    if (system_ || matrix_) throw InputError(prefix + ": declare substitutions before the matrix or the equations");
    for (const auto& p : parameters_)
        if (p.isSignal() && value.has(p.symbol))
            throw InputError(prefix + " = " + toText(value) + " depends on the " + toString(p.role) + " '" + p.name +
                             "': a substitution stands for a parameter [Marcos et al., Lemma 2], so its value may "
                             "use parameters, constants and earlier substitutions only");
    const ex expanded = expandSubstitutions(value);
    std::vector<const Parameter*> used;
    for (const auto& p : parameters_)
        if (p.role != Role::Substituted && expanded.has(p.symbol)) used.push_back(&p);
    if (used.empty()) throw InputError(prefix + " = " + toText(value) + " has no parameter: give it as a constant");
    // The range: exact values at the sample points (the nominal first); points at a pole of the
    // definition are passed over.
    const std::vector<exmap> points = samplePoints(used);
    std::vector<numeric> values;
    for (std::size_t k = 0; k < points.size(); ++k) {
        try {
            const ex v = expanded.subs(points[k]);
            if (is_a<numeric>(v)) values.push_back(ex_to<numeric>(v));
        } catch (const std::domain_error&) {
        }
        if (k == 0 && values.empty()) throw InputError(prefix + " has a pole at the nominal point of its parameters");
    }
    const numeric nominal = values.front();
    numeric min = *std::min_element(values.begin(), values.end()),
            max = *std::max_element(values.begin(), values.end());
    if (min == max) {
        min -= 1;
        max += 1;
    }
    Parameter p{name, symbol(name), min, max, nominal, Role::Substituted, value};
    declare(name, p.symbol, "substitution");
    parameters_.push_back(p);
}

void Model::setDynamics(const std::vector<std::pair<std::string, std::string>>& dynamics,
                        const std::vector<std::pair<std::string, std::string>>& outputs) {
    const std::string prefix = origin.empty() ? "" : origin + ": ";
    requireOneKind("dynamics", !system_ && (!matrix_ || nonlinear_));  // new dynamics replace the old
    NonlinearSystem system;
    std::vector<symbol> states, inputs;
    for (std::size_t k = 0; k < parameters_.size(); ++k) {
        if (parameters_[k].role == Role::State) system.states.push_back(static_cast<int>(k));
        if (parameters_[k].role == Role::Input) system.inputs.push_back(static_cast<int>(k));
    }
    for (int k : system.states) states.push_back(parameters_[k].symbol);
    for (int k : system.inputs) inputs.push_back(parameters_[k].symbol);
    if (states.empty()) throw InputError(prefix + "'dynamics' needs at least one state ('states')");
    system.dynamics.assign(states.size(), ex());
    std::vector<bool> given(states.size(), false);
    for (const auto& [state, text] : dynamics) {
        const int index = parameterIndex(state);
        const auto at = std::find(system.states.begin(), system.states.end(), index);
        if (at == system.states.end())
            throw InputError(prefix + "dynamics: '" + state + "' is not a state (states are declared in 'states')");
        const std::size_t k = at - system.states.begin();
        if (given[k]) throw InputError(prefix + "dynamics: the state '" + state + "' has two equations");
        given[k] = true;
        system.dynamics[k] = parse(text, "dynamics of '" + state + "'");
    }
    for (std::size_t k = 0; k < states.size(); ++k)
        if (!given[k])
            throw InputError(prefix + "dynamics: the state '" + parameters_[system.states[k]].name +
                             "' has no equation");
    for (const auto& [name, text] : outputs) {
        if (!isIdentifier(name)) throw InputError(prefix + "output name '" + name + "' is not an identifier");
        if (std::find(system.outputNames.begin(), system.outputNames.end(), name) != system.outputNames.end())
            throw InputError(prefix + "output '" + name + "' is given twice");
        system.outputNames.push_back(name);
        system.outputs.push_back(parse(text, "output '" + name + "'"));
    }
    exvector equations = system.dynamics;
    equations.insert(equations.end(), system.outputs.begin(), system.outputs.end());
    AffineSplit split = affineSplit(equations, states, inputs);
    system.fictitiousInput = split.fictitiousInput;
    nonlinear_ = system;
    assignMatrix(split.matrix);
}

void Model::addTrim(const std::string& variable, const std::string& value) {
    const std::string prefix = origin.empty() ? "" : origin + ": ";
    if (!nonlinear_) throw InputError(prefix + "'trim' applies to a nonlinear model (one with 'dynamics')");
    const int index = parameterIndex(variable);
    if (index < 0 || !parameters_[index].isSignal())
        throw InputError(prefix + "trim: '" + variable + "' is not a state or an input");
    for (const auto& [k, v] : nonlinear_->trim)
        if (k == index) throw InputError(prefix + "trim: '" + variable + "' is trimmed twice");
    const ex e = parse(value, "trim of '" + variable + "'");
    if (e.has(parameters_[index].symbol))
        throw InputError(prefix + "trim of '" + variable + "' = " + toText(e) + " refers to " + variable + " itself");
    nonlinear_->trim.emplace_back(index, e);
}

std::string Model::entryLabel(const std::string& label, unsigned row, unsigned col) const {
    const std::string position = "(" + std::to_string(row + 1) + "," + std::to_string(col + 1) + ")";
    if (!nonlinear_ || label != "matrix") return (label == "matrix" ? matrixName : label) + " entry " + position;
    const auto& s = *nonlinear_;
    const std::string equation = row < s.states.size() ? "dynamics of '" + parameters_[s.states[row]].name + "'"
                                                       : "output '" + s.outputNames[row - s.states.size()] + "'";
    const std::size_t nx = s.states.size(), nu = s.inputs.size();
    const std::string column = col < nx ? "its coefficient of the state '" + parameters_[s.states[col]].name + "'"
                               : col < nx + nu
                                   ? "its coefficient of the input '" + parameters_[s.inputs[col - nx]].name + "'"
                                   : "its part affine in no state or input (u_f)";
    return equation + " (" + column + ", entry " + position + " of the matrix of Eq. (11))";
}

void Model::addConstant(const std::string& name, const Number& value) {
    declare(name, value.in(*this, "constant '" + name + "' ="), "constant");
}

numeric Model::parseNumber(const std::string& text, const std::string& where) const {
    const ex v = parse(text, where);
    if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
        throw InputError(where + " \"" + text + "\" is not a number");
    return ex_to<numeric>(v);
}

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
    setMatrix(parseMatrix(entries, "matrix"));
}

void Model::setMatrix(const GiNaC::matrix& entries) {
    requireOneKind("a matrix", !nonlinear_ && !system_);
    assignMatrix(entries);
}

void Model::requireOneKind(const std::string& kind, bool free) const {
    if (free) return;
    const std::string has = nonlinear_ ? "dynamics (a nonlinear model)" : system_ ? "a descriptor system" : "a matrix";
    throw InputError((origin.empty() ? "" : origin + ": ") + "the model '" + name_ + "' has " + has +
                     ", so it cannot " + "take " + kind +
                     " too: a model is one of a matrix, a descriptor system and a nonlinear model");
}

void Model::assignMatrix(const GiNaC::matrix& entries) {
    structuredMatrix_ = entries;
    GiNaC::matrix expanded = entries;
    if (hasSubstitutions())
        for (unsigned i = 0; i < expanded.rows(); ++i)
            for (unsigned j = 0; j < expanded.cols(); ++j) expanded(i, j) = expandSubstitutions(expanded(i, j));
    matrix_ = expanded;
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
    check(!hasSubstitutions(), "substitutions apply to matrix and nonlinear models, not to descriptor systems");
    check(s.A.cols() == n, "A must be square");
    check(s.E.rows() == n && s.E.cols() == n, "E must have the size of A");
    check(s.B.rows() == n, "B must have as many rows as A");
    check(s.C.cols() == n, "C must have as many columns as A");
    check(s.D.rows() == s.C.rows() && s.D.cols() == s.B.cols(), "D must be (rows of C) x (columns of B)");
    requireOneKind("a descriptor system", !matrix_ && !nonlinear_);
    system_ = s;
}

void Model::checkComplete() const {
    if (!matrix_ && !system_ && !nonlinear_)
        throw InputError("the model '" + name_ + "' has no matrix, descriptor system or dynamics yet (set_matrix)");
}

const GiNaC::matrix& Model::matrix() const {
    if (!matrix_) throw InputError("model '" + name_ + "' is a descriptor system, not a matrix");
    return *matrix_;
}

const GiNaC::matrix& Model::structuredMatrix() const {
    if (!structuredMatrix_) throw InputError("model '" + name_ + "' is a descriptor system, not a matrix");
    return *structuredMatrix_;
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

void checkNominalInside(const Parameter& p) {
    const numeric margin = std::min(p.nominal - p.min, p.max - p.nominal) / (p.max - p.min);
    if (margin.to_double() >= kNominalMargin) return;
    throw InputError(std::string(toString(p.role)) + " '" + p.name + "': the nominal value " + toText(p.nominal) +
                     " is at the end of its range [" + toText(p.min) + ", " + toText(p.max) +
                     "], so it cannot be normalized to [-1, 1] with the nominal at 0 (the map of Hecker "
                     "(2.31) would be constant); choose a nominal value inside the range, or do not normalize");
}

void Model::checkNominalPoint() const {
    exmap nominal;
    for (const auto& p : parameters_) {
        if (p.role != Role::Substituted) checkNominalInside(p);
        nominal[p.symbol] = p.nominal;
    }
    auto check = [&](const GiNaC::matrix& m, const std::string& label) {
        for (unsigned i = 0; i < m.rows(); ++i)
            for (unsigned j = 0; j < m.cols(); ++j) {
                try {
                    m(i, j).subs(nominal);
                } catch (const std::domain_error&) {
                    throw InputError((origin.empty() ? "" : origin + ": ") + entryLabel(label, i, j) +
                                     " has a pole at the nominal point, so the model cannot be "
                                     "normalized there (choose another nominal value)");
                }
            }
    };
    forEachMatrix(check);
}

void Model::checkRepresentable() const {
    const numeric beyondDouble = numeric(2).power(1024);
    // Beyond a double at the point (a pole counts as not beyond: the pole checks name it).
    auto beyond = [&](const ex& entry, const exmap& point) {
        try {
            const ex value = entry.subs(point);
            return is_a<numeric>(value) && abs(ex_to<numeric>(value)) >= beyondDouble;
        } catch (const std::domain_error&) {
            return false;
        }
    };
    exmap nominal;
    for (const auto& p : parameters_) nominal[p.symbol] = p.nominal;
    auto check = [&](const GiNaC::matrix& m, const std::string& label) {
        for (unsigned i = 0; i < m.rows(); ++i)
            for (unsigned j = 0; j < m.cols(); ++j) {
                const ex& entry = m(i, j);
                if (!beyond(entry, nominal)) continue;
                // x^1000 on [1, 10] overflows at its nominal point but is checked where x < 2.03: only
                // an entry beyond a double at every sample point of the box is refused.
                std::vector<const Parameter*> used;
                for (const auto& p : parameters_)
                    if (entry.has(p.symbol)) used.push_back(&p);
                const auto points = samplePoints(used);
                if (!std::all_of(points.begin(), points.end(), [&](const exmap& p) { return beyond(entry, p); }))
                    continue;
                const numeric v = abs(ex_to<numeric>(entry.subs(nominal)));
                const long decimals = std::lround((v.numer().int_length() - v.denom().int_length()) * 0.30103);
                throw InputError((origin.empty() ? "" : origin + ": ") + entryLabel(label, i, j) + " is about 10^" +
                                 std::to_string(decimals) +
                                 " at the nominal point and beyond the range of a double (1.8e308) at every "
                                 "sample point of the box: scale the parameters or the matrix");
            }
    };
    forEachMatrix(check);
}

Box Model::box() const {
    Box out;
    for (const auto& p : parameters_) {
        out.parameters.push_back(p.symbol);
        out.min.push_back(p.min);
        out.max.push_back(p.max);
    }
    return out;
}

std::string Model::checkPolesInBox() const {
    const Box box = this->box();
    std::vector<std::string> sampled;
    auto check = [&](const GiNaC::matrix& m, const std::string& label) {
        for (unsigned i = 0; i < m.rows(); ++i)
            for (unsigned j = 0; j < m.cols(); ++j) {
                const ex denominator = m(i, j).normal().numer_denom().op(1);
                if (is_a<numeric>(denominator)) continue;
                const ex factored = factor(denominator);
                const exvector factors =
                    is_a<mul>(factored) ? exvector(factored.begin(), factored.end()) : exvector{factored};
                const std::string entry = entryLabel(label, i, j);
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
        return ex_to<numeric>(model.parse(shortest(value.get<double>()), where));
    }
    if (value.is_string()) return model.parseNumber(value.get<std::string>(), where);
    throw InputError(where + " must be a number, not " +
                     (value.is_null() ? std::string("null") : std::string(value.type_name()) + " " + value.dump()));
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
const std::vector<std::string> kModelKeys{
    "name",          "source",  "parameters", "constants", "definitions",
    "substitutions", "matrix",  "system",     "states",    "inputs",
    "dynamics",      "outputs", "trim",       "published", "published_standard_form"};
const std::vector<std::string> kParameterKeys{"name", "min", "max", "nominal"};
const std::vector<std::string> kDefinitionKeys{"name", "value"};
const std::vector<std::string> kSystemKeys{"E", "A", "B", "C", "D"};

void checkKeys(const Json& object, const std::vector<std::string>& known, const std::string& where) {
    for (const auto& item : object.items()) {
        const std::string key = item.key();  // a name, not a structured binding: lambdas capture it
        if (std::find(known.begin(), known.end(), key) != known.end()) continue;
        // A known key the unknown one abbreviates ("nom") is the closest; else the fewest edits.
        const auto closest = closestName(key, known);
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

// Names first, so ranges given as strings cannot refer to parameters. States and inputs are read
// the same way (`key` says which list, `add` declares one).
using AddVariable = void (Model::*)(const std::string&, const Number&, const Number&, const Number&);
void readParameters(const Json& list, Model& model, const std::string& key = "parameters",
                    AddVariable add = &Model::addParameter) {
    if (!list.is_array()) throw InputError("'" + key + "' must be a list");
    const std::string what = key == "states" ? "state '" : key == "inputs" ? "input '" : "parameter '";
    for (const auto& p : list) {
        if (p.is_string()) {
            (model.*add)(p.get<std::string>(), -1, 1, 0);
            continue;
        }
        const std::string where = key + "[" + std::to_string(&p - &list[0]) + "]";
        if (!p.is_object())
            throw InputError(where + " must be a name or an object with 'name', 'min', 'max', not " + p.dump());
        if (!p.contains("name") || !p["name"].is_string())
            throw InputError(where + ".name must be a string" +
                             (p.contains("name") ? ", not " + p["name"].dump() : ""));
        const std::string name = p["name"].get<std::string>();
        checkKeys(p, kParameterKeys, what + name + "'");
        for (const char* bound : {"min", "max"})
            if (!p.contains(bound)) throw InputError(what + name + "': '" + bound + "' is missing");
        const numeric min = exactNumber(p["min"], what + name + "' min", model);
        const numeric max = exactNumber(p["max"], what + name + "' max", model);
        if (!(min < max)) throw InputError(what + name + "': min must be less than max");
        const numeric nominal =
            p.contains("nominal") ? exactNumber(p["nominal"], what + name + "' nominal", model) : (min + max) / 2;
        (model.*add)(name, min, max, nominal);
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

bool listed(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

// Definitions and substitutions: a definition is expanded where it is used, a substitution is
// realized on its own and substituted; --substitute and --expand move one to the other.
void readDefinitions(const Json& list, Model& model, const std::string& key, const ReadOptions& options,
                     std::vector<std::string>& seen) {
    if (!list.is_array()) throw InputError("'" + key + "' must be a list");
    const bool substitutions = key == "substitutions";
    for (const auto& d : list) {
        const std::string where = key + "[" + std::to_string(&d - &list[0]) + "]";
        if (!d.is_object() || !d.contains("name") || !d["name"].is_string() || !d.contains("value") ||
            !d["value"].is_string())
            throw InputError(where + " must be an object with a string 'name' and a string 'value', not " +
                             d.dump().substr(0, 80));
        const std::string name = d["name"].get<std::string>(), value = d["value"].get<std::string>();
        checkKeys(d, kDefinitionKeys, (substitutions ? "substitution '" : "definition '") + name + "'");
        seen.push_back(name);
        const bool substitute = substitutions ? !(listed(options.expand, name) || listed(options.expand, "all"))
                                              : listed(options.substitute, name);
        if (substitute) model.addSubstitution(name, value);
        else model.addDefinition(name, value);
    }
}

std::vector<std::pair<std::string, std::string>> equationList(const Json& object, const std::string& key) {
    if (!object.is_object()) throw InputError("'" + key + "' must be an object of equations, e.g. {\"x\": \"-x + u\"}");
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [name, value] : object.items()) {
        if (!value.is_string()) throw InputError(key + " '" + name + "' must be a string, not " + value.dump());
        out.emplace_back(name, value.get<std::string>());
    }
    return out;
}

// Names given to --substitute and --expand that the file does not have are errors.
void checkReadOptions(const ReadOptions& options, const std::vector<std::string>& definitions,
                      const std::vector<std::string>& substitutions) {
    auto names = [](const std::vector<std::string>& list) {
        std::string out;
        for (const auto& n : list) out += (out.empty() ? "" : ", ") + n;
        return out.empty() ? std::string("none") : out;
    };
    for (const auto& n : options.substitute)
        if (!listed(definitions, n))
            throw OptionError("{substitute}: '" + n +
                              "' is not a definition of the model (definitions: " + names(definitions) + ")");
    for (const auto& n : options.expand)
        if (n != "all" && !listed(substitutions, n))
            throw OptionError("{expand}: '" + n +
                              "' is not a substitution of the model (substitutions: " + names(substitutions) + ")");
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

Model readModelObject(const Json& j, const std::string& origin, const ReadOptions& options) {
    if (!j.is_object()) throw InputError("the model must be a JSON object");
    checkKeys(j, kModelKeys, "the model");
    if (j.contains("name") && !j["name"].is_string())
        throw InputError("'name' must be a string, not " + j["name"].dump().substr(0, 40));
    Model model(j.value("name", std::string("model")));
    model.origin = origin;
    if (j.contains("source") && j["source"].is_string()) model.source = j["source"].get<std::string>();
    const bool nonlinear = j.contains("dynamics");
    if (!j.contains("parameters") && !nonlinear) throw InputError("'parameters' is missing (a list of parameters)");
    if (j.contains("parameters")) readParameters(j["parameters"], model);
    for (const char* key : {"states", "inputs", "outputs", "trim"})
        if (j.contains(key) && !nonlinear)
            throw InputError(std::string("'") + key + "' belongs to a nonlinear model, which gives 'dynamics'");
    if (j.contains("states")) readParameters(j["states"], model, "states", &Model::addState);
    if (j.contains("inputs")) readParameters(j["inputs"], model, "inputs", &Model::addInput);
    if (j.contains("constants")) readConstants(j["constants"], model);
    std::vector<std::string> definitions, substitutions;
    if (j.contains("definitions")) readDefinitions(j["definitions"], model, "definitions", options, definitions);
    if (j.contains("substitutions"))
        readDefinitions(j["substitutions"], model, "substitutions", options, substitutions);
    checkReadOptions(options, definitions, substitutions);
    if (int(j.contains("matrix")) + int(j.contains("system")) + int(nonlinear) != 1)
        throw InputError("the model needs exactly one of 'matrix', 'system' and 'dynamics'");
    if (j.contains("matrix")) model.setMatrix(stringMatrix(j["matrix"], "matrix"));
    else if (j.contains("system")) readSystem(j["system"], model);
    else
        model.setDynamics(equationList(j["dynamics"], "dynamics"),
                          j.contains("outputs") ? equationList(j["outputs"], "outputs")
                                                : std::vector<std::pair<std::string, std::string>>{});
    if (j.contains("trim"))
        for (const auto& [variable, value] : equationList(j["trim"], "trim")) model.addTrim(variable, value);
    if (j.contains("published")) model.publishedJson = j["published"].dump();
    return model;
}

}  // namespace

namespace {
// Errors of a file start with its name.
template <class Read>
auto withOrigin(const std::string& origin, Read read) {
    try {
        return read();
    } catch (const Error& e) {
        const std::string what = e.what();
        if (what.rfind(origin + ":", 0) == 0) throw;
        throw InputError(origin + ": " + what);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(origin + ": " + e.what());
    }
}

}  // namespace

Model readModelText(const std::string& text, const std::string& origin, const ReadOptions& options) {
    const Json j = parseJson(text, origin);
    if (j.is_object() && j.contains("subsystems"))
        throw InputError(origin +
                         ": an interconnection (it names 'subsystems'), not a model: lfrc realize (or Python's "
                         "realize_interconnection) builds it; this command takes a model file");
    return withOrigin(origin, [&] { return readModelObject(j, origin, options); });
}

namespace {

std::string modelFileText(const std::string& path) {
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
    return buffer.str();
}

// --- Interconnection files (cas/interconnection.hpp) ---

const std::vector<std::string> kInterconnectionKeys{"name",       "source", "format", "uncertainties",
                                                    "subsystems", "inputs", "outputs"};
const std::vector<std::string> kUncertaintyKeys{"name", "kind", "nominal", "radius", "size", "bound"};
const std::vector<std::string> kSubsystemKeys{"name", "model", "gain", "uncertainty", "inputs", "outputs"};

std::string nameOf(const Json& j, const std::string& where) {
    if (!j.contains("name") || !j["name"].is_string() || j["name"].get<std::string>().empty())
        throw InputError(where + " needs a \"name\" (a string)");
    return j["name"].get<std::string>();
}

std::vector<std::string> signalList(const Json& j, const std::string& key, const std::string& where) {
    if (!j.contains(key)) throw InputError(where + ": '" + key + "' is missing (a list of signal names)");
    const Json& list = j[key];
    if (!list.is_array()) throw InputError(where + ": '" + key + "' must be a list of signal names");
    std::vector<std::string> names;
    for (const auto& name : list) {
        if (!name.is_string() || name.get<std::string>().empty())
            throw InputError(where + ": '" + key + "' holds " + name.dump().substr(0, 40) + ", not a signal name");
        names.push_back(name.get<std::string>());
    }
    return names;
}

double finiteNumber(const Json& j, const std::string& key, const std::string& where, std::optional<double> fallback) {
    if (!j.contains(key)) {
        if (fallback) return *fallback;
        throw InputError(where + ": '" + key + "' is missing");
    }
    if (!j[key].is_number() || !std::isfinite(j[key].get<double>()))
        throw InputError(where + ": '" + key + "' must be a finite number, not " + j[key].dump().substr(0, 40));
    return j[key].get<double>();
}

// A number, or [re, im] (as lfrc's reports write complex values).
std::complex<double> finiteComplex(const Json& j, const std::string& key, const std::string& where) {
    if (!j.contains(key) || !j[key].is_array()) return finiteNumber(j, key, where, std::nullopt);
    const Json& pair = j[key];
    const auto finite = [](const Json& x) { return x.is_number() && std::isfinite(x.get<double>()); };
    if (pair.size() != 2 || !finite(pair[0]) || !finite(pair[1]))
        throw InputError(where + ": '" + key + "' must be a finite number or [re, im] of them, not " +
                         pair.dump().substr(0, 40));
    return {pair[0].get<double>(), pair[1].get<double>()};
}

UncertaintyDeclaration readUncertainty(const Json& j) {
    if (!j.is_object()) throw InputError("an uncertainty must be an object, not " + j.dump().substr(0, 40));
    UncertaintyDeclaration u;
    u.name = nameOf(j, "an uncertainty");
    const std::string where = "uncertainty '" + u.name + "'";
    // A parameter of the system, named as the models' parameters are (the exports use it as a field).
    if (!isIdentifier(u.name)) throw InputError(where + ": the name is not an identifier");
    checkKeys(j, kUncertaintyKeys, where);
    u.kind = j.contains("kind") && j["kind"].is_string() ? j["kind"].get<std::string>() : std::string();
    if (u.kind == "complex") {
        u.nominal = finiteComplex(j, "nominal", where);
        u.radius = finiteNumber(j, "radius", where, std::nullopt);
        if (!(u.radius > 0)) throw InputError(where + ": 'radius' must be positive");
    } else if (u.kind == "full") {
        const auto dimension = [&](const Json& n) {
            if (!n.is_number_integer() || n.get<long long>() < 1 || n.get<long long>() > 1000)
                throw InputError(where + ": 'size' must be an integer from 1 to 1000 or [rows, cols] of them");
            return static_cast<long>(n.get<long long>());
        };
        if (!j.contains("size")) throw InputError(where + ": 'size' is missing (n, or [rows, cols])");
        const Json& size = j["size"];
        if (size.is_array() && size.size() != 2)
            throw InputError(where + ": 'size' must be an integer from 1 to 1000 or [rows, cols] of them");
        u.rows = dimension(size.is_array() ? size[0] : size);
        u.cols = dimension(size.is_array() ? size[1] : size);
        u.bound = finiteNumber(j, "bound", where, 1.0);
        if (!(u.bound > 0)) throw InputError(where + ": 'bound' must be positive");
    } else {
        throw InputError(where +
                         ": 'kind' must be \"complex\" or \"full\" (real parameters belong to the models), not " +
                         (j.contains("kind") ? j["kind"].dump().substr(0, 40) : std::string("missing")));
    }
    return u;
}

Subsystem readSubsystem(const Json& j, const Interconnection& whole) {
    if (!j.is_object()) throw InputError("a subsystem must be an object, not " + j.dump().substr(0, 40));
    Subsystem part;
    part.name = nameOf(j, "a subsystem");
    const std::string where = "subsystem '" + part.name + "'";
    checkKeys(j, kSubsystemKeys, where);
    if (int(j.contains("model")) + int(j.contains("gain")) + int(j.contains("uncertainty")) != 1)
        throw InputError(where + " needs exactly one of 'model', 'gain' and 'uncertainty'");
    try {
        if (j.contains("model") && j["model"].is_string()) {
            // Relative to the interconnection file's folder.
            const std::filesystem::path file = j["model"].get<std::string>();
            const std::filesystem::path folder = std::filesystem::path(whole.origin).parent_path();
            part.model = readModelFile((file.is_absolute() ? file : folder / file).string());
        } else if (j.contains("model")) {
            part.model = readModelObject(j["model"], whole.origin, {});
        } else if (j.contains("gain")) {
            Model gain(part.name);
            gain.setMatrix(stringMatrix(j["gain"], "gain"));
            part.model = std::move(gain);
        } else {
            if (!j["uncertainty"].is_string()) throw InputError("'uncertainty' must be the name of one");
            part.uncertainty = j["uncertainty"].get<std::string>();
            std::vector<std::string> declared;
            for (const auto& u : whole.uncertainties) declared.push_back(u.name);
            if (!whole.uncertainty(part.uncertainty))
                throw InputError("'" + part.uncertainty + "' is not a declared uncertainty" +
                                 didYouMean(part.uncertainty, declared));
        }
    } catch (const Error& e) {
        throw InputError(where + ": " + e.what());
    }
    part.inputs = signalList(j, "inputs", where);
    part.outputs = signalList(j, "outputs", where);
    return part;
}

Interconnection readInterconnectionObject(const Json& j, const std::string& origin) {
    checkKeys(j, kInterconnectionKeys, "the interconnection");
    Interconnection out;
    out.origin = origin;
    if (j.contains("name") && !j["name"].is_string())
        throw InputError("'name' must be a string, not " + j["name"].dump().substr(0, 40));
    out.name = j.value("name", std::string("interconnection"));
    if (j.contains("format") && j["format"] != 3)
        throw InputError("'format' is 3 for an interconnection, not " + j["format"].dump().substr(0, 40));
    if (j.contains("uncertainties")) {
        if (!j["uncertainties"].is_array()) throw InputError("'uncertainties' must be a list");
        for (const auto& u : j["uncertainties"]) {
            out.uncertainties.push_back(readUncertainty(u));
            for (std::size_t k = 0; k + 1 < out.uncertainties.size(); ++k)
                if (out.uncertainties[k].name == out.uncertainties.back().name)
                    throw InputError("two uncertainties are named '" + out.uncertainties.back().name + "'");
        }
    }
    if (!j["subsystems"].is_array() || j["subsystems"].empty())
        throw InputError("'subsystems' must be a non-empty list");
    for (const auto& part : j["subsystems"]) {
        out.subsystems.push_back(readSubsystem(part, out));
        for (std::size_t k = 0; k + 1 < out.subsystems.size(); ++k)
            if (out.subsystems[k].name == out.subsystems.back().name)
                throw InputError("two subsystems are named '" + out.subsystems.back().name + "'");
    }
    out.inputs = signalList(j, "inputs", "the interconnection");
    out.outputs = signalList(j, "outputs", "the interconnection");
    return out;
}

}  // namespace

const UncertaintyDeclaration* Interconnection::uncertainty(const std::string& wanted) const {
    for (const auto& u : uncertainties)
        if (u.name == wanted) return &u;
    return nullptr;
}

Model readModelFile(const std::string& path, const ReadOptions& options) {
    return readModelText(modelFileText(path), path, options);
}

std::variant<Model, Interconnection> readModelOrInterconnectionText(const std::string& text, const std::string& origin,
                                                                    const ReadOptions& options) {
    const Json j = parseJson(text, origin);
    if (!j.is_object() || !j.contains("subsystems")) return readModelText(text, origin, options);
    if (!options.substitute.empty() || !options.expand.empty())
        throw InputError(origin + ": an interconnection takes no --substitute or --expand (give them in its models)");
    return withOrigin(origin, [&] { return readInterconnectionObject(j, origin); });
}

std::variant<Model, Interconnection> readModelOrInterconnection(const std::string& path, const ReadOptions& options) {
    return readModelOrInterconnectionText(modelFileText(path), path, options);
}

Interconnection readInterconnectionFile(const std::string& path, const ReadOptions& options) {
    auto read = readModelOrInterconnection(path, options);
    if (auto* x = std::get_if<Interconnection>(&read)) return std::move(*x);
    throw InputError(path + ": not an interconnection (it names no 'subsystems')");
}

double Parameter::magnitude() const { return std::max({std::abs(min.to_double()), std::abs(max.to_double()), 1e-300}); }

}  // namespace lfrc::cas
