// The MATLAB/Octave script of an exported LFR. Only what both understand: anonymous functions (a
// script's local functions must come last in MATLAB and first in Octave), struct(), sparse().
#include <cmath>
#include <cstdio>
#include <sstream>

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

// The value of one block in a toolbox's Delta, given how a parameter is written there.
std::string toolboxBlock(const ExportedLfr& e, const Block& b, const std::string& parameterObject) {
    const std::string size = std::to_string(b.size);
    if (b.param == kConstantBlock) return "eye(" + size + ")";
    if (b.param == kIntegratorBlock) return "ss(zeros(" + size + "), eye(" + size + "), eye(" + size + "), 0)";
    const std::string p = parameterObject + "{" + std::to_string(b.param + 1) + "}";
    if (!e.normalized) return p + " * eye(" + size + ")";
    const auto& m = e.parameters[b.param].map;
    return "((" + p + " - " + number(m.gamma) + ") / (" + number(m.alpha) + " - " + number(m.beta) + " * " + p +
           ")) * eye(" + size + ")";
}

}  // namespace

std::string matlabScript(const ExportedLfr& e) {
    const Lfr& lfr = e.lfr;
    const bool dynamic = lfr.blockSize(kIntegratorBlock) > 0;
    const std::size_t k = e.parameters.size();
    std::ostringstream os;
    os << "% LFR of the model '" << printable(e.model) << "' written by lfrc (method " << printable(e.method)
       << (e.normalized ? ", normalized to [-1, 1]" : "") << ").\n"
       << "% G = Fu(M, Delta) = D + C*Delta*(I - A*Delta)^-1*B, M = [A B; C D],\n"
       << "% Delta = blkdiag(blocks(1).value*eye(blocks(1).size), ...): a parameter block holds "
       << (e.normalized ? "t = (p - gamma)/(alpha - beta*p) in [-1, 1]" : "the parameter p itself")
       << ",\n% the block '1' the constant 1, the block '1/s' the integrator.\n"
       << "% Run it (run('file.m') or source) to define M, A, B, C, D, blocks, parameters, normalized,\n"
       << "% Fu (G at physical parameter values p, in the order of `parameters`" << (dynamic ? ", and s" : "")
       << ") and check (points of lfrc's accuracy check with the model's values there).\n";
    if (e.proof && e.proof->proved)
        os << "% M is the rounding to doubles of an LFR with rational entries (up to " << e.proof->largestBits
           << " bits; lfrc --exact --json\n% prints them) proved equal to the model: Fu = G exactly at every point "
              "of a grid of "
           << e.proof->points << " rational points.\n";
    else if (e.proof)
        os << "% M is the rounding to doubles of an LFR with rational entries, not proved: "
           << printable(e.proof->failure) << ".\n";
    os << "M = " << matrixLiteral(lfr.M()) << ";\n";
    os << "lfrc_n = " << lfr.n() << ";\n";
    os << "A = M(1:lfrc_n, 1:lfrc_n); B = M(1:lfrc_n, lfrc_n+1:end);\n"
       << "C = M(lfrc_n+1:end, 1:lfrc_n); D = M(lfrc_n+1:end, lfrc_n+1:end);\n";
    os << "normalized = " << (e.normalized ? "true" : "false") << ";\n";
    std::vector<double> gamma, alpha, beta;
    for (const auto& p : e.parameters) {
        gamma.push_back(p.map.gamma);
        alpha.push_back(p.map.alpha);
        beta.push_back(p.map.beta);
    }
    auto field = [&](auto get) {
        return cellOf(e.parameters, [&](const ExportedParameter& p) { return number(get(p)); });
    };
    os << "parameters = struct('name', "
       << cellOf(e.parameters, [](const ExportedParameter& p) { return matlabString(p.name); }) << ", ...\n    'min', "
       << field([](const ExportedParameter& p) { return p.min; }) << ", 'max', "
       << field([](const ExportedParameter& p) { return p.max; }) << ", ...\n    'nominal', "
       << field([](const ExportedParameter& p) { return p.nominal; }) << ", 'gamma', "
       << field([](const ExportedParameter& p) { return p.map.gamma; }) << ", ...\n    'alpha', "
       << field([](const ExportedParameter& p) { return p.map.alpha; }) << ", 'beta', "
       << field([](const ExportedParameter& p) { return p.map.beta; }) << ");\n";
    // The block list: name, size, and for parameter blocks the parameter's range and map.
    std::vector<Block> blocks = lfr.blocks();
    auto blockField = [&](auto get) {
        return cellOf(blocks,
                      [&](const Block& b) { return b.param >= 0 ? number(get(e.parameters[b.param])) : "NaN"; });
    };
    os << "blocks = struct('name', " << cellOf(e.blockNames, matlabString) << ", ...\n    'size', "
       << cellOf(blocks, [](const Block& b) { return std::to_string(b.size); }) << ", 'parameter', "
       << cellOf(blocks, [](const Block& b) { return std::to_string(b.param >= 0 ? b.param + 1 : 0); })
       << ", ...\n    'min', " << blockField([](const ExportedParameter& p) { return p.min; }) << ", 'max', "
       << blockField([](const ExportedParameter& p) { return p.max; }) << ", ...\n    'nominal', "
       << blockField([](const ExportedParameter& p) { return p.nominal; }) << ", 'gamma', "
       << blockField([](const ExportedParameter& p) { return p.map.gamma; }) << ", ...\n    'alpha', "
       << blockField([](const ExportedParameter& p) { return p.map.alpha; }) << ", 'beta', "
       << blockField([](const ExportedParameter& p) { return p.map.beta; }) << ");\n";
    // Delta = diag(S * [1; t; 1/s]): S picks each coordinate's value.
    std::vector<long> pick;
    for (const auto& b : blocks)
        for (Index q = 0; q < b.size; ++q)
            pick.push_back(b.param == kConstantBlock     ? 1
                           : b.param == kIntegratorBlock ? static_cast<long>(k) + 2
                                                         : b.param + 2);
    os << "lfrc_S = full(sparse(1:lfrc_n, "
       << (pick.empty() ? "zeros(1, 0)"
                        : "[" +
                              joined(
                                  pick, [](long x) { return std::to_string(x); }, " ") +
                              "]")
       << ", 1, lfrc_n, " << k + (dynamic ? 2 : 1) << "));\n";
    os << "lfrc_gamma = " << matrixLiteral(Eigen::Map<const Eigen::RowVectorXd>(gamma.data(), static_cast<Index>(k)))
       << "'; lfrc_alpha = " << matrixLiteral(Eigen::Map<const Eigen::RowVectorXd>(alpha.data(), static_cast<Index>(k)))
       << "'; lfrc_beta = " << matrixLiteral(Eigen::Map<const Eigen::RowVectorXd>(beta.data(), static_cast<Index>(k)))
       << "';\n";
    if (e.normalized) os << "lfrc_t = @(p) (p(:) - lfrc_gamma) ./ (lfrc_alpha - lfrc_beta .* p(:));\n";
    else os << "lfrc_t = @(p) p(:);\n";
    const std::string args = dynamic ? "(p, s)" : "(p)", extra = dynamic ? "; 1 ./ s" : "";
    os << "lfrc_Delta = @" << args << " diag(lfrc_S * [1; lfrc_t(p)" << extra << "]);\n";
    os << "Fu = @" << args << " D + C * lfrc_Delta" << args << " * ((eye(lfrc_n) - A * lfrc_Delta" << args
       << ") \\ B);\n";
    // The check's points.
    const Index rows = lfr.rows(), cols = lfr.cols();
    const std::size_t count = e.samples.size();
    os << "check = struct('max_relative_error', " << number(e.maxRelativeError) << ");\n";
    Eigen::MatrixXd values(static_cast<Index>(count), static_cast<Index>(k));
    Eigen::VectorXcd s(static_cast<Index>(count));
    for (std::size_t q = 0; q < count; ++q) {
        for (std::size_t i = 0; i < k; ++i) values(q, i) = static_cast<double>(e.samples[q].values[i]);
        s(q) = e.samples[q].inverseS == 0.0 ? 0.0 : 1.0 / e.samples[q].inverseS;
    }
    os << "check.values = " << matrixLiteral(values) << ";\n";
    if (dynamic)
        os << "check.s = complex(" << matrixLiteral(Eigen::VectorXd(s.real())) << ", "
           << matrixLiteral(Eigen::VectorXd(s.imag())) << ");\n";
    os << "check.G = zeros(" << rows << ", " << cols << ", " << count << ");\n";
    for (std::size_t q = 0; q < count; ++q) {
        const Eigen::MatrixXcd& G = e.samples[q].model;
        os << "check.G(:, :, " << q + 1 << ") = ";
        if (dynamic)
            os << "complex(" << matrixLiteral(Eigen::MatrixXd(G.real())) << ", "
               << matrixLiteral(Eigen::MatrixXd(G.imag())) << ");\n";
        else os << matrixLiteral(Eigen::MatrixXd(G.real())) << ";\n";
    }
    // The toolbox objects, where the toolboxes exist (neither is part of Octave).
    os << "if exist('ureal') > 0  % Robust Control Toolbox: ureal per parameter, Delta, lft\n"
       << "    try\n";
    for (std::size_t i = 0; i < k; ++i) {
        const auto& p = e.parameters[i];
        os << "        lfrc_ureal{" << i + 1 << "} = ureal(" << matlabString(p.name) << ", " << number(p.nominal)
           << ", 'Range', [" << number(p.min) << " " << number(p.max) << "]);\n";
    }
    os << "        G_rct = lft(blkdiag("
       << joined(blocks, [&](const Block& b) { return toolboxBlock(e, b, "lfrc_ureal"); }) << "), M);\n"
       << "    catch lfrc_error\n"
       << "        warning('lfrc:rct', 'the Robust Control Toolbox object was not built: %s', lfrc_error.message);\n"
       << "    end\n"
       << "end\n";
    if (!dynamic) {
        os << "if exist('lfr') > 0 && exist('minlfr') > 0  % LFR toolbox (ONERA): real scalar lfr objects\n"
           << "    try\n";
        for (std::size_t i = 0; i < k; ++i) {
            const auto& p = e.parameters[i];
            os << "        lfrc_lfr{" << i + 1 << "} = lfr(" << matlabString(p.name) << ", 'ltisr', 1, ["
               << number(p.min) << " " << number(p.max) << "], 'minmax');\n";
        }
        os << "        lfrc_D = blkdiag("
           << joined(blocks, [&](const Block& b) { return toolboxBlock(e, b, "lfrc_lfr"); }) << ");\n"
           << "        G_lfr = minlfr(D + C * lfrc_D * inv(eye(lfrc_n) - A * lfrc_D) * B);\n"
           << "    catch lfrc_error\n"
           << "        warning('lfrc:lfr', 'the LFR-toolbox object was not built: %s', lfrc_error.message);\n"
           << "    end\n"
           << "end\n";
    }
    return os.str();
}

}  // namespace lfrc::realize
