// The MATLAB/Octave function file of an exported LFR: `lfr = name()` returns a struct, so no variable of
// the caller's is overwritten. Only what both understand: a function file with subfunctions after the
// main one, anonymous handles to them, struct(), sparse().
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <sstream>

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/export/escape.hpp"
#include "lfrc/realize/export/export.hpp"

namespace lfrc::realize {

namespace {

std::string number(double x) {
    if (std::isnan(x)) return "NaN";
    if (std::isinf(x)) return x > 0 ? "Inf" : "-Inf";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}
std::string number(std::complex<double> z) {
    return z.imag() == 0 ? number(z.real()) : "complex(" + number(z.real()) + ", " + number(z.imag()) + ")";
}

// A matrix literal, a row per line; zeros(r, c) when it is empty.
template <class Matrix>
std::string matrixLiteral(const Matrix& m, const std::string& indent = "    ") {
    if (m.size() == 0) return "zeros(" + std::to_string(m.rows()) + ", " + std::to_string(m.cols()) + ")";
    std::string out = "[";
    for (Index i = 0; i < m.rows(); ++i) {
        if (i) out += ";\n" + indent;
        for (Index j = 0; j < m.cols(); ++j) out += (j ? " " : "") + number(m(i, j));
    }
    return out + "]";
}

template <class T, class Show>
std::string joined(const std::vector<T>& items, Show show, const std::string& separator = ", ") {
    std::string out;
    for (std::size_t k = 0; k < items.size(); ++k) out += (k ? separator : "") + show(items[k]);
    return out;
}
// {'a', 'b'} or {4, 2}: the values of a struct array's field.
template <class T, class Show>
std::string cellOf(const std::vector<T>& items, Show show) {
    return "{" + joined(items, show) + "}";
}

// A block's value in a toolbox's Delta: the fixed blocks as eye and an integrator ss, a parameter's
// its uncertain object `object`, normalized by the map where it has one.
std::string toolboxBlock(const Block& b, const std::string& object, const std::optional<NormalizationMap>& map) {
    const std::string size = std::to_string(b.size);
    if (b.isConstant()) return "eye(" + size + ")";
    if (b.isIntegrator()) return "ss(zeros(" + size + "), eye(" + size + "), eye(" + size + "), 0)";
    if (!map) return object + " * eye(" + size + ")";
    return "((" + object + " - " + number(map->gamma) + ") / (" + number(map->alpha) + " - " + number(map->beta) +
           " * " + object + ")) * eye(" + size + ")";
}

// M and its parts, the fields every .m lfrc writes starts with.
std::string matrixFields(const Lfr& lfr) {
    return "result.M = " + matrixLiteral(lfr.M()) + ";\nresult.n = " + std::to_string(lfr.n()) +
           ";\nresult.A = result.M(1:result.n, 1:result.n); result.B = result.M(1:result.n, result.n+1:end);\n"
           "result.C = result.M(result.n+1:end, 1:result.n); result.D = result.M(result.n+1:end, result.n+1:end);\n";
}

// result.blocks: name, kind, size, parameter (its index, 0 for the fixed blocks), and a parameter
// block's range and map (NaN for the fixed blocks); then result.blk, mussv's structure.
std::string blocksStruct(const std::vector<Block>& blocks, const std::function<std::string(const Block&)>& nameOf,
                         const std::vector<ExportedParameter>& parameters) {
    auto field = [&](auto get) {
        return cellOf(blocks,
                      [&](const Block& b) { return b.ofParameter() ? number(get(parameters.at(b.param))) : "NaN"; });
    };
    std::ostringstream os;
    os << "result.blocks = struct('name', " << cellOf(blocks, [&](const Block& b) { return matlabString(nameOf(b)); })
       << ", 'kind', " << cellOf(blocks, [](const Block& b) { return matlabString(kindInfo(b.kind).word); })
       << ", ...\n    'size', " << cellOf(blocks, [](const Block& b) { return std::to_string(b.size); })
       << ", 'parameter', "
       << cellOf(blocks, [](const Block& b) { return std::to_string(b.ofParameter() ? b.param + 1 : 0); })
       << ", ...\n    'min', " << field([](const ExportedParameter& p) { return p.min; }) << ", 'max', "
       << field([](const ExportedParameter& p) { return p.max; }) << ", ...\n    'nominal', "
       << field([](const ExportedParameter& p) { return p.complexNominal(); }) << ", 'gamma', "
       << field([](const ExportedParameter& p) { return p.map.gamma; }) << ", ...\n    'alpha', "
       << field([](const ExportedParameter& p) { return p.map.alpha; }) << ", 'beta', "
       << field([](const ExportedParameter& p) { return p.map.beta; }) << ");\n";
    const Eigen::MatrixXd blk = mussvBlocks(blocks).cast<double>();
    os << "result.blk = " << (blk.rows() ? matrixLiteral(blk) : std::string("zeros(0, 2)")) << ";\n";
    return os.str();
}

// The Robust Control Toolbox's uss, where the toolbox exists (it is not part of Octave): `objects`
// makes the uncertain objects, `Delta` is their block diagonal.
std::string rctUss(const std::string& objects, const std::string& Delta, const std::string& what) {
    return "if exist('ureal') > 0  % Robust Control Toolbox: " + what + ", Delta, lft\n    try\n" + objects +
           "        result.uss = lft(blkdiag(" + Delta +
           "), result.M);\n    catch lfrc_error\n        warning('lfrc:rct', 'the Robust Control Toolbox object "
           "was not built: %s', lfrc_error.message);\n    end\nend\n";
}

}  // namespace

std::string matlabFunctionName(const std::string& path) {
    std::string stem = path.substr(path.find_last_of('/') + 1);
    if (stem.size() > 2 && stem.compare(stem.size() - 2, 2, ".m") == 0) stem.resize(stem.size() - 2);
    const bool valid = !stem.empty() && stem.size() <= 63 && std::isalpha(static_cast<unsigned char>(stem[0])) &&
                       std::all_of(stem.begin(), stem.end(),
                                   [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
    if (!valid)
        throw InputError("a .m file is a MATLAB function named as the file, and '" + printable(stem) +
                         "' is not a function name (letters, digits and _, a letter first, at most 63)");
    return stem;
}

namespace {
// The file's subfunctions: physical values (a vector in the order of `parameters`, or a struct by
// name) to the blocks' coordinates, Delta, Fu, and N for mussv. Fixed text: nothing of the user's.
constexpr const char* kSubfunctions = R"(
function t = lfrc_coordinates(lfr, p)
    names = {lfr.parameters.name};
    if isstruct(p)
        values = [lfr.parameters.nominal]';
        given = fieldnames(p);
        for k = 1:numel(given)
            i = find(strcmp(names, given{k}));
            if isempty(i)
                error('lfrc:name', '''%s'' is not a parameter of this LFR', given{k});
            end
            values(i) = p.(given{k});
        end
    else
        values = p(:);
        if numel(values) ~= numel(names)
            error('lfrc:values', 'Fu takes %d values (in the order of parameters) or a struct by name', numel(names));
        end
    end
    if lfr.normalized
        t = (values - [lfr.parameters.gamma]') ./ ([lfr.parameters.alpha]' - [lfr.parameters.beta]' .* values);
    else
        t = values;
    end
end

function G = lfrc_fu(lfr, p, s)
    if lfr.dynamic && nargin < 3
        error('lfrc:s', 'this LFR has an integrator block: Fu(p, s)');
    end
    if lfr.dynamic
        Delta = diag(lfr.pick * [1; lfrc_coordinates(lfr, p); 1 / s]);
    else
        Delta = diag(lfr.pick * [1; lfrc_coordinates(lfr, p)]);
    end
    G = lfr.D + lfr.C * Delta * ((eye(lfr.n) - lfr.A * Delta) \ lfr.B);
end

function N = lfrc_mussv(lfr, s)
    if ~lfr.normalized
        % mu wants |t| <= 1, and a constant block may not close without the parameter blocks
        error('lfrc:normalized', 'N is for mu analysis of a normalized LFR: export it with --normalize');
    end
    closed = find(lfr.pick(:, 1));
    value = ones(numel(closed), 1);
    if lfr.dynamic
        if nargin < 2
            error('lfrc:s', 'this LFR has an integrator block: N(s) closes it at s');
        end
        integrator = find(lfr.pick(:, end));
        closed = [closed; integrator];
        value = [value; ones(numel(integrator), 1) / s];
    end
    open = setdiff((1:lfr.n)', closed);
    rows = [open; lfr.n + (1:size(lfr.D, 1))'];
    columns = [open; lfr.n + (1:size(lfr.D, 2))'];
    Dc = diag(value);
    N = lfr.M(rows, columns) + ...
        lfr.M(rows, closed) * Dc * ((eye(numel(closed)) - lfr.M(closed, closed) * Dc) \ lfr.M(closed, columns));
end
)";
}  // namespace

std::string matlabFunction(const ExportedLfr& e, const std::string& functionName) {
    const Lfr& lfr = e.lfr;
    const bool dynamic = lfr.integratorSize() > 0;
    const std::size_t k = e.parameters.size();
    std::ostringstream os;
    os << "function result = " << functionName << "()\n"
       << "% LFR of the model '" << printable(e.model) << "' written by lfrc (method " << printable(e.method)
       << (e.normalized ? ", normalized to [-1, 1]" : "") << ").\n"
       << "% lfr = " << functionName << "() returns a struct; nothing of the caller's workspace is touched:\n"
       << "%   M = [A B; C D], A, B, C, D, n: G = Fu(M, Delta) = D + C*Delta*(I - A*Delta)^-1*B, Delta n x n\n"
       << "%   blocks: Delta = blkdiag(blocks(1).value*eye(blocks(1).size), ...); a parameter block holds "
       << (e.normalized ? "t = (p - gamma)/(alpha - beta*p) in [-1, 1]" : "the parameter p itself")
       << ",\n%     the block '1' the constant 1, the block '1/s' the integrator\n"
       << "%   parameters: name, min, max, nominal, gamma, alpha, beta\n"
       << "%   Fu(p" << (dynamic ? ", s" : "")
       << "): G at physical values p, a vector in the order of parameters or a struct by name\n"
       << "%     (missing ones at their nominal value)\n"
       << "%   blk, N(" << (dynamic ? "s" : "")
       << "): for mu analysis (mussv(N, blk) with a performance block): N is M with the\n"
       << "%     integrator closed at s and the constant block at 1, so that G = Fu(N, Delta) over the parameter\n"
       << "%     blocks alone; blk has a row [-r 0] per parameter block (real, repeated r times)"
       << (e.normalized ? "" : ";\n%     N needs the LFR normalized (--normalize): mu wants |t| <= 1") << "\n"
       << "%   check: points of lfrc's accuracy check (values, " << (dynamic ? "s, " : "")
       << "G: the model's values there), max_relative_error\n"
       << "%   uss (with the Robust Control Toolbox): lft(Delta, M) of one ureal per parameter\n";
    if (e.proof && e.proof->proved)
        os << "% M is the rounding to doubles of an LFR with rational entries (up to " << e.proof->largestBits
           << " bits; lfrc --exact --json\n% prints them) proved equal to the model: Fu = G exactly at every point "
              "of a grid of "
           << e.proof->points << " rational points.\n";
    else if (e.proof)
        os << "% M is the rounding to doubles of an LFR with rational entries, not proved: "
           << printable(e.proof->failure) << ".\n";
    os << matrixFields(lfr);
    os << "result.normalized = " << (e.normalized ? "true" : "false") << ";\n";
    os << "result.dynamic = " << (dynamic ? "true" : "false") << ";\n";
    auto field = [&](auto get) {
        return cellOf(e.parameters, [&](const ExportedParameter& p) { return number(get(p)); });
    };
    os << "result.parameters = struct('name', "
       << cellOf(e.parameters, [](const ExportedParameter& p) { return matlabString(p.name); }) << ", ...\n    'min', "
       << field([](const ExportedParameter& p) { return p.min; }) << ", 'max', "
       << field([](const ExportedParameter& p) { return p.max; }) << ", ...\n    'nominal', "
       << field([](const ExportedParameter& p) { return p.complexNominal(); }) << ", 'gamma', "
       << field([](const ExportedParameter& p) { return p.map.gamma; }) << ", ...\n    'alpha', "
       << field([](const ExportedParameter& p) { return p.map.alpha; }) << ", 'beta', "
       << field([](const ExportedParameter& p) { return p.map.beta; }) << ");\n";
    // The block list: name, size, and for parameter blocks the parameter's range and map.
    std::vector<Block> blocks = lfr.blocks();
    os << blocksStruct(
        blocks, [&](const Block& b) { return e.blockNames.at(&b - blocks.data()); },  // b is an element of blocks
        e.parameters);
    // Delta = diag(pick * [1; t; 1/s]): pick chooses each coordinate's value.
    std::vector<long> pick;
    for (const auto& b : blocks)
        for (Index q = 0; q < b.size; ++q)
            pick.push_back(b.isConstant() ? 1 : b.isIntegrator() ? static_cast<long>(k) + 2 : b.param + 2);
    os << "result.pick = full(sparse(1:result.n, "
       << (pick.empty() ? "zeros(1, 0)"
                        : "[" +
                              joined(
                                  pick, [](long x) { return std::to_string(x); }, " ") +
                              "]")
       << ", 1, result.n, " << k + (dynamic ? 2 : 1) << "));\n";
    // The check's points.
    const Index rows = lfr.rows(), cols = lfr.cols();
    const std::size_t count = e.samples.size();
    os << "result.check = struct('max_relative_error', " << number(e.maxRelativeError) << ");\n";
    Eigen::MatrixXd values(static_cast<Index>(count), static_cast<Index>(k));
    Eigen::VectorXcd s(static_cast<Index>(count));
    for (std::size_t q = 0; q < count; ++q) {
        for (std::size_t i = 0; i < k; ++i) values(q, i) = static_cast<double>(e.samples[q].values[i]);
        s(q) = e.samples[q].inverseS == 0.0 ? 0.0 : 1.0 / e.samples[q].inverseS;
    }
    os << "result.check.values = " << matrixLiteral(values) << ";\n";
    if (dynamic)
        os << "result.check.s = complex(" << matrixLiteral(Eigen::VectorXd(s.real())) << ", "
           << matrixLiteral(Eigen::VectorXd(s.imag())) << ");\n";
    os << "result.check.G = zeros(" << rows << ", " << cols << ", " << count << ");\n";
    for (std::size_t q = 0; q < count; ++q) {
        const Eigen::MatrixXcd& G = e.samples[q].model;
        os << "result.check.G(:, :, " << q + 1 << ") = ";
        if (dynamic)
            os << "complex(" << matrixLiteral(Eigen::MatrixXd(G.real())) << ", "
               << matrixLiteral(Eigen::MatrixXd(G.imag())) << ");\n";
        else os << matrixLiteral(Eigen::MatrixXd(G.real())) << ";\n";
    }
    // The handles capture the struct as it is here (without themselves).
    os << "result.Fu = @(varargin) lfrc_fu(result, varargin{:});\n"
       << "result.N = @(varargin) lfrc_mussv(result, varargin{:});\n";
    // The toolbox objects, where the toolboxes exist (neither is part of Octave).
    std::string objects;
    for (std::size_t i = 0; i < k; ++i) {
        const auto& p = e.parameters[i];
        objects += "        lfrc_ureal{" + std::to_string(i + 1) + "} = ureal(" + matlabString(p.name) + ", " +
                   number(p.nominal) + ", 'Range', [" + number(p.min) + " " + number(p.max) + "]);\n";
    }
    const auto modelBlock = [&](const std::string& object) {
        return [&e, object](const Block& b) {
            LFRC_ASSERT(b.kind == BlockKind::Real || !b.ofParameter(), "a model's LFR has real parameter blocks only");
            return toolboxBlock(
                b, object + "{" + std::to_string(b.param + 1) + "}",
                e.normalized && b.ofParameter() ? std::optional(e.parameters[b.param].map) : std::nullopt);
        };
    };
    os << rctUss(objects, joined(blocks, modelBlock("lfrc_ureal")), "ureal per parameter");
    if (!dynamic) {
        os << "if exist('lfr') > 0 && exist('minlfr') > 0  % LFR toolbox (ONERA): real scalar lfr objects\n"
           << "    try\n";
        for (std::size_t i = 0; i < k; ++i) {
            const auto& p = e.parameters[i];
            os << "        lfrc_lfr{" << i + 1 << "} = lfr(" << matlabString(p.name) << ", 'ltisr', 1, ["
               << number(p.min) << " " << number(p.max) << "], 'minmax');\n";
        }
        os << "        lfrc_D = blkdiag(" << joined(blocks, modelBlock("lfrc_lfr")) << ");\n"
           << "        result.lfr_toolbox = minlfr(result.D + result.C * lfrc_D * inv(eye(result.n) - result.A * "
              "lfrc_D) * result.B);\n"
           << "    catch lfrc_error\n"
           << "        warning('lfrc:lfr', 'the LFR-toolbox object was not built: %s', lfrc_error.message);\n"
           << "    end\n"
           << "end\n";
    }
    os << "end\n" << kSubfunctions;
    return os.str();
}

namespace {
// A complex matrix literal (real where it is real).
std::string complexLiteral(const Eigen::MatrixXcd& m) {
    if (m.imag().isZero(0)) return matrixLiteral(Eigen::MatrixXd(m.real()));
    return "complex(" + matrixLiteral(Eigen::MatrixXd(m.real())) + ", " + matrixLiteral(Eigen::MatrixXd(m.imag())) +
           ")";
}

// A system's subfunctions: Delta from the blocks at physical values by name, and Fu. Fixed text.
constexpr const char* kSystemSubfunctions = R"(
function value = lfrc_value(p, name, nominal)
    if isstruct(p) && isfield(p, name)
        value = p.(name);
    else
        value = nominal;
    end
end

function G = lfrc_system_fu(sys, p, s, full)
    if nargin < 2, p = struct(); end
    if nargin < 4, full = struct(); end
    if sys.dynamic && (nargin < 3 || isempty(s))
        error('lfrc:s', 'this system has an integrator block: Fu(p, s)');
    end
    names = [fieldnames(p); fieldnames(full)];
    for k = 1:numel(names)
        if ~any(strcmp({sys.parameters.name}, names{k}))
            error('lfrc:name', '''%s'' is not a parameter of this system', names{k});
        end
    end
    Delta = zeros(sys.n);
    at = 0;
    for k = 1:numel(sys.blocks)
        b = sys.blocks(k);
        r = b.size;
        switch b.kind
            case 'integrator'
                value = eye(r) / s;
            case 'constant'
                value = eye(r);
            case 'full'
                value = lfrc_value(full, b.name, zeros(r)) / b.alpha;
            otherwise
                delta = lfrc_value(p, b.name, b.nominal);
                value = (delta - b.gamma) / (b.alpha - b.beta * delta) * eye(r);
        end
        Delta(at+1:at+r, at+1:at+r) = value;
        at = at + r;
    end
    G = sys.D + sys.C * Delta * ((eye(sys.n) - sys.A * Delta) \ sys.B);
end

function N = lfrc_system_mussv(sys, s)
    % The fixed blocks closed at their values and each complex block shifted by its nominal coordinate
    % d0 ([Hecker, Lemma 2.8]): with X = (I - A D0)^-1, Fu(M, D0 + Delta) = Fu(N, Delta).
    if ~sys.normalized
        error('lfrc:normalized', 'N is for mu analysis of a normalized system: realize it with --normalize');
    end
    if sys.dynamic && (nargin < 2 || isempty(s))
        error('lfrc:s', 'this system has an integrator block: N(s)');
    end
    d0 = zeros(sys.n, 1);
    keep = true(sys.n, 1);
    at = 0;
    for k = 1:numel(sys.blocks)
        b = sys.blocks(k);
        in = at+1:at+b.size;
        switch b.kind
            case 'integrator'
                d0(in) = 1 / s;
                keep(in) = false;
            case 'constant'
                d0(in) = 1;
                keep(in) = false;
            case 'complex'
                d0(in) = (b.nominal - b.gamma) / (b.alpha - b.beta * b.nominal);
        end
        at = at + b.size;
    end
    X = (eye(sys.n) - sys.A * diag(d0)) \ [sys.A, sys.B];
    XA = X(:, 1:sys.n);
    XB = X(:, sys.n+1:end);
    CD = sys.C * diag(d0);
    N = [XA(keep, keep), XB(keep, :); sys.C(:, keep) + CD * XA(:, keep), sys.D + CD * XB];
end
)";
}  // namespace

std::string matlabSystemFunction(const std::string& name, const System& system, const InterconnectionCheck& check,
                                 const std::string& functionName) {
    const Lfr& lfr = system.lfr;
    const auto& blocks = lfr.blocks();
    std::ostringstream os;
    os << "function result = " << functionName << "()\n"
       << "% The uncertain system '" << printable(name) << "' written by lfrc (an interconnection, connected and "
       << "reduced).\n"
       << "% sys = " << functionName << "() returns a struct; nothing of the caller's workspace is touched:\n"
       << "%   M = [A B; C D], A, B, C, D, n: G = Fu(M, Delta) = D + C*Delta*(I - A*Delta)^-1*B, Delta n x n\n"
       << "%   blocks: name, kind (real, complex, full, integrator, constant), size, parameter, min, max,\n"
       << "%     nominal, gamma, alpha, beta: a parameter's block holds t = (p - gamma)/(alpha - beta*p), a full\n"
       << "%     block Delta/alpha (alpha its bound)\n"
       << "%   Fu(p, s, full): G at physical values p (a struct by name, complex for a complex parameter),\n"
       << "%     s for a dynamic system, full a struct of the full blocks' matrices (missing ones: nominal, 0)\n"
       << "%   blk: mussv's block structure ([-r 0] real, [r 0] complex, [r r] full)\n"
       << "%   normalized: every parameter's blocks hold its t by its map, a disc or [-1, 1] (N needs it)\n"
       << "%   N(s): mussv's matrix, G = Fu(N, Delta) over the parameter blocks, |t| <= 1: 1/s closed at s, 1 at 1,\n"
       << "%     a complex parameter's t centred at its nominal ((nominal - gamma)/alpha: not 0 where it is complex)\n"
       << "%   check: points of lfrc's check (values, full, s, G: the connected models' values there)\n"
       << "%   uss (with the Robust Control Toolbox): lft(Delta, M) of ureal, ucomplex and ultidyn objects\n";
    const bool normalized = std::all_of(system.parameters.begin(), system.parameters.end(),
                                        [](const UncertainParameter& p) { return p.normalization.has_value(); });
    os << matrixFields(lfr) << "result.dynamic = " << (system.dynamic() ? "true" : "false")
       << ";\nresult.normalized = " << (normalized ? "true" : "false") << ";\n";
    const auto& parameters = system.parameters;
    auto parameterField = [&](auto get) {
        return cellOf(parameters, [&](const UncertainParameter& p) { return number(get(p)); });
    };
    os << "result.parameters = struct('name', "
       << cellOf(parameters, [](const UncertainParameter& p) { return matlabString(p.name); }) << ", 'kind', "
       << cellOf(parameters, [](const UncertainParameter& p) { return matlabString(kindInfo(p.kind).word); })
       << ", ...\n    'size', " << parameterField([](const UncertainParameter& p) { return double(p.size); })
       << ", 'min', " << parameterField([](const UncertainParameter& p) { return p.min; }) << ", 'max', "
       << parameterField([](const UncertainParameter& p) { return p.max; }) << ", ...\n    'nominal', "
       << parameterField([](const UncertainParameter& p) { return p.complexNominal(); }) << ");\n";
    std::vector<ExportedParameter> exported;
    for (const auto& p : parameters) exported.push_back(exportedParameter(p));
    os << blocksStruct(
        blocks,
        [&](const Block& b) {
            return b.ofParameter() ? parameters.at(b.param).name : std::string(kindInfo(b.kind).name);
        },
        exported);
    // The check's points, one struct each (a full block's matrix in a cell, so struct() keeps it whole).
    os << "result.check.max_relative_error = " << number(check.maxRelativeError) << ";\n"
       << "result.check.points = cell(" << check.points.size() << ", 1);\n";
    for (std::size_t q = 0; q < check.points.size(); ++q) {
        const auto& point = check.points[q];
        std::vector<std::string> values, full;
        for (const auto& [parameter, value] : point.values)  // the scalars (full blocks are in point.full)
            values.push_back(matlabString(parameter) + ", " + complexLiteral(Eigen::MatrixXcd::Constant(1, 1, value)));
        for (const auto& [parameter, value] : point.full)
            full.push_back(matlabString(parameter) + ", {" + complexLiteral(value) + "}");
        const auto list = [](const std::string& x) { return x; };
        os << "result.check.points{" << q + 1 << "} = struct('values', struct(" << joined(values, list)
           << "), 'full', struct(" << joined(full, list) << "), 's', "
           << (point.s ? complexLiteral(Eigen::MatrixXcd::Constant(1, 1, *point.s)) : std::string("[]")) << ", 'G', "
           << complexLiteral(point.expected) << ");\n";
    }
    os << "result.Fu = @(varargin) lfrc_system_fu(result, varargin{:});\n"
       << "result.N = @(varargin) lfrc_system_mussv(result, varargin{:});\n";
    std::string objects;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const auto& p = parameters[i];
        objects += "        lfrc_u{" + std::to_string(i + 1) + "} = ";
        if (p.kind == BlockKind::Full)
            objects += "ultidyn(" + matlabString(p.name) + ", [" + std::to_string(p.rows) + " " +
                       std::to_string(p.cols) + "], 'Bound', " + number(p.max) + ");\n";
        else if (p.kind == BlockKind::Complex)
            objects += "ucomplex(" + matlabString(p.name) + ", " + number(p.complexNominal()) + ", 'Radius', " +
                       number(p.radius()) + ");\n";
        else
            objects += "ureal(" + matlabString(p.name) + ", " + number(p.nominal) + ", 'Range', [" + number(p.min) +
                       " " + number(p.max) + "]);\n";
    }
    const auto systemBlock = [&](const Block& b) {
        if (!b.ofParameter()) return toolboxBlock(b, "", std::nullopt);
        const auto& p = parameters.at(b.param);
        const std::string u = "lfrc_u{" + std::to_string(b.param + 1) + "}";
        const NormalizationMap m = exportedParameter(p).map;
        if (b.kind != BlockKind::Full) return toolboxBlock(b, u, m);
        if (p.rows == p.cols) return u + " / " + number(m.alpha);
        // rows x cols in its square block
        return "[" + u + " / " + number(m.alpha) + ", zeros(" + std::to_string(p.rows) + ", " +
               std::to_string(b.size - p.cols) + "); zeros(" + std::to_string(b.size - p.rows) + ", " +
               std::to_string(b.size) + ")]";
    };
    os << rctUss(objects, joined(blocks, systemBlock), "ureal, ucomplex, ultidyn per parameter") << "end\n"
       << kSystemSubfunctions;
    return os.str();
}

}  // namespace lfrc::realize
