#include "lfrc/cas/linear_algebra.hpp"

#include <optional>
#include <string>

#include "lfrc/cas/error.hpp"

namespace lfrc::cas {

RankedSvd rankedSvd(const Eigen::MatrixXd& X, double relativeTolerance, unsigned options) {
    if (!X.allFinite())
        throw NumericalError("a rank decision met numbers beyond double precision (an entry of " +
                             std::to_string(X.rows()) + " x " + std::to_string(X.cols()) +
                             " matrix is not finite); scale the model's numbers");
    const double largest = X.size() == 0 ? 0.0 : X.cwiseAbs().maxCoeff();
    const double scale = largest > 0 ? largest : 1.0;
    const Eigen::MatrixXd scaled = X / scale;
    auto result = [&](auto& svd) -> std::optional<RankedSvd> {
        svd.setThreshold(relativeTolerance);
        RankedSvd out{(options & Eigen::ComputeThinU) ? Eigen::MatrixXd(svd.matrixU()) : Eigen::MatrixXd(),
                      (options & Eigen::ComputeThinV) ? Eigen::MatrixXd(svd.matrixV()) : Eigen::MatrixXd(),
                      scale * svd.singularValues(), X.size() == 0 ? 0 : svd.rank()};
        if (!out.U.allFinite() || !out.V.allFinite() || !out.singularValues.allFinite()) return std::nullopt;
        return out;
    };
    Eigen::BDCSVD<Eigen::MatrixXd> svd(scaled, options);
    if (auto out = result(svd)) return *out;
    // Eigen 3.4.0's BDCSVD can return NaN in U or V where singular values (nearly) repeat (the
    // orthonormal sequences of the NASA method's augmentations): the Jacobi SVD then.
    Eigen::JacobiSVD<Eigen::MatrixXd> jacobi(scaled, options);
    if (auto out = result(jacobi)) return *out;
    throw NumericalError("a singular value decomposition did not converge (" + std::to_string(X.rows()) + " x " +
                         std::to_string(X.cols()) + ")");
}

RankFactorization rankFactorization(const Eigen::MatrixXd& X, double relativeTolerance) {
    const RankedSvd s = rankedSvd(X, relativeTolerance, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::Index r = s.rank;
    return {s.U.leftCols(r) * s.singularValues.head(r).asDiagonal(), s.V.leftCols(r).transpose()};
}

Eigen::MatrixXd blockHankel(const std::vector<Eigen::MatrixXd>& blocks, std::size_t first, Eigen::Index count,
                            Eigen::Index p, Eigen::Index m) {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(count * p, count * m);
    forEachBlockHankelEntry(count, count, p, m,
                            [&](Eigen::Index row, Eigen::Index col, Eigen::Index k, Eigen::Index r, Eigen::Index c) {
                                const std::size_t at = first + static_cast<std::size_t>(k);
                                if (at < blocks.size()) H(row, col) = blocks[at](r, c);
                            });
    return H;
}

Eigen::MatrixXd orthonormalBasis(const Eigen::MatrixXd& X, double absoluteThreshold) {
    if (X.cols() == 0 || X.rows() == 0) return Eigen::MatrixXd(X.rows(), 0);
    // A column-pivoted QR: |R_kk| decrease, and the first k columns of Q span the k columns of X
    // chosen; those with |R_kk| above the threshold make the basis. (Not BDCSVD: the bases are
    // often taken of matrices whose singular values are nearly all equal, where Eigen 3.4.0's
    // BDCSVD returned a U that was not orthonormal.)
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    const Eigen::VectorXd r = qr.matrixQR().diagonal().cwiseAbs();
    Eigen::Index rank = 0;
    while (rank < r.size() && r(rank) > absoluteThreshold) ++rank;
    return qr.householderQ() * Eigen::MatrixXd::Identity(X.rows(), rank);
}

}  // namespace lfrc::cas
