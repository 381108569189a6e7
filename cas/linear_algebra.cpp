#include "cas/linear_algebra.hpp"

namespace lfrc::cas {

RankedSvd rankedSvd(const Eigen::MatrixXd& X, double relativeTolerance, unsigned options) {
    Eigen::BDCSVD<Eigen::MatrixXd> svd(X, options);
    svd.setThreshold(relativeTolerance);
    return {svd, X.size() == 0 ? 0 : svd.rank()};
}

RankFactorization rankFactorization(const Eigen::MatrixXd& X, double relativeTolerance) {
    const RankedSvd s = rankedSvd(X, relativeTolerance, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::Index r = s.rank;
    return {s.svd.matrixU().leftCols(r) * s.svd.singularValues().head(r).asDiagonal(),
            s.svd.matrixV().leftCols(r).transpose()};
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
    Eigen::BDCSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinU);
    const auto& sigma = svd.singularValues();
    const Eigen::Index rank = (sigma.array() > absoluteThreshold).count();
    return svd.matrixU().leftCols(rank);
}

}  // namespace lfrc::cas
