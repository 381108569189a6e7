#include "lfrc/cas/nonlinear.hpp"

#include <algorithm>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"

namespace lfrc::cas {
using namespace GiNaC;

namespace {

// The column of one monomial of a term's numerator (see AffineSplit), and the monomial divided by
// the variable of the column; `inputFreeDenominator` says whether f2(x) u is possible at all.
std::pair<std::size_t, ex> columnOfTerm(const ex& term, const std::vector<symbol>& states,
                                        const std::vector<symbol>& inputs, bool inputFreeDenominator) {
    int inputDegree = 0;
    std::size_t linearInput = inputs.size();
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        const int d = term.degree(inputs[k]);
        inputDegree += d;
        if (d == 1) linearInput = k;
    }
    if (inputFreeDenominator && inputDegree == 1 && linearInput < inputs.size())
        return {states.size() + linearInput, term / inputs[linearInput]};
    for (std::size_t k = 0; k < states.size(); ++k)
        if (term.degree(states[k]) > 0) return {k, term / states[k]};
    return {states.size() + inputs.size(), term};
}

}  // namespace

AffineSplit affineSplit(const exvector& equations, const std::vector<symbol>& states,
                        const std::vector<symbol>& inputs) {
    const std::size_t columns = states.size() + inputs.size() + 1;
    std::vector<exvector> coefficients(equations.size(), exvector(columns, 0));
    AffineSplit out;
    for (std::size_t i = 0; i < equations.size(); ++i) {
        // The terms as written, numerators distributed (u/(2 + x) stays one term, not x/(2 + x) + ...).
        const ex expanded = equations[i].expand();
        const exvector terms = is_a<add>(expanded) ? exvector(expanded.begin(), expanded.end()) : exvector{expanded};
        for (const auto& term : terms) {
            if (term.is_zero()) continue;
            const ex nd = term.numer_denom(), numerator = nd.op(0).expand();
            const bool inputFree =
                std::none_of(inputs.begin(), inputs.end(), [&](const symbol& u) { return nd.op(1).has(u); });
            // A monomial at a time, so that dividing by the column's variable leaves a polynomial.
            const exvector monomials =
                is_a<add>(numerator) ? exvector(numerator.begin(), numerator.end()) : exvector{numerator};
            for (const auto& monomial : monomials) {
                const auto [column, rest] = columnOfTerm(monomial, states, inputs, inputFree);
                coefficients[i][column] += rest / nd.op(1);
            }
        }
        for (auto& c : coefficients[i]) c = c.normal();
        out.fictitiousInput |= !coefficients[i].back().is_zero();
    }
    const std::size_t used = out.fictitiousInput ? columns : columns - 1;
    out.matrix = matrix(equations.size(), used);
    for (std::size_t i = 0; i < equations.size(); ++i) {
        ex product = 0;
        for (std::size_t j = 0; j < used; ++j) {
            out.matrix(i, j) = coefficients[i][j];
            product += coefficients[i][j] * (j < states.size()                   ? ex(states[j])
                                             : j < states.size() + inputs.size() ? ex(inputs[j - states.size()])
                                                                                 : ex(1));
        }
        LFRC_ASSERT((product - equations[i]).normal().is_zero(), "Eq. (11) must reproduce its equation");
    }
    return out;
}

std::string equilibriumName(const std::string& variable) { return variable + "_eq"; }

GiNaC::ex Linearization::atEquilibrium(const ex& e) const {
    // Trim expressions may use each other; each pass removes one level of them.
    auto hasTrimmed = [&](const ex& x) {
        return std::any_of(trimmed.begin(), trimmed.end(), [&](const auto& t) { return x.has(t.first); });
    };
    ex out = e;
    for (std::size_t pass = 0; pass <= trimmed.size() && hasTrimmed(out); ++pass) out = out.subs(trimmed);
    for (const auto& [t, v] : trimmed)
        if (out.has(t))
            throw InputError("trim: the trim expressions refer to each other in a cycle (through '" +
                             ex_to<symbol>(t).get_name() + "')");
    return out.subs(fixed).subs(renamed).normal();
}

