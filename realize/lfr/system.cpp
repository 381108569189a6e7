#include "lfrc/realize/lfr/system.hpp"

#include <algorithm>
#include <cmath>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/cas/suggest.hpp"
#include "lfrc/realize/lfr/minimize.hpp"

namespace lfrc::realize {

namespace {

std::vector<std::string> numbered(const std::string& prefix, Index count) {
    std::vector<std::string> names;
    for (Index k = 0; k < count; ++k) names.push_back(prefix + std::to_string(k + 1));
    return names;
}

// The given names, or prefix1, prefix2, ... when none are given; InputError when they do not fit.
std::vector<std::string> signalNames(std::vector<std::string> names, const std::string& prefix, Index count,
                                     const std::string& what) {
    if (names.empty()) return numbered(prefix, count);
    if (static_cast<Index>(names.size()) != count)
        throw InputError(std::to_string(names.size()) + " " + what + " names for " + std::to_string(count) + " " +
                         what + "s");
    return names;
}

// The LFR with each parameter index p renamed newIndex[p] (the constant and integrator blocks stay).
Lfr reindexed(const Lfr& a, const std::vector<int>& newIndex) {
    std::vector<Block> blocks = a.blocks();
    for (auto& b : blocks)
        if (b.ofParameter()) b.param = newIndex.at(b.param);
    return Lfr(a.M(), std::move(blocks), a.rows(), a.cols());
}

bool sameParameter(const UncertainParameter& x, const UncertainParameter& y) {
    auto close = [](double u, double v) {
        return std::abs(u - v) <= 1e-12 * std::max({1.0, std::abs(u), std::abs(v)});
    };
    return x.kind == y.kind && x.size == y.size && x.rows == y.rows && x.cols == y.cols && close(x.min, y.min) &&
           close(x.max, y.max) && close(x.nominal, y.nominal) && close(x.nominalImag, y.nominalImag) &&
           x.normalization.has_value() == y.normalization.has_value();
}

// Two systems in one list of parameters, joined by name: a's list, then b's new names; b's LFR
// renumbered into it.
struct Joined {
    std::vector<UncertainParameter> parameters;
    Lfr a, b;
};
Joined joined(const System& a, const System& b) {
    Joined out{a.parameters, a.lfr, {}};
    std::vector<int> newIndex;
    for (const auto& p : b.parameters) {
        const int k = a.parameterIndex(p.name);
        if (k < 0) {
            newIndex.push_back(static_cast<int>(out.parameters.size()));
            out.parameters.push_back(p);
            continue;
        }
        if (!sameParameter(a.parameters[k], p))
            throw InputError("the parameter '" + p.name + "' is " + rangeText(a.parameters[k]) + " in one system and " +
                             rangeText(p) + " in the other");
        newIndex.push_back(k);
    }
    out.b = reindexed(b.lfr, newIndex);
    return out;
}

template <class T>
std::vector<T> concatenation(std::vector<T> x, const std::vector<T>& y) {
    x.insert(x.end(), y.begin(), y.end());
    return x;
}

void requireSize(bool fits, const std::string& what) {
    if (!fits) throw InputError(what);
}

std::string sizeText(const System& a) { return std::to_string(a.lfr.rows()) + " x " + std::to_string(a.lfr.cols()); }

// The LFR's value at each parameter's coordinate (t for a normalized one) of given physical values.
ComplexParameterValue coordinates(const System& a, const ParameterValues& values) {
    std::vector<std::complex<double>> at;
    for (const auto& p : a.parameters) at.push_back(p.complexNominal());
    std::vector<std::string> names;
    for (const auto& p : a.parameters) names.push_back(p.name);
    for (const auto& [name, value] : values) {
        const int k = a.parameterIndex(name);
        if (k < 0) throw InputError("'" + name + "' is not a parameter of the system" + cas::didYouMean(name, names));
        if (!std::isfinite(value.real()) || !std::isfinite(value.imag()))
            throw InputError("the value of '" + name + "' is not a finite number");
        if (a.parameters[k].kind == BlockKind::Full)
            throw InputError("'" + name + "' is a full block: its value is a matrix, not a number");
        if (value.imag() != 0 && a.parameters[k].kind != BlockKind::Complex)
            throw InputError("'" + name + "' is a real parameter; its value " + cas::shortest(value) + " is not real");
        at[k] = value;
    }
    for (std::size_t k = 0; k < at.size(); ++k)
        if (const auto& map = a.parameters[k].normalization) at[k] = map->inverse(at[k]);
    return [at](int p) { return at.at(p); };
}

// Each full block's value (Delta / bound where normalized), 0 where none is given.
FullBlockValue fullBlockValues(const System& a, const FullBlockValues& values) {
    std::vector<Eigen::MatrixXcd> at;
    std::vector<std::string> names;
    for (const auto& p : a.parameters) {
        at.push_back(Eigen::MatrixXcd::Zero(p.size, p.size));
        if (p.kind == BlockKind::Full) names.push_back(p.name);
    }
    for (const auto& [name, value] : values) {
        const int k = a.parameterIndex(name);
        if (k < 0 || a.parameters[k].kind != BlockKind::Full)
            throw InputError("'" + name + "' is not a full block of the system" + cas::didYouMean(name, names));
        const auto& p = a.parameters[k];
        const bool physical = value.rows() == p.rows && value.cols() == p.cols;
        if (!physical && !(value.rows() == p.size && value.cols() == p.size))
            throw InputError("the value of the full block '" + name + "' must be " + std::to_string(p.rows) + " x " +
                             std::to_string(p.cols) + ", not " + std::to_string(value.rows()) + " x " +
                             std::to_string(value.cols()));
        if (!value.allFinite()) throw InputError("the value of the full block '" + name + "' is not finite");
        at[k].topLeftCorner(value.rows(), value.cols()) = value;
        if (p.normalization) at[k] /= p.normalization->alpha;
    }
    return [at](int p) { return at.at(p); };
}

}  // namespace

std::complex<double> UncertainParameter::nominalCoordinate() const {
    return normalization ? normalization->inverse(complexNominal()) : complexNominal();
}

std::string rangeText(const UncertainParameter& p) {
    if (p.kind == BlockKind::Full)
        return "a full " + std::to_string(p.rows) + " x " + std::to_string(p.cols) + " block with norm at most " +
               cas::shortest(p.max);
    if (p.kind == BlockKind::Complex)
        return "complex, in the disc of radius " + cas::shortest(p.radius()) + " about " +
               cas::shortest(p.complexNominal());
    return "[" + cas::shortest(p.min) + ", " + cas::shortest(p.max) + "] (nominal " + cas::shortest(p.nominal) +
           (p.normalization ? ", normalized" : "") + ")";
}

int System::parameterIndex(const std::string& name) const {
    for (std::size_t k = 0; k < parameters.size(); ++k)
        if (parameters[k].name == name) return static_cast<int>(k);
    return -1;
}

System systemOf(const cas::Model& model, const Lfr& lfr, bool normalized, std::vector<std::string> inputs,
                std::vector<std::string> outputs) {
    System out{lfr,
               {},
               signalNames(std::move(inputs), "u", lfr.cols(), "input"),
               signalNames(std::move(outputs), "y", lfr.rows(), "output")};
    const auto maps = normalized ? normalizationMaps(model) : std::vector<NormalizationMap>{};
    for (std::size_t k = 0; k < model.parameters().size(); ++k) {
        const auto& p = model.parameters()[k];
        out.parameters.push_back({p.name, p.min.to_double(), p.max.to_double(), p.nominal.to_double(),
                                  normalized ? std::optional<NormalizationMap>(maps[k]) : std::nullopt});
    }
    return out;
}

System gain(const MatrixXd& D, std::vector<std::string> inputs, std::vector<std::string> outputs) {
    return {constantLfr(D),
            {},
            signalNames(std::move(inputs), "u", D.cols(), "input"),
            signalNames(std::move(outputs), "y", D.rows(), "output")};
}

System uncertainComplex(const std::string& name, std::complex<double> nominal, double radius, const std::string& input,
                        const std::string& output) {
    if (name.empty()) throw InputError("ucomplex: the parameter needs a name");
    if (!std::isfinite(nominal.real()) || !std::isfinite(nominal.imag()))
        throw InputError("ucomplex '" + name + "': the nominal value is not a finite number");
    if (!(radius > 0 && std::isfinite(radius)))
        throw InputError("ucomplex '" + name + "': the radius must be a positive number, not " + cas::shortest(radius));
    // delta = Re(nominal) + radius t': [Hecker, Example 2.1]'s elementary LFR, scaled and shifted, t' in
    // the disc of radius 1 about i Im(nominal) / radius (its imaginary part in M would make M complex).
    const double centre = nominal.real();
    MatrixXd M(2, 2);
    M << 0, 1, radius, centre;
    UncertainParameter p{
        name, centre - radius, centre + radius, centre, NormalizationMap{centre, radius, 0}, BlockKind::Complex};
    p.nominalImag = nominal.imag();
    return {Lfr(std::move(M), {Block(BlockLabel::complex(0), 1)}, 1, 1), {p}, {input}, {output}};
}

System uncertainFull(const std::string& name, Index rows, Index cols, double bound, std::vector<std::string> inputs,
                     std::vector<std::string> outputs) {
    if (name.empty()) throw InputError("ultidyn: the block needs a name");
    if (rows < 1 || rows > 100000 || cols < 1 || cols > 100000)
        throw InputError("ultidyn '" + name + "': the rows and columns must be from 1 to 100000");
    if (!(bound > 0 && std::isfinite(bound)))
        throw InputError("ultidyn '" + name + "': the bound must be a positive number, not " + cas::shortest(bound));
    // G = bound * [I 0] Delta_n [I; 0]: z = [u; 0], y = bound * w's first rows (Delta_n k x k).
    const Index k = std::max(rows, cols);
    MatrixXd M = MatrixXd::Zero(k + rows, k + cols);
    M.block(0, k, cols, cols).setIdentity();
    M.block(k, 0, rows, rows) = bound * MatrixXd::Identity(rows, rows);
    UncertainParameter p{name, 0.0, bound, 0.0, NormalizationMap{0, bound, 0}, BlockKind::Full, k};
    p.rows = rows;
    p.cols = cols;
    return {Lfr(std::move(M), {Block(BlockLabel::full(0), k)}, rows, cols),
            {p},
            signalNames(std::move(inputs), "u", cols, "input"),
            signalNames(std::move(outputs), "y", rows, "output")};
}

System series(const System& a, const System& b) {
    requireSize(a.lfr.rows() == b.lfr.cols(), "series: the first system's " + std::to_string(a.lfr.rows()) +
                                                  " outputs cannot drive the second's " + std::to_string(b.lfr.cols()) +
                                                  " inputs");
    Joined j = joined(a, b);
    return {multiply(j.b, j.a), j.parameters, a.inputs, b.outputs};
}

System parallel(const System& a, const System& b) {
    requireSize(a.lfr.rows() == b.lfr.rows() && a.lfr.cols() == b.lfr.cols(),
                "parallel: systems of sizes " + sizeText(a) + " and " + sizeText(b));
    Joined j = joined(a, b);
    return {add(j.a, j.b), j.parameters, a.inputs, a.outputs};
}

System append(const System& a, const System& b) {
    Joined j = joined(a, b);
    return {blockDiagonal({j.a, j.b}), j.parameters, concatenation(a.inputs, b.inputs),
            concatenation(a.outputs, b.outputs)};
}

System horizontal(const System& a, const System& b) {
    requireSize(a.lfr.rows() == b.lfr.rows(), "[a b]: systems of sizes " + sizeText(a) + " and " + sizeText(b));
    Joined j = joined(a, b);
    return {columns({j.a, j.b}), j.parameters, concatenation(a.inputs, b.inputs), a.outputs};
}

System vertical(const System& a, const System& b) {
    requireSize(a.lfr.cols() == b.lfr.cols(), "[a; b]: systems of sizes " + sizeText(a) + " and " + sizeText(b));
    Joined j = joined(a, b);
    return {rows({j.a, j.b}), j.parameters, a.inputs, concatenation(a.outputs, b.outputs)};
}

System inverse(const System& a) {
    requireSize(a.lfr.rows() == a.lfr.cols(), "inverse of a non-square system (" + sizeText(a) + ")");
    return {inverse(a.lfr), a.parameters, a.outputs, a.inputs};
}

System negate(const System& a) { return {negate(a.lfr), a.parameters, a.inputs, a.outputs}; }

System operator+(const System& a, const System& b) { return parallel(a, b); }
System operator-(const System& a, const System& b) { return parallel(a, negate(b)); }
System operator*(const System& a, const System& b) { return series(b, a); }
System operator-(const System& a) { return negate(a); }

System feedback(const System& forward, const System& back, int sign) {
    const Index m = forward.lfr.cols(), p = forward.lfr.rows();
    requireSize(back.lfr.cols() == p && back.lfr.rows() == m, "feedback: a " + sizeText(forward) + " system needs a " +
                                                                  std::to_string(m) + " x " + std::to_string(p) +
                                                                  " feedback, not " + sizeText(back));
    if (sign != 1 && sign != -1) throw InputError("feedback: the sign is +1 or -1, not " + std::to_string(sign));
    const System both = append(forward, back);
    MatrixXd F = MatrixXd::Zero(m + p, p + m), E = MatrixXd::Zero(m + p, m), select = MatrixXd::Zero(p, p + m);
    F.block(0, p, m, m) = sign * MatrixXd::Identity(m, m);  // u = r + sign * back's output
    F.block(m, 0, p, p).setIdentity();                      // back's input = y
    E.topRows(m).setIdentity();
    select.leftCols(p).setIdentity();
    return {interconnect(both.lfr, F, E, select), both.parameters, forward.inputs, forward.outputs};
}

System lft(const System& a, const System& b, Index nu, Index ny) {
    const Index ma = a.lfr.cols(), pa = a.lfr.rows(), mb = b.lfr.cols(), pb = b.lfr.rows();
    requireSize(nu >= 0 && ny >= 0 && nu <= ma && nu <= pb && ny <= pa && ny <= mb,
                "lft: nu = " + std::to_string(nu) + " and ny = " + std::to_string(ny) +
                    " do not fit systems of sizes " + sizeText(a) + " and " + sizeText(b));
    const System both = append(a, b);
    const Index inputs = ma - nu + mb - ny, outputs = pa - ny + pb - nu;
    MatrixXd F = MatrixXd::Zero(ma + mb, pa + pb), E = MatrixXd::Zero(ma + mb, inputs),
             select = MatrixXd::Zero(outputs, pa + pb);
    F.block(ma - nu, pa, nu, nu).setIdentity();  // a's last nu inputs = b's first nu outputs
    F.block(ma, pa - ny, ny, ny).setIdentity();  // b's first ny inputs = a's last ny outputs
    E.topLeftCorner(ma - nu, ma - nu).setIdentity();
    E.bottomRightCorner(mb - ny, mb - ny).setIdentity();
    select.topLeftCorner(pa - ny, pa - ny).setIdentity();
    select.bottomRightCorner(pb - nu, pb - nu).setIdentity();
    std::vector<std::string> in(a.inputs.begin(), a.inputs.end() - nu), out(a.outputs.begin(), a.outputs.end() - ny);
    in.insert(in.end(), b.inputs.begin() + ny, b.inputs.end());
    out.insert(out.end(), b.outputs.begin() + nu, b.outputs.end());
    return {interconnect(both.lfr, F, E, select), both.parameters, in, out};
}

Wiring connectionWiring(const std::vector<std::string>& partInputs, const std::vector<std::string>& partOutputs,
                        const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
    const Index m = static_cast<Index>(partInputs.size()), p = static_cast<Index>(partOutputs.size());
    auto position = [](const std::vector<std::string>& names, const std::string& name) {
        return static_cast<Index>(std::find(names.begin(), names.end(), name) - names.begin());
    };
    for (Index i = 0; i < p; ++i)
        if (position(partOutputs, partOutputs[i]) != i)
            throw InputError("connect: two outputs are named '" + partOutputs[i] + "' (an output drives a signal)");
    Wiring w{MatrixXd::Zero(m, p), MatrixXd::Zero(m, static_cast<Index>(inputs.size())),
             MatrixXd::Zero(static_cast<Index>(outputs.size()), p)};
    for (std::size_t e = 0; e < inputs.size(); ++e) {
        if (position(inputs, inputs[e]) != static_cast<Index>(e))
            throw InputError("connect: the input '" + inputs[e] + "' is named twice");
        if (position(partInputs, inputs[e]) == m)
            throw InputError("connect: '" + inputs[e] + "' is not an input of the systems" +
                             cas::didYouMean(inputs[e], partInputs));
        if (position(partOutputs, inputs[e]) < p)
            throw InputError("connect: '" + inputs[e] + "' is an output of a system, not an input of the whole");
    }
    for (Index j = 0; j < m; ++j) {
        const Index driver = position(partOutputs, partInputs[j]), external = position(inputs, partInputs[j]);
        if (driver < p) w.F(j, driver) = 1;
        else if (external < static_cast<Index>(inputs.size())) w.E(j, external) = 1;
        else
            throw InputError("connect: the input '" + partInputs[j] +
                             "' is driven by no output and is not an input of the whole");
    }
    for (std::size_t o = 0; o < outputs.size(); ++o) {
        const Index i = position(partOutputs, outputs[o]);
        if (i == p)
            throw InputError("connect: '" + outputs[o] + "' is not an output of the systems" +
                             cas::didYouMean(outputs[o], partOutputs));
        w.select(static_cast<Index>(o), i) = 1;
    }
    return w;
}

System connect(const std::vector<System>& systems, const std::vector<std::string>& inputs,
               const std::vector<std::string>& outputs) {
    if (systems.empty()) throw InputError("connect: no systems");
    System all = systems[0];
    for (std::size_t k = 1; k < systems.size(); ++k) all = append(all, systems[k]);
    const Wiring w = connectionWiring(all.inputs, all.outputs, inputs, outputs);
    return {interconnect(all.lfr, w.F, w.E, w.select), all.parameters, inputs, outputs};
}

System substitute(const System& a, const std::map<std::string, double>& values) {
    for (const auto& [name, value] : values)
        if (const int k = a.parameterIndex(name); k >= 0 && a.parameters[k].kind == BlockKind::Full)
            throw InputError("usubs: the full block '" + name + "' is not fixed by a number");
    const auto coordinate = coordinates(a, ParameterValues(values.begin(), values.end()));
    std::vector<int> newIndex;
    std::vector<UncertainParameter> kept;
    for (const auto& p : a.parameters) {
        newIndex.push_back(values.count(p.name) ? -1 : static_cast<int>(kept.size()));
        if (!values.count(p.name)) kept.push_back(p);
    }
    const Lfr closed = closeBlocks<double>(a.lfr, [&](const BlockLabel& label) -> std::optional<double> {
        if (label.ofParameter() && newIndex.at(label.param) < 0) return coordinate(label.param).real();
        return std::nullopt;
    });
    return {reindexed(closed, newIndex), kept, a.inputs, a.outputs};
}

System minimal(const System& a, double tolerance) {
    // A tolerance that is not in (0, 1) (NaN removed every direction) would not be a reduction.
    if (!(tolerance > 0 && tolerance < 1))
        throw InputError("minimal: the rank tolerance must be a number in (0, 1), not " + cas::shortest(tolerance));
    const auto scale = [&a](int p) {
        const auto& q = a.parameters.at(p);
        return q.normalization ? 1.0 : std::max({std::abs(q.min), std::abs(q.max), 1e-300});
    };
    return {minimizeNd(a.lfr, tolerance, scale), a.parameters, a.inputs, a.outputs};
}

MuProblem muProblem(const System& a, std::optional<std::complex<double>> s) {
    const std::complex<double> inverseS = integratorValue(a.lfr, s);
    for (const auto& b : a.lfr.blocks())
        if (b.ofParameter() && !a.parameters.at(b.param).normalization)
            throw InputError("mu analysis needs the system normalized (its blocks in [-1, 1]); '" +
                             a.parameters[b.param].name + "' is not");
    const ComplexLfr complex(a.lfr.M().cast<std::complex<double>>(), a.lfr.blocks(), a.lfr.rows(), a.lfr.cols());
    const ComplexLfr closed = closeBlocks<std::complex<double>>(complex, [&](const BlockLabel& label) {
        return label.isIntegrator() ? std::optional<std::complex<double>>(inverseS) : std::nullopt;
    });
    // mussv's blocks are discs about 0: a complex nominal's coordinates shifted there.
    std::vector<std::complex<double>> centres;
    for (const auto& p : a.parameters)
        centres.push_back(p.kind == BlockKind::Complex ? p.nominalCoordinate() : std::complex<double>(0));
    const bool offCentre = std::any_of(centres.begin(), centres.end(), [](auto c) { return c != 0.0; });
    const ComplexLfr mu = offCentre ? centred(closed, centres) : closed;
    MuProblem out{mu.M(), mussvBlocks(mu.blocks()), {}};
    for (const auto& b : mu.blocks()) out.blockNames.push_back(a.parameters.at(b.param).name);
    return out;
}

Eigen::MatrixXcd evaluate(const System& a, const ParameterValues& values, std::optional<std::complex<double>> s,
                          const FullBlockValues& fullValues) {
    const std::complex<double> inverseS = integratorValue(a.lfr, s);
    const auto full = fullBlockValues(a, fullValues);
    return Evaluator(a.lfr).at(coordinates(a, values), inverseS, full);
}

std::vector<Eigen::MatrixXcd> frequencyResponse(const System& a, const std::vector<std::complex<double>>& s,
                                                const ParameterValues& values, const FullBlockValues& fullValues) {
    const auto coordinate = coordinates(a, values);
    const auto full = fullBlockValues(a, fullValues);
    std::vector<Eigen::MatrixXcd> response;
    const Evaluator evaluator(a.lfr);
    for (const auto& at : s) response.push_back(evaluator.at(coordinate, integratorValue(a.lfr, at), full));
    return response;
}

}  // namespace lfrc::realize
