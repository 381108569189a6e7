#include "lfrc/realize/lfr/minimize.hpp"

#include <cmath>
#include <functional>
#include <random>
#include <type_traits>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/linear_algebra.hpp"

namespace lfrc::realize {

namespace {

struct Span {
    Index offset, size;
};

template <class S>
std::vector<Span> coordinateSpans(const BasicLfr<S>& a) {
    std::vector<Span> spans;
    Index k = 0;
    for (const auto& b : a.blocks()) {
        spans.push_back({k, b.size});
        k += b.size;
    }
    return spans;
}

double scaleOf(const Lfr& a) { return std::max({1e-300, a.A().norm(), a.B().norm(), a.C().norm()}); }

// Which blocks are reduced: all of them (n-D), or the blocks of one parameter (1-D); never a full
// block (T^-1 Delta T is no full block of the same norm bound unless T is unitary and Delta's own).
struct Reduced {
    bool all;
    BlockLabel label;
    bool operator()(const BlockLabel& l) const { return (all || l == label) && l.scalar(); }
};

// The subspaces of the reduction: orthonormal bases whose rank the threshold decides (double), or
// exact bases of column spaces (rationals, --exact), and a left inverse of such a basis.
MatrixXd spanBasis(const MatrixXd& X, double threshold) { return cas::orthonormalBasis(X, threshold); }
cas::RationalMatrix spanBasis(const cas::RationalMatrix& X, double) { return cas::columnBasis(X); }
MatrixXd leftInverse(const MatrixXd& orthonormal) { return orthonormal.transpose(); }
cas::RationalMatrix leftInverse(const cas::RationalMatrix& T) { return cas::leftInverse(T); }

// Removes the structurally uncontrollable part of the reduced blocks; the others keep all their
// coordinates. With V_b the basis of block b's part of the subspace (invariant: A's block columns
// map it into the V's), the reduced LFR is [L A T, L B; C T, D], T = diag(V_b), L = diag(L_b) with
// L_b V_b = I (any left inverse gives the same, by the invariance).
template <class S>
BasicLfr<S> controllablePart(const BasicLfr<S>& a, double tolerance, Reduced reduced) {
    using Matrix = MatrixOf<S>;
    const auto spans = coordinateSpans(a);
    double threshold = 0;
    if constexpr (std::is_same_v<S, double>) threshold = tolerance * scaleOf(a);
    std::vector<Matrix> basis(spans.size());
    for (std::size_t b = 0; b < spans.size(); ++b)
        basis[b] = !reduced(a.blocks()[b])
                       ? Matrix(Matrix::Identity(spans[b].size, spans[b].size))
                       : spanBasis(Matrix(a.B().middleRows(spans[b].offset, spans[b].size)), threshold);
    // Only the directions added in the last round are multiplied by A: the images of the older
    // ones are inside the subspace already. So the whole iteration costs one product with A.
    std::vector<Matrix> fresh = basis;
    for (bool grown = true; grown;) {
        grown = false;
        Index columns = 0;
        for (const auto& v : fresh) columns += v.cols();
        Matrix AW(a.n(), columns);
        Index c = 0;
        for (std::size_t b = 0; b < spans.size(); ++b) {
            AW.middleCols(c, fresh[b].cols()) = a.A().middleCols(spans[b].offset, spans[b].size) * fresh[b];
            c += fresh[b].cols();
        }
        for (std::size_t b = 0; b < spans.size(); ++b) {
            fresh[b] = Matrix(spans[b].size, 0);
            if (basis[b].cols() == spans[b].size) continue;
            const Matrix part = AW.middleRows(spans[b].offset, spans[b].size);
            Matrix extra = spanBasis(Matrix(part - basis[b] * (leftInverse(basis[b]) * part)), threshold);
            if (extra.cols() == 0) continue;
            // Orthogonal to the basis once more (against rounding), then orthonormal again.
            if constexpr (std::is_same_v<S, double>) {
                extra = cas::orthonormalBasis(extra - basis[b] * (basis[b].transpose() * extra), 0.5);
                if (extra.cols() == 0) continue;
            }
            LFRC_ASSERT(basis[b].cols() + extra.cols() <= spans[b].size, "a subspace fits its block");
            Matrix joined(spans[b].size, basis[b].cols() + extra.cols());
            joined << basis[b], extra;
            basis[b] = std::move(joined);
            fresh[b] = std::move(extra);
            grown = true;
        }
    }
    Index kept = 0;
    for (const auto& v : basis) kept += v.cols();
    if (kept == a.n()) return a;
    // [L A T, L B; C T, D] block by block (T and L are block-diagonal).
    std::vector<Block> blocks;
    std::vector<Index> at;  // column of block b in the kept coordinates
    Index c = 0;
    for (std::size_t b = 0; b < spans.size(); ++b) {
        blocks.emplace_back(a.blocks()[b], basis[b].cols());
        at.push_back(c);
        c += basis[b].cols();
    }
    Matrix AT(a.n() + a.rows(), kept);  // [A; C] T
    for (std::size_t b = 0; b < spans.size(); ++b)
        AT.middleCols(at[b], basis[b].cols()) =
            a.M().block(0, spans[b].offset, a.n() + a.rows(), spans[b].size) * basis[b];
    Matrix M(kept + a.rows(), kept + a.cols());
    for (std::size_t b = 0; b < spans.size(); ++b) {
        const Matrix left = leftInverse(basis[b]);
        M.middleRows(at[b], basis[b].cols()).leftCols(kept) = left * AT.middleRows(spans[b].offset, spans[b].size);
        M.middleRows(at[b], basis[b].cols()).rightCols(a.cols()) =
            left * a.B().middleRows(spans[b].offset, spans[b].size);
    }
    M.bottomLeftCorner(a.rows(), kept) = AT.bottomRows(a.rows());
    M.bottomRightCorner(a.rows(), a.cols()) = a.D();
    return BasicLfr<S>(std::move(M), blocks, a.rows(), a.cols());
}

template <class S>
BasicLfr<S> structuredPart(const BasicLfr<S>& a, double tolerance, Reduced reduced) {
    BasicLfr<S> controllable = controllablePart(a, tolerance, reduced);
    return transpose(controllablePart(transpose(controllable), tolerance, reduced));
}

// Fu(M, Delta) = Fu(M', Delta / c) with the block columns of A and C multiplied by c.
Lfr rescaled(Lfr a, const ParameterScale& scale, bool inverse) {
    // Each parameter's coordinates scaled as one (a full block's too), the fixed blocks not.
    Eigen::VectorXd c(a.n());
    Index k = 0;
    for (const auto& b : a.blocks()) {
        c.segment(k, b.size).setConstant(b.ofParameter() ? scale(b.param) : 1.0);
        k += b.size;
    }
    if ((c.array() == 1.0).all()) return a;  // normalized: unit scales, M handed on as it is
    if (inverse) c = c.cwiseInverse();
    MatrixXd M = a.M();
    M.leftCols(a.n()) = M.leftCols(a.n()) * c.asDiagonal();
    return Lfr(std::move(M), a.blocks(), a.rows(), a.cols());
}

// Repeats `step` (in scaled parameters) until the size of Delta stops shrinking.
template <class Step>
Lfr untilStable(const Lfr& original, const ParameterScale& scale, Step step) {
    Lfr a = rescaled(mergeBlocks(original), scale, false);
    for (;;) {
        Lfr next = step(a);
        if (next.n() == a.n()) return rescaled(std::move(next), scale, true);
        a = std::move(next);
    }
}

}  // namespace

Lfr balance(const Lfr& a) {
    const Index n = a.n();
    const std::vector<BlockLabel> labels = coordinateLabels(a.blocks());
    MatrixXd M = a.M();
    for (int sweep = 0; sweep < 30; ++sweep) {
        bool changed = false;
        for (Index k = 0; k < n; ++k) {
            if (!labels[k].scalar()) continue;  // a full block's coordinates are not scaled apart
            // Coordinate k scaled by s: column k of [A; C] times s, row k of [A B] divided by s.
            double column = 0, row = 0;
            for (Index i = 0; i < M.rows(); ++i)
                if (i != k) column += M(i, k) * M(i, k);
            for (Index j = 0; j < M.cols(); ++j)
                if (j != k) row += M(k, j) * M(k, j);
            if (column == 0 || row == 0) continue;
            const double s = std::exp2(std::round(std::log2(std::sqrt(std::sqrt(row / column)))));
            if (s == 1) continue;
            M.col(k) *= s;
            M.row(k) /= s;
            changed = true;
        }
        if (!changed) break;
    }
    return Lfr(std::move(M), a.blocks(), a.rows(), a.cols());
}

double unitScale(int) { return 1.0; }

Lfr minimizeNd(const Lfr& a, double tolerance, const ParameterScale& scale) {
    return untilStable(a, scale, [&](const Lfr& x) {
        return structuredPart(balance(x), tolerance, Reduced{true, {}});
    });
}

ExactLfr minimizeNd(const ExactLfr& a) {
    ExactLfr x = mergeBlocks(a);
    for (;;) {
        ExactLfr next = structuredPart(x, 0, Reduced{true, {}});
        if (next.n() == x.n()) return next;
        x = std::move(next);
    }
}

Lfr minimizeNdChecked(const Lfr& a, const std::vector<std::pair<double, double>>& box, const ParameterScale& scale,
                      int samples) {
    Lfr reduced = minimizeNd(a, cas::kRankTolerance, scale);
    if (reduced.order() == a.order()) return reduced;
    for (const auto& b : a.blocks())
        if (b.ofParameter() && b.param >= static_cast<int>(box.size()))
            return reduced;                         // a parameter outside the box: not checked
    const std::complex<double> inverseS(0.5, 0.5);  // an integrator block: one s off both axes
    std::mt19937_64 gen(1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int sample = 0; sample < samples; ++sample) {
        std::vector<double> point;
        for (const auto& [lo, hi] : box) point.push_back(lo + (hi - lo) * unit(gen));
        auto value = [&](int p) { return point[p]; };
        try {
            const Eigen::MatrixXcd x = evaluate(a, value, inverseS), y = evaluate(reduced, value, inverseS);
            if (!((x - y).norm() <= 1e-8 * std::max(1.0, x.norm()))) return a;
        } catch (const Error&) {
            return a;
        }
    }
    return reduced;
}

namespace {

// Each block in turn reduced as the single dimension, all other coordinates kept whole.
Lfr oneDimensionalSweep(Lfr x, double tolerance) {
    const std::vector<Block> blocks = x.blocks();
    for (const BlockLabel& label : blocks) x = structuredPart(balance(x), tolerance, Reduced{false, label});
    return x;
}

}  // namespace

Lfr minimize1d(const Lfr& a, double tolerance, const ParameterScale& scale) {
    return untilStable(a, scale, [&](const Lfr& x) { return oneDimensionalSweep(x, tolerance); });
}

Lfr minimizeOneSweep(const Lfr& a, double tolerance, const ParameterScale& scale) {
    return rescaled(oneDimensionalSweep(rescaled(mergeBlocks(a), scale, false), tolerance), scale, true);
}

namespace {

// Solution of X = F X F^T + G G^T by Smith's doubling (spectral radius of F below 1).
MatrixXd steinSolution(MatrixXd F, const MatrixXd& G) {
    MatrixXd X = G * G.transpose();
    for (int k = 0; k < 60; ++k) {
        MatrixXd next = X + F * X * F.transpose();
        F = F * F;
        const bool converged = (next - X).norm() <= 1e-15 * next.norm() || F.norm() == 0;
        X = std::move(next);
        if (converged) break;
        if (!X.allFinite()) throw NumericalError("approximation: the spectral radius of A is not below 1");
    }
    return X;
}

// Factor F with F F^T = X for a positive semidefinite X.
MatrixXd squareRoot(const MatrixXd& X) {
    Eigen::SelfAdjointEigenSolver<MatrixXd> eig(X);
    return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

}  // namespace

Lfr approximate(const Lfr& a, double tolerance, const ParameterScale& scale) {
    if (a.hasFullBlocks())
        throw InputError("the approximation (balanced truncation) does not apply to an LFR with a full block");
    Lfr exact = minimizeNd(a, cas::kRankTolerance, scale);
    Lfr x = rescaled(exact, scale, false);
    Eigen::EigenSolver<MatrixXd> spectrum(x.A());
    if (x.n() > 0 && spectrum.eigenvalues().cwiseAbs().maxCoeff() >= 1)
        throw NumericalError(
            "approximation: the spectral radius of A (normalized) is not below 1, the Gramians do not exist");
    const MatrixXd P = steinSolution(x.A(), x.B()), Q = steinSolution(x.A().transpose(), x.C().transpose());
    const auto spans = coordinateSpans(x);
    struct Balanced {
        MatrixXd left, right;  // T^-1 rows and T columns of the kept directions
        Eigen::VectorXd values;
    };
    std::vector<Balanced> blocks;
    double largest = 0;
    for (const auto& s : spans) {
        MatrixXd U = squareRoot(P.block(s.offset, s.offset, s.size, s.size));
        MatrixXd L = squareRoot(Q.block(s.offset, s.offset, s.size, s.size));
        Eigen::JacobiSVD<MatrixXd> svd(L.transpose() * U, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::VectorXd sigma = svd.singularValues();
        const Index keep = (sigma.array() > 1e-300).count();
        Eigen::VectorXd root = sigma.head(keep).cwiseSqrt().cwiseInverse();
        blocks.push_back({root.asDiagonal() * svd.matrixU().leftCols(keep).transpose() * L.transpose(),
                          U * svd.matrixV().leftCols(keep) * root.asDiagonal(), sigma.head(keep)});
        if (keep > 0) largest = std::max(largest, sigma(0));
    }
    Index kept = 0;
    std::vector<Index> counts;
    for (const auto& b : blocks) {
        const Index k = (b.values.array() > tolerance * largest).count();
        counts.push_back(k);
        kept += k;
    }
    MatrixXd left = MatrixXd::Zero(kept, x.n()), right = MatrixXd::Zero(x.n(), kept);
    std::vector<Block> newBlocks;
    Index c = 0;
    for (std::size_t b = 0; b < spans.size(); ++b) {
        left.block(c, spans[b].offset, counts[b], spans[b].size) = blocks[b].left.topRows(counts[b]);
        right.block(spans[b].offset, c, spans[b].size, counts[b]) = blocks[b].right.leftCols(counts[b]);
        newBlocks.emplace_back(x.blocks()[b], counts[b]);
        c += counts[b];
    }
    MatrixXd M(kept + x.rows(), kept + x.cols());
    M.topLeftCorner(kept, kept) = left * x.A() * right;
    M.topRightCorner(kept, x.cols()) = left * x.B();
    M.bottomLeftCorner(x.rows(), kept) = x.C() * right;
    M.bottomRightCorner(x.rows(), x.cols()) = x.D();
    return rescaled(Lfr(std::move(M), newBlocks, x.rows(), x.cols()), scale, true);
}

}  // namespace lfrc::realize
