// Numerical minimization of LFRs (order reduction by similarity) [Hecker, §3.1, §4.3, §5.1.1]: transformations that are
// block-diagonal w.r.t. Delta (so they commute with it) remove what is not structurally
// controllable or observable. The constant block `1` is one more dimension [Hecker, Remark 3.2].
#pragma once
#include <functional>

#include "lfrc/cas/tolerances.hpp"
#include "lfrc/realize/lfr/lfr.hpp"

namespace lfrc::realize {

// Diagonal similarity (it commutes with Delta) that balances the row and column norms of
// [A B; C 0] in powers of two, as the LFR toolbox's balsys; the represented matrix is unchanged.
Lfr balance(const Lfr& a);

// Exact n-D reduction (D'Andrea-Khatri, Beck-Doyle): the smallest structured subspace
// V = V_1 + ... + V_k, V_i in the coordinates of block i, containing im B with A V in V, and the
// dual for C, iterated until nothing changes. Sees redundancies that span several parameters.
// `scale(param)` is the magnitude of the parameter (1 for normalized ones): the reduction works in
// delta / scale, an exact change of variable undone at the end, so rank decisions do not suffer from
// parameters of very different size (m ~ 1e5 beside Xcg ~ 1).
using ParameterScale = std::function<double(int)>;
double unitScale(int);

Lfr minimizeNd(const Lfr& a, double tolerance = cas::kRankTolerance, const ParameterScale& scale = unitScale);
// The same reduction in rationals (--exact): subspaces and ranks decided exactly, no tolerance.
ExactLfr minimizeNd(const ExactLfr& a);

// minimizeNd kept only where the reduced LFR agrees with `a` at `samples` random points of the box
// (per parameter [min, max]; a parameter beyond the box: not checked) to 1e-8 relative, else `a`: a reduction of an
// unnormalized LFR can lose accuracy (the short-period missile's TD form) and must not count.
constexpr int kAgreementSamples = 8;
Lfr minimizeNdChecked(const Lfr& a, const std::vector<std::pair<double, double>>& box, const ParameterScale& scale,
                      int samples = kAgreementSamples);

// Repeated 1-D reduction: each block in turn is the single dimension, all other coordinates are
// kept whole; weaker than minimizeNd: it cannot see a redundancy that spans two parameters.
Lfr minimize1d(const Lfr& a, double tolerance = cas::kRankTolerance, const ParameterScale& scale = unitScale);

// The one-dimensional reduction of [Belcastro et al., §2.2.3]: one sweep over the blocks in order,
// each the 1-D system A_k = P_kk, B_k = [R_k P_k,k+1 ... P_kn], C_k = [L_k; P_1k; ...; P_k-1,k]
// (for a general LFR: the block's rows and columns of the whole M) cut to its controllable and
// observable part by rank tests, and not repeated (minimize1d repeats until nothing changes).
Lfr minimizeOneSweep(const Lfr& a, double tolerance = cas::kRankTolerance, const ParameterScale& scale = unitScale);

// Approximation [Hecker, Table 5.10]: exact n-D reduction, then per-block balanced truncation. The
// Gramians are those of A P A^T - P + B B^T = 0 and its dual (delta in [-1, 1] treated like a
// shift), of which each block keeps its diagonal part, so the transformation commutes with Delta.
// Hankel-like values below tolerance times the largest are truncated. This is a heuristic without an
// error bound (a structured Gramian would need an LMI solver): callers print the measured error.
// Needs spectral radius of A below 1 in the scaled parameters (true for polynomial LFRs).
Lfr approximate(const Lfr& a, double tolerance, const ParameterScale& scale = unitScale);

}  // namespace lfrc::realize