namespace {
// A trimmed state or input against its declared range, at the sample points of the variables its
// trim uses (exactly): a constant trim outside it is an error, a family that leaves it a note.
void checkTrimRanges(Linearization& out, const Model& nonlinear) {
    for (const auto& [k, value] : nonlinear.nonlinear()->trim) {
        const Parameter& trimmed = nonlinear.parameters()[k];
        const ex family = out.model.expandSubstitutions(out.atEquilibrium(trimmed.symbol));
        const std::string range = "its range [" + toText(trimmed.min) + ", " + toText(trimmed.max) + "]";
        std::vector<const Parameter*> used;
        for (const auto& p : out.model.parameters())
            if (p.role != Role::Substituted && family.has(p.symbol)) used.push_back(&p);
        for (const exmap& point : samplePoints(used)) {
            ex v;
            try {
                v = family.subs(point);
            } catch (const std::domain_error&) {
                continue;  // a pole of the trim is reported with the Jacobian's
            }
            if (!is_a<numeric>(v)) continue;
            if (const numeric n = ex_to<numeric>(v); !n.is_real() || (n >= trimmed.min && n <= trimmed.max)) continue;
            if (used.empty()) throw InputError("trim: " + trimmed.name + " = " + toText(v) + " lies outside " + range);
            std::string at;
            for (const Parameter* p : used)
                at += (at.empty() ? "" : ", ") + p->name + " = " + toText(point.at(p->symbol));
            out.notes.push_back("trim " + trimmed.name + " = " + toText(v) + " at " + at + " lies outside " + range +
                                ": the equilibrium family leaves the model's declared domain there");
            break;
        }
    }
}
}  // namespace

Linearization linearization(const Model& nonlinear, const std::vector<std::pair<std::string, numeric>>& fixed) {
    if (!nonlinear.nonlinear())
        throw InputError("model '" + nonlinear.name() + "' has no 'dynamics': only a nonlinear model is linearized");
    const NonlinearSystem& system = *nonlinear.nonlinear();
    const auto& parameters = nonlinear.parameters();
    Linearization out{Model(nonlinear.name() + "_linearized"), {}, {}, {}, {}};
    Model& model = out.model;
    model.origin = nonlinear.origin;
    model.source = "the Jacobian of " + nonlinear.name() + " at a general equilibrium";
    model.matrixName = "the Jacobian [df/dx df/du; dg/dx dg/du]";
    for (const auto& [name, value] : fixed) {
        const bool isEquilibrium = name.size() > 3 && name.substr(name.size() - 3) == "_eq";
        int k = nonlinear.parameterIndex(name);
        if (k < 0 && isEquilibrium) k = nonlinear.parameterIndex(name.substr(0, name.size() - 3));
        if (k < 0 || !parameters[k].isSignal())
            throw OptionError("{at}: '" + name + "' is not a state or an input of " + nonlinear.name());
        for (const auto& [t, v] : system.trim)
            if (t == k) throw OptionError("{at}: '" + name + "' is trimmed (its value is the trim expression)");
        if (value < parameters[k].min || value > parameters[k].max)
            throw OptionError("{at}: " + name + " = " + toText(value) + " lies outside its range");
        out.fixed[parameters[k].symbol] = value;
    }
    for (const auto& [k, value] : system.trim) out.trimmed[parameters[k].symbol] = value;
    for (const auto& p : parameters) {
        if (p.role == Role::Substituted) {
            model.addSubstitution(p.name, p.definition.subs(out.renamed));
        } else if (p.role == Role::Parameter) {
            model.addParameter(p.name, p.min, p.max, p.nominal);
        } else if (p.isSignal() && !out.fixed.count(p.symbol) && !out.trimmed.count(p.symbol)) {
            model.addEquilibrium(equilibriumName(p.name), p.min, p.max, p.nominal);
        } else {
            continue;
        }
        out.renamed[p.symbol] = model.parameters().back().symbol;
    }
    checkTrimRanges(out, nonlinear);
    exvector equations = system.dynamics;
    equations.insert(equations.end(), system.outputs.begin(), system.outputs.end());
    std::vector<int> variables = system.states;
    variables.insert(variables.end(), system.inputs.begin(), system.inputs.end());
    // A pole at the equilibrium is the user's trim (or --at) putting it there: named, exit 1.
    auto equationName = [&](std::size_t i) {
        return i < system.states.size() ? "the dynamics of " + parameters[system.states[i]].name
                                        : "the output " + system.outputNames.at(i - system.states.size());
    };
    auto where = [&]() {
        std::string text;
        for (const auto& [k, value] : system.trim)
            text += (text.empty() ? "" : ", ") + parameters[k].name + " = " + toText(value);
        for (const auto& [name, value] : fixed) text += (text.empty() ? "" : ", ") + name + " = " + toText(value);
        return text.empty() ? std::string("the equilibrium") : "the equilibrium (trim and --at: " + text + ")";
    };
    matrix J(equations.size(), variables.size());
    for (std::size_t i = 0; i < equations.size(); ++i)
        for (std::size_t j = 0; j < variables.size(); ++j) {
            try {
                J(i, j) = out.atEquilibrium(equations[i].diff(parameters[variables[j]].symbol));
            } catch (const std::domain_error&) {  // GiNaC's division by zero in the substitution
                throw InputError("trim: the derivative of " + equationName(i) + " by " + parameters[variables[j]].name +
                                 " has a pole at " + where() + ", so the model cannot be linearized there");
            }
        }
    model.setMatrix(J);
    return out;
}

}  // namespace lfrc::cas
