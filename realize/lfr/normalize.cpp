#include "realize/lfr/normalize.hpp"

#include "cas/error.hpp"

namespace lfrc::realize {
using namespace GiNaC;

ExactNormalizationMap exactNormalizationMap(const cas::Parameter& p) {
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

Lfr normalize(const Lfr& a, const std::vector<NormalizationMap>& maps) {
    const Index n = a.n();
    // Diagonals of A_N, B_N, C_N, D_N of (2.32); the integrator maps to itself (gamma 0, alpha 1).
    Eigen::VectorXd aN(n), bN(n), cN(n), dN(n);
    std::vector<int> kept;
    std::vector<Block> keptBlocks;
    Index k = 0;
    for (const auto& b : a.blocks()) {
        NormalizationMap m{0, 1, 0};
        if (b.param >= 0) m = maps.at(b.param);
        const bool constant = b.param == kConstantBlock;
        aN.segment(k, b.size).setConstant(constant ? 0 : -m.beta);
        bN.segment(k, b.size).setConstant(constant ? 0 : 1);
        cN.segment(k, b.size).setConstant(constant ? 0 : m.alpha - m.gamma * m.beta);
        dN.segment(k, b.size).setConstant(constant ? 1 : m.gamma);
        for (Index i = 0; i < b.size && !constant; ++i) kept.push_back(static_cast<int>(k + i));
        if (!constant) keptBlocks.push_back(b);
        k += b.size;
    }
    MatrixXd S = MatrixXd::Identity(n, n) - a.A() * dN.asDiagonal();
    // Exact poles are caught on the model (cas::Model::nominalPole); here a singular S shows as
    // non-finite numbers (an rcond threshold would depend on the scaling of the parameters).
    Eigen::PartialPivLU<MatrixXd> lu(S);
    MatrixXd XA = lu.solve(MatrixXd(a.A())), XB = lu.solve(MatrixXd(a.B()));
    MatrixXd Abar = MatrixXd(aN.asDiagonal()) + bN.asDiagonal() * XA * cN.asDiagonal();
    MatrixXd Bbar = bN.asDiagonal() * XB;
    MatrixXd Cbar = a.C() * (dN.asDiagonal() * XA + MatrixXd::Identity(n, n)) * cN.asDiagonal();
    MatrixXd Dbar = a.D() + a.C() * dN.asDiagonal() * XB;
    if (!(Abar.allFinite() && Bbar.allFinite() && Cbar.allFinite() && Dbar.allFinite()))
        throw NumericalError("pole at the nominal point: E - A Delta_nom is singular, so the LFR cannot be normalized");
    // (2.35): rows and columns of the constant block are zero and drop out.
    const Index r = kept.size();
    MatrixXd M(r + a.rows(), r + a.cols());
    M.topLeftCorner(r, r) = Abar(kept, kept);
    M.topRightCorner(r, a.cols()) = Bbar(kept, Eigen::all);
    M.bottomLeftCorner(a.rows(), r) = Cbar(Eigen::all, kept);
    M.bottomRightCorner(a.rows(), a.cols()) = Dbar;
    return mergeBlocks(Lfr(std::move(M), keptBlocks, a.rows(), a.cols()));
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
