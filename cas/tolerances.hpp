// Every default tolerance of lfrc, in one place. All are relative to the largest singular value
// (or norm) of the matrix they decide on.
#pragma once

namespace lfrc::cas {

// Rank of the SVD factorizations of the symbolic passes (Morton's G_i = L_i R_i, the ETD): --svd-tol.
constexpr double kSvdTolerance = 1e-12;
// Rank decisions of the numerical minimization (structured controllable/observable subspaces): --rank-tol.
constexpr double kRankTolerance = 1e-10;

}  // namespace lfrc::cas
