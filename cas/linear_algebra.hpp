// Numerical rank decisions shared by the symbolic passes (SVD factorizations) and the numerical
// minimization: one place that decides what counts as zero.
#pragma once
#include <Eigen/Dense>
#include <vector>

namespace lfrc::cas {

// The SVD of X with its numerical rank: singular values at most `relativeTolerance` times the
// largest count as zero (Eigen's setThreshold / rank()). Eigen's divide-and-conquer BDCSVD, which
// is the one-sided Jacobi SVD below 16 columns and far faster above (every LFR built on it is
// verified against its model). The SVD is of X / scale (scale: the largest |entry|), so that a matrix
// of entries near the ends of the double range neither overflows nor underflows inside the SVD
// (Eigen's BDCSVD reads out of bounds on infinities); X must be finite.
struct RankedSvd {
    Eigen::MatrixXd U, V;            // thin, where the options ask for them (empty otherwise)
    Eigen::VectorXd singularValues;  // of X, descending
    Eigen::Index rank;
};
RankedSvd rankedSvd(const Eigen::MatrixXd& X, double relativeTolerance, unsigned options);

// X = L R with L = U_r Sigma_r, R = V_r^T (rank r); L and R have zero columns/rows when X is zero.
struct RankFactorization {
    Eigen::MatrixXd left, right;
};
RankFactorization rankFactorization(const Eigen::MatrixXd& X, double relativeTolerance);

// The block Hankel matrix [H_0 H_1 ...; H_1 H_2 ...; ...] of blockRows x blockCols blocks, each
// p x m: visit(row, column, k, r, c) for each entry, which is entry (r, c) of H_k, k = bi + bj.
// One assembly for the exact, the modular and the floating-point Hankel matrices.
template <class Visit>
void forEachBlockHankelEntry(Eigen::Index blockRows, Eigen::Index blockCols, Eigen::Index p, Eigen::Index m,
                             Visit&& visit) {
    for (Eigen::Index bi = 0; bi < blockRows; ++bi)
        for (Eigen::Index bj = 0; bj < blockCols; ++bj)
            for (Eigen::Index r = 0; r < p; ++r)
                for (Eigen::Index c = 0; c < m; ++c) visit(bi * p + r, bj * m + c, bi + bj, r, c);
}

// The block Hankel matrix of count x count blocks (each p x m) whose block (bi, bj) is
// blocks[first + bi + bj], zero beyond the last: Hankel[H_1 ... H_n] of [Belcastro et al., Eq. (17)]
// with first = 0, its shift (16) with first = 1.
Eigen::MatrixXd blockHankel(const std::vector<Eigen::MatrixXd>& blocks, std::size_t first, Eigen::Index count,
                            Eigen::Index p, Eigen::Index m);

// An orthonormal basis of the column space of X; singular values at most `absoluteThreshold` are zero.
Eigen::MatrixXd orthonormalBasis(const Eigen::MatrixXd& X, double absoluteThreshold);

}  // namespace lfrc::cas
