#include "lfrc/realize/lfr/descriptor.hpp"

#include "lfrc/cas/error.hpp"

namespace lfrc::realize {
using namespace GiNaC;

DescriptorProcedure descriptorProcedure(const std::string& name) {
    if (name == "general") return DescriptorProcedure::General;
    if (name == "invertible") return DescriptorProcedure::Invertible;
    throw OptionError("{descriptor} takes general or invertible, not '" + name + "'");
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

template <class S>
BasicLfr<S> closeDescriptorLoops(const BasicLfr<S>& inner, Index n, DescriptorProcedure procedure) {
    // Fu(Fu(M, Delta), diag(outer)) = Fu(M, diag(Delta, outer)) with the outer channels moved into
    // the state partition ([Hecker, Lemma 2.1] (vi)).
    const Index loops = procedure == DescriptorProcedure::General ? 2 * n : n;
    const Index rows = inner.rows() - loops, cols = inner.cols() - loops;
    LFRC_ASSERT(rows >= 0 && cols >= 0, "descriptor matrix too small");
    std::vector<Block> blocks = inner.blocks();
    blocks.push_back(Block::integrator(n));
    if (procedure == DescriptorProcedure::General) blocks.push_back(Block::constant(n));
    return mergeBlocks(BasicLfr<S>(inner.M(), blocks, rows, cols));
}
template Lfr closeDescriptorLoops(const Lfr&, Index, DescriptorProcedure);
template ExactLfr closeDescriptorLoops(const ExactLfr&, Index, DescriptorProcedure);

matrix transferMatrix(const cas::DescriptorSystem& s, const symbol& inverseS) {
    const matrix pencil = s.E.sub(s.A.mul_scalar(inverseS));
    matrix inverse;
    try {
        inverse = pencil.inverse();
    } catch (const std::runtime_error&) {
        throw InputError("the descriptor system's pencil sE - A is singular for every s");
    }
    const matrix G = s.D.add(s.C.mul_scalar(inverseS).mul(inverse).mul(s.B));
    matrix out(G.rows(), G.cols());
    for (unsigned k = 0; k < G.nops(); ++k) out.let_op(k) = normal(G.op(k));
    return out;
}

}  // namespace lfrc::realize
