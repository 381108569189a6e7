// Numerical rank decisions shared by the symbolic passes (SVD factorizations) and the numerical
// minimization: one place that decides what counts as zero.
#pragma once
#include <Eigen/Dense>

namespace lfrc::cas {

// The SVD of X with its numerical rank: singular values at most `relativeTolerance` times the
// largest count as zero (Eigen's setThreshold / rank()).
struct RankedSvd {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd;
    Eigen::Index rank;
};
RankedSvd rankedSvd(const Eigen::MatrixXd& X, double relativeTolerance, unsigned options);

// X = L R with L = U_r Sigma_r, R = V_r^T (rank r); L and R have zero columns/rows when X is zero.
struct RankFactorization {
    Eigen::MatrixXd left, right;
};
RankFactorization rankFactorization(const Eigen::MatrixXd& X, double relativeTolerance);

// An orthonormal basis of the column space of X; singular values at most `absoluteThreshold` are zero.
Eigen::MatrixXd orthonormalBasis(const Eigen::MatrixXd& X, double absoluteThreshold);

}  // namespace lfrc::cas
