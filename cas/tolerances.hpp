// Every default tolerance of lfrc, in one place. All are relative to the largest singular value
// (or norm) of the matrix they decide on.
#pragma once

namespace lfrc::cas {

// Rank of the SVD factorizations of the symbolic passes (Morton's G_i = L_i R_i, the ETD): --svd-tol.
constexpr double kSvdTolerance = 1e-12;
// Rank decisions of the numerical minimization (structured controllable/observable subspaces): --rank-tol.
constexpr double kRankTolerance = 1e-10;

// The accuracy check: an LFR whose relative error at the samples is above this has failed: --tolerance.
constexpr double kVerifyTolerance = 1e-8;
// The accuracy check's default number of sample points: --samples.
constexpr int kVerifySamples = 200;

// Normalization needs the nominal value inside its range: closer to an end than this fraction of the
// width, the map (2.31) degenerates (at the end it is constant: delta(t) = nominal for every t).
constexpr double kNominalMargin = 1e-9;

// Below this reciprocal condition number of I - A Delta a solve calls it singular: evaluate() (of the
// equilibrated matrix) and the centring of a mu problem's complex parameters.
constexpr double kSingularRcond = 1e-14;

}  // namespace lfrc::cas
