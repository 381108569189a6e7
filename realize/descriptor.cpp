#include "realize/descriptor.hpp"

#include "cas/error.hpp"
#include "cas/evaluate.hpp"

namespace lfrc {
using namespace GiNaC;

DescriptorProcedure descriptorProcedure(const std::string& name) {
    if (name == "general") return DescriptorProcedure::General;
    if (name == "invertible") return DescriptorProcedure::Invertible;
    throw Error("--descriptor takes general or invertible, not '" + name + "'");
}

matrix descriptorMatrix(const cas::DescriptorSystem& s, DescriptorProcedure procedure) {
    const unsigned n = s.A.rows(), m = s.B.cols(), p = s.C.rows();
    if (procedure == DescriptorProcedure::General) {
        matrix P(2 * n + p, 2 * n + m);
        for (unsigned i = 0; i < n; ++i) {
            P(i, n + i) = 1;
            for (unsigned j = 0; j < n; ++j) {
                P(n + i, j) = s.A(i, j);
                P(n + i, n + j) = (i == j ? 1 : 0) - s.E(i, j);
            }
            for (unsigned j = 0; j < m; ++j) P(n + i, 2 * n + j) = s.B(i, j);
        }
        for (unsigned i = 0; i < p; ++i) {
            for (unsigned j = 0; j < n; ++j) P(2 * n + i, j) = s.C(i, j);
            for (unsigned j = 0; j < m; ++j) P(2 * n + i, 2 * n + j) = s.D(i, j);
        }
        return P;
    }
    matrix ND(n + p, (n + m) + (n + p));
    for (unsigned i = 0; i < n; ++i) {
        for (unsigned j = 0; j < n; ++j) {
            ND(i, j) = s.A(i, j);
            ND(i, n + m + j) = s.E(i, j);
        }
        for (unsigned j = 0; j < m; ++j) ND(i, n + j) = s.B(i, j);
    }
    for (unsigned i = 0; i < p; ++i) {
        for (unsigned j = 0; j < n; ++j) ND(n + i, j) = s.C(i, j);
        for (unsigned j = 0; j < m; ++j) ND(n + i, n + j) = s.D(i, j);
        ND(n + i, n + m + n + i) = 1;
    }
    return ND;
}

Lfr closeDescriptorLoops(const Lfr& inner, Index n, DescriptorProcedure procedure) {
    // Fu(Fu(M, Delta), diag(outer)) = Fu(M, diag(Delta, outer)) with the outer channels moved into
    // the state partition (Lemma 2.1 (vi)).
    const Index loops = procedure == DescriptorProcedure::General ? 2 * n : n;
    const Index k = inner.n(), rows = inner.rows() - loops, cols = inner.cols() - loops;
    if (rows < 0 || cols < 0) throw Error("internal: descriptor matrix too small");
    std::vector<Block> blocks = inner.blocks();
    blocks.push_back({kIntegratorBlock, n});
    if (procedure == DescriptorProcedure::General) blocks.push_back({kConstantBlock, n});
    return mergeBlocks(Lfr(inner.M(), blocks, rows, cols));
}

Reference descriptorReference(const cas::Model& model) {
    const auto& s = *model.system();
    auto symbols = model.symbols();
    auto E = std::make_shared<cas::CompiledMatrix>(s.E, symbols), A = std::make_shared<cas::CompiledMatrix>(s.A, symbols),
         B = std::make_shared<cas::CompiledMatrix>(s.B, symbols), C = std::make_shared<cas::CompiledMatrix>(s.C, symbols),
         D = std::make_shared<cas::CompiledMatrix>(s.D, symbols);
    auto numeric = [](const cas::CompiledMatrix& c, const std::vector<long double>& values) {
        auto flat = c(values);
        MatrixXd out(c.rows(), c.cols());
        for (unsigned i = 0; i < c.rows(); ++i)
            for (unsigned j = 0; j < c.cols(); ++j) out(i, j) = static_cast<double>(flat[i * c.cols() + j]);
        return out;
    };
    return [=](const std::vector<long double>& values, double inverseS) {
        // D + C (sE - A)^-1 B = D + C (E - A/s)^-1 B / s.
        MatrixXd pencil = numeric(*E, values) - inverseS * numeric(*A, values);
        MatrixXd X = pencil.fullPivLu().solve(numeric(*B, values));
        return MatrixXd(numeric(*D, values) + inverseS * numeric(*C, values) * X);
    };
}

}  // namespace lfrc
