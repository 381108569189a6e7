#include "lfrc/realize/lfr/normalize.hpp"

#include <array>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/tolerances.hpp"

namespace lfrc::realize {
using namespace GiNaC;

ExactNormalizationMap exactNormalizationMap(const cas::Parameter& p) {
    cas::checkNominalInside(p);
    const numeric width = p.max - p.min;
    numeric alpha = (p.max * (p.nominal - p.min) - p.min * (p.max - p.nominal)) / width;
    numeric beta = ((p.nominal - p.min) - (p.max - p.nominal)) / width;
    return {p.nominal, alpha, beta};
}

std::vector<NormalizationMap> normalizationMaps(const cas::Model& model) {
    std::vector<NormalizationMap> maps;
    for (const auto& p : model.parameters()) {
        auto m = exactNormalizationMap(p);
        maps.push_back({m.gamma.to_double(), m.alpha.to_double(), m.beta.to_double()});
    }
    return maps;
}

std::vector<NormalizationMap> coordinateMaps(const cas::Model& model, bool normalized) {
    return normalized ? normalizationMaps(model) : std::vector<NormalizationMap>{};
}

namespace {
// The diagonals of A_N, B_N, C_N, D_N of (2.32) per coordinate, and the coordinates and blocks that
// stay ((2.35): the constant block's drop out); the integrator maps to itself (gamma 0, alpha 1).
template <class S>
struct Diagonals {
    using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
    Vector aN, bN, cN, dN;
    std::vector<Index> kept;
    std::vector<Block> keptBlocks;
};

// map(param) = {gamma, alpha, beta} of a parameter block.
template <class S, class Map>
Diagonals<S> diagonals(const BasicLfr<S>& a, Map map) {
    const Index n = a.n();
    Diagonals<S> d{typename Diagonals<S>::Vector(n),
                   typename Diagonals<S>::Vector(n),
                   typename Diagonals<S>::Vector(n),
                   typename Diagonals<S>::Vector(n),
                   {},
                   {}};
    Index k = 0;
    for (const auto& b : a.blocks()) {
        const bool constant = b.isConstant();
        const std::array<S, 3> m = b.ofParameter() ? map(b.param) : std::array<S, 3>{S(0), S(1), S(0)};
        const S& gamma = m[0];
        const S& alpha = m[1];
        const S& beta = m[2];
        d.aN.segment(k, b.size).setConstant(constant ? S(0) : S(-beta));
        d.bN.segment(k, b.size).setConstant(constant ? S(0) : S(1));
        d.cN.segment(k, b.size).setConstant(constant ? S(0) : S(alpha - gamma * beta));
        d.dN.segment(k, b.size).setConstant(constant ? S(1) : gamma);
        for (Index i = 0; i < b.size && !constant; ++i) d.kept.push_back(k + i);
        if (!constant) d.keptBlocks.push_back(b);
        k += b.size;
    }
    return d;
}
}  // namespace

Lfr normalize(const Lfr& a, const std::vector<NormalizationMap>& maps) {
    const Index n = a.n();
    const Diagonals<double> d = diagonals(a, [&](int param) {
        const NormalizationMap& m = maps.at(static_cast<std::size_t>(param));
        return std::array<double, 3>{m.gamma, m.alpha, m.beta};
    });
    const auto& [aN, bN, cN, dN, kept, keptBlocks] = d;
    // Exact poles are caught on the model (cas::Model::nominalPole); here a singular S shows as
    // non-finite numbers (an rcond threshold would depend on the scaling of the parameters).
    // Large realizations are sparse: a sparse LU of S and a sparse S^-1 A instead of O(n^3).
    const char* pole =
        "the normalized LFR is not finite: E - A Delta_nom is singular at the nominal point, or its solve "
        "overflows, so the LFR cannot be normalized";
    Eigen::SparseMatrix<double> XA;
    MatrixXd XB;
    Eigen::SparseLU<Eigen::SparseMatrix<double>> sparse;
    const bool sparseA = worthSparse(a.A());
    const Eigen::SparseMatrix<double> A =
        sparseA ? Eigen::SparseMatrix<double>(a.A().sparseView()) : Eigen::SparseMatrix<double>();
    if (sparseA) sparse.compute(identityMinus(A, dN));
    if (sparseA && sparse.info() == Eigen::Success) {
        XA = sparse.solve(A);
        XB = sparse.solve(MatrixXd(a.B()));
    } else {
        // Dense: small, or where the sparse LU met a zero pivot (its pivoting is partial within a
        // column ordering chosen for sparsity, so a nonsingular S can fail it).
        Eigen::PartialPivLU<MatrixXd> dense(MatrixXd::Identity(n, n) - a.A() * dN.asDiagonal());
        XA = MatrixXd(dense.solve(MatrixXd(a.A()))).sparseView();
        XB = dense.solve(MatrixXd(a.B()));
    }
    // (2.32) assembled straight into M; (2.35): rows and columns of the constant block drop out.
    const Index r = kept.size();
    std::vector<Index> position(n, -1);
    for (Index q = 0; q < r; ++q) position[static_cast<std::size_t>(kept[static_cast<std::size_t>(q)])] = q;
    MatrixXd M = MatrixXd::Zero(r + a.rows(), r + a.cols());
    for (Index q = 0; q < r; ++q) M(q, q) = aN(kept[q]);
    for (Index j = 0; j < XA.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(XA, j); it; ++it)
            if (position[it.row()] >= 0 && position[j] >= 0)
                M(position[it.row()], position[j]) += bN(it.row()) * it.value() * cN(j);
    M.topRightCorner(r, a.cols()) = (bN.asDiagonal() * XB)(kept, Eigen::all);
    const MatrixXd Cbar = (MatrixXd(a.C() * dN.asDiagonal()) * XA + a.C()) * cN.asDiagonal();
    M.bottomLeftCorner(a.rows(), r) = Cbar(Eigen::all, kept);
    M.bottomRightCorner(a.rows(), a.cols()) = a.D() + a.C() * dN.asDiagonal() * XB;
    if (!M.allFinite()) throw NumericalError(pole);
    return mergeBlocks(Lfr(std::move(M), keptBlocks, a.rows(), a.cols()));
}

namespace {
// (2.32) dense, in exact or complex arithmetic (no sparse LU: exact LFRs and mu problems are small); a
// singular S is a pole at the nominal point.
template <class S>
BasicLfr<S> normalizeDense(const BasicLfr<S>& a, const Diagonals<S>& d) {
    using Matrix = typename BasicLfr<S>::Matrix;
    const Index n = a.n();
    const auto& [aN, bN, cN, dN, kept, keptBlocks] = d;
    const Eigen::PartialPivLU<Matrix> lu(Matrix::Identity(n, n) - a.A() * dN.asDiagonal());
    bool singular = false;
    if constexpr (std::is_same_v<S, cas::Rational>) singular = n > 0 && lu.determinant() == 0;
    else singular = n > 0 && !(lu.rcond() > cas::kSingularRcond);
    if (singular)
        throw NumericalError("E - A Delta_nom is singular at the nominal point: the LFR cannot be normalized");
    const Matrix XA = n > 0 ? Matrix(lu.solve(Matrix(a.A()))) : Matrix(0, 0);
    const Matrix XB = n > 0 ? Matrix(lu.solve(Matrix(a.B()))) : Matrix(0, a.cols());
    const Matrix Abar = Matrix(aN.asDiagonal()) + bN.asDiagonal() * XA * cN.asDiagonal();
    const Matrix Bbar = bN.asDiagonal() * XB;
    const Matrix Cbar = (a.C() * dN.asDiagonal() * XA + a.C()) * cN.asDiagonal();
    const Index r = static_cast<Index>(kept.size());
    Matrix M(r + a.rows(), r + a.cols());
    M.topLeftCorner(r, r) = Abar(kept, kept);
    M.topRightCorner(r, a.cols()) = Bbar(kept, Eigen::all);
    M.bottomLeftCorner(a.rows(), r) = Cbar(Eigen::all, kept);
    M.bottomRightCorner(a.rows(), a.cols()) = a.D() + a.C() * dN.asDiagonal() * XB;
    return mergeBlocks(BasicLfr<S>(std::move(M), keptBlocks, a.rows(), a.cols()));
}
}  // namespace

ExactLfr normalize(const ExactLfr& a, const std::vector<ExactNormalizationMap>& maps) {
    return normalizeDense(a, diagonals(a, [&](int param) {
                              const ExactNormalizationMap& m = maps.at(static_cast<std::size_t>(param));
                              return std::array<cas::Rational, 3>{cas::rationalOf(m.gamma), cas::rationalOf(m.alpha),
                                                                  cas::rationalOf(m.beta)};
                          }));
}

ComplexLfr centred(const ComplexLfr& a, const std::vector<std::complex<double>>& centres) {
    using C = std::complex<double>;
    for (const auto& b : a.blocks())
        LFRC_ASSERT(b.scalar() || !b.ofParameter() || centres.at(b.param) == C(0), "a full block is centred at 0");
    return normalizeDense(a, diagonals(a, [&](int param) {
                              return std::array<C, 3>{centres.at(static_cast<std::size_t>(param)), C(1), C(0)};
                          }));
}

matrix normalizeExpressions(const matrix& m, const cas::Model& model) {
    exmap substitution;
    for (const auto& p : model.parameters()) {
        auto map = exactNormalizationMap(p);
        substitution[p.symbol] = (map.gamma + map.alpha * p.symbol) / (1 + map.beta * p.symbol);
    }
    return ex_to<matrix>(m.subs(substitution));
}

}  // namespace lfrc::realize
