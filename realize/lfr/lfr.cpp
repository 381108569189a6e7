#include "lfrc/realize/lfr/lfr.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <numeric>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/Sparse>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/tolerances.hpp"

namespace lfrc::realize {

namespace {

Index totalSize(const std::vector<Block>& blocks) {
    Index n = 0;
    for (const auto& b : blocks) n += b.size;
    return n;
}

template <class S>
std::vector<Block> concatBlocks(const std::vector<BasicLfr<S>>& parts) {
    std::vector<Block> out;
    for (const auto& p : parts) out.insert(out.end(), p.blocks().begin(), p.blocks().end());
    return out;
}

std::vector<Block> blocksOfLabels(const std::vector<BlockLabel>& labels) {
    std::vector<Block> out;
    for (const BlockLabel& label : labels) {
        if (!out.empty() && static_cast<const BlockLabel&>(out.back()) == label) ++out.back().size;
        else out.emplace_back(label, 1);
    }
    return out;
}

template <class S>
MatrixOf<S> identity(Index n) {
    return MatrixOf<S>::Identity(n, n);
}

}  // namespace

template <class S>
BasicLfr<S>::BasicLfr(Matrix M, std::vector<Block> blocks, Index rows, Index cols)
    : M_(std::move(M)), blocks_(std::move(blocks)), n_(totalSize(blocks_)), rows_(rows), cols_(cols) {
    blocks_.erase(std::remove_if(blocks_.begin(), blocks_.end(), [](const Block& b) { return b.size == 0; }),
                  blocks_.end());
    // Each occurrence of a full block is a block of its own (concatenated LFRs may bring the same one twice).
    std::map<int, int> occurrences;
    for (auto& b : blocks_)
        if (!b.scalar()) b.copy = occurrences[b.param]++;
    if (M_.rows() != n_ + rows_ || M_.cols() != n_ + cols_)
        throw InputError("LFR matrix of size " + std::to_string(M_.rows()) + "x" + std::to_string(M_.cols()) +
                         " does not fit Delta of size " + std::to_string(n_));
}

template <class S>
Index BasicLfr<S>::order() const {
    Index r = 0;
    for (const auto& b : blocks_)
        if (b.ofParameter()) r += b.size;
    return r;
}

template <class S>
Index BasicLfr<S>::blockSize(const BlockLabel& label) const {
    Index r = 0;
    for (const auto& b : blocks_)
        if (static_cast<const BlockLabel&>(b) == label) r += b.size;
    return r;
}

template <class S>
bool BasicLfr<S>::hasFullBlocks() const {
    return std::any_of(blocks_.begin(), blocks_.end(), [](const Block& b) { return !b.scalar(); });
}

template <class S>
Index BasicLfr<S>::parameterSize(int param) const {
    Index r = 0;
    for (const auto& b : blocks_)
        if (b.isOf(param)) r += b.size;
    return r;
}

template <class S>
BasicLfr<S> constantLfr(const MatrixOf<S>& D) {
    return BasicLfr<S>(D, {}, D.rows(), D.cols());
}

template <class S>
BasicLfr<S> scalarIdentity(const BlockLabel& label, Index size) {
    MatrixOf<S> M = MatrixOf<S>::Zero(2 * size, 2 * size);
    M.topRightCorner(size, size).setIdentity();
    M.bottomLeftCorner(size, size).setIdentity();
    return BasicLfr<S>(M, {Block(label, size)}, size, size);
}

template <class S>
BasicLfr<S> sum(const std::vector<BasicLfr<S>>& terms) {
    if (terms.empty()) throw InputError("sum of no LFRs");
    const Index p = terms[0].rows(), m = terms[0].cols();
    Index n = 0;
    for (const auto& t : terms) {
        if (t.rows() != p || t.cols() != m) throw InputError("sum of LFRs of different sizes");
        n += t.n();
    }
    MatrixOf<S> M = MatrixOf<S>::Zero(n + p, n + m);
    Index k = 0;
    for (const auto& t : terms) {
        M.block(k, k, t.n(), t.n()) = t.A();
        M.block(k, n, t.n(), m) = t.B();
        M.block(n, k, p, t.n()) = t.C();
        M.bottomRightCorner(p, m) += t.D();
        k += t.n();
    }
    return BasicLfr<S>(std::move(M), concatBlocks(terms), p, m);
}

template <class S>
BasicLfr<S> add(const BasicLfr<S>& a, const BasicLfr<S>& b) {
    return sum<S>({a, b});
}
template <class S>
BasicLfr<S> subtract(const BasicLfr<S>& a, const BasicLfr<S>& b) {
    return sum<S>({a, negate(b)});
}
template <class S>
BasicLfr<S> negate(const BasicLfr<S>& a) {
    return scale(S(-1), a);
}

template <class S>
BasicLfr<S> scale(const typename BasicLfr<S>::Scalar& c, const BasicLfr<S>& a) {
    MatrixOf<S> M = a.M();
    M.bottomRows(a.rows()) *= c;
    return BasicLfr<S>(std::move(M), a.blocks(), a.rows(), a.cols());
}

template <class S>
BasicLfr<S> leftMultiply(const MatrixOf<S>& K, const BasicLfr<S>& a) {
    if (K.cols() != a.rows()) throw InputError("product of matrices of incompatible sizes");
    MatrixOf<S> M(a.n() + K.rows(), a.n() + a.cols());
    M.topRows(a.n()) = a.M().topRows(a.n());
    M.bottomRows(K.rows()) = K * a.M().bottomRows(a.rows());
    return BasicLfr<S>(std::move(M), a.blocks(), K.rows(), a.cols());
}

template <class S>
BasicLfr<S> rightMultiply(const BasicLfr<S>& a, const MatrixOf<S>& K) {
    if (a.cols() != K.rows()) throw InputError("product of matrices of incompatible sizes");
    MatrixOf<S> M(a.n() + a.rows(), a.n() + K.cols());
    M.leftCols(a.n()) = a.M().leftCols(a.n());
    M.rightCols(K.cols()) = a.M().rightCols(a.cols()) * K;
    return BasicLfr<S>(std::move(M), a.blocks(), a.rows(), K.cols());
}

template <class S>
BasicLfr<S> multiply(const BasicLfr<S>& a, const BasicLfr<S>& b) {
    if (a.cols() != b.rows()) throw InputError("product of matrices of incompatible sizes");
    if (a.n() == 0) return leftMultiply<S>(a.D(), b);
    if (b.n() == 0) return rightMultiply<S>(a, b.D());
    const Index n1 = a.n(), n2 = b.n(), p = a.rows(), m = b.cols(), n = n1 + n2;
    MatrixOf<S> M = MatrixOf<S>::Zero(n + p, n + m);
    M.block(0, 0, n1, n1) = a.A();
    M.block(0, n1, n1, n2) = a.B() * b.C();
    M.block(0, n, n1, m) = a.B() * b.D();
    M.block(n1, n1, n2, n2) = b.A();
    M.block(n1, n, n2, m) = b.B();
    M.block(n, 0, p, n1) = a.C();
    M.block(n, n1, p, n2) = a.D() * b.C();
    M.block(n, n, p, m) = a.D() * b.D();
    return BasicLfr<S>(std::move(M), concatBlocks<S>({a, b}), p, m);
}

// The M that k - 1 series connections a * a * ... * a [Hecker, Lemma 2.1 (ii)] give, assembled
// at once (repeated products copy M k times: cubic in the order, 18 s for x^1000): block i of the
// state is factor i, A_ii = A, A_ij = B D^(j-1-i) C (i < j), B_i = B D^(k-i), C_j = D^(j-1) C, D^k.
template <class S>
BasicLfr<S> power(const BasicLfr<S>& a, int k) {
    if (k < 1) throw InputError("power of an LFR needs k >= 1");
    if (a.rows() != a.cols()) throw InputError("power of a non-square LFR");
    if (k == 1 || a.n() == 0) {
        BasicLfr<S> out = a;
        for (int i = 1; i < k; ++i) out = multiply(out, a);
        return out;
    }
    const Index r = a.n(), p = a.rows(), n = r * k;
    std::vector<MatrixOf<S>> Dpower{identity<S>(p)};  // D^0 .. D^k
    for (int j = 1; j <= k; ++j) Dpower.push_back(Dpower.back() * a.D());
    MatrixOf<S> M = MatrixOf<S>::Zero(n + p, n + p);
    std::vector<MatrixOf<S>> BD(k);  // B D^j
    for (int j = 0; j < k; ++j) BD[j] = a.B() * Dpower[j];
    for (int i = 0; i < k; ++i) {
        M.block(i * r, i * r, r, r) = a.A();
        for (int j = i + 1; j < k; ++j) M.block(i * r, j * r, r, r) = BD[j - 1 - i] * a.C();
        M.block(i * r, n, r, p) = BD[k - 1 - i];
        M.block(n, i * r, p, r) = Dpower[i] * a.C();
    }
    M.block(n, n, p, p) = Dpower[k];
    std::vector<BasicLfr<S>> factors(k, a);
    return BasicLfr<S>(std::move(M), concatBlocks(factors), p, p);
}

namespace {
// [Hecker, Lemma 2.1 (iii), (iv)] and the block diagonal: the parts' states one after the other (A
// block diagonal), their outputs in the same rows (sameOutputs: [a b ...]) or stacked, their inputs in
// the same columns (sameInputs: [a; b; ...]) or side by side; M assembled at once.
template <class S>
BasicLfr<S> concatenated(const std::vector<BasicLfr<S>>& parts, bool sameOutputs, bool sameInputs) {
    Index n = 0, p = sameOutputs ? parts.at(0).rows() : 0, m = sameInputs ? parts.at(0).cols() : 0;
    for (const auto& t : parts) {
        n += t.n();
        if (!sameOutputs) p += t.rows();
        if (!sameInputs) m += t.cols();
    }
    MatrixOf<S> M = MatrixOf<S>::Zero(n + p, n + m);
    Index k = 0, r = 0, c = 0;
    for (const auto& t : parts) {
        M.block(k, k, t.n(), t.n()) = t.A();
        M.block(k, n + c, t.n(), t.cols()) = t.B();
        M.block(n + r, k, t.rows(), t.n()) = t.C();
        M.block(n + r, n + c, t.rows(), t.cols()) = t.D();
        k += t.n();
        if (!sameOutputs) r += t.rows();
        if (!sameInputs) c += t.cols();
    }
    return BasicLfr<S>(std::move(M), concatBlocks(parts), p, m);
}
}  // namespace

template <class S>
BasicLfr<S> columns(const std::vector<BasicLfr<S>>& parts) {
    if (parts.empty()) throw InputError("concatenation of no LFRs");
    for (const auto& t : parts)
        if (t.rows() != parts[0].rows())
            throw InputError("column concatenation of LFRs with different numbers of rows");
    return concatenated(parts, true, false);
}

// Assembled at once, not as the transpose of columns() of the transposes (which copied M three times:
// a tenth of an order-1091 realization).
template <class S>
BasicLfr<S> rows(const std::vector<BasicLfr<S>>& parts) {
    if (parts.empty()) throw InputError("concatenation of no LFRs");
    for (const auto& t : parts)
        if (t.cols() != parts[0].cols())
            throw InputError("row concatenation of LFRs with different numbers of columns");
    return concatenated(parts, false, true);
}

template <class S>
BasicLfr<S> blockDiagonal(const std::vector<BasicLfr<S>>& parts) {
    return concatenated(parts, false, false);
}

template <class S>
BasicLfr<S> transpose(const BasicLfr<S>& a) {
    return BasicLfr<S>(a.M().transpose(), a.blocks(), a.cols(), a.rows());
}

template <class S>
BasicLfr<S> inverse(const BasicLfr<S>& a) {
    if (a.rows() != a.cols()) throw InputError("inverse of a non-square matrix");
    const Index p = a.rows(), n = a.n();
    MatrixOf<S> M = MatrixOf<S>::Zero(p + n + p, p + n + p);
    M.block(0, 0, p, p) = a.D() + identity<S>(p);
    M.block(0, p, p, n) = a.C();
    M.block(0, p + n, p, p) = identity<S>(p);
    M.block(p, 0, n, p) = a.B();
    M.block(p, p, n, n) = a.A();
    M.block(p + n, 0, p, p) = -identity<S>(p);
    std::vector<Block> blocks{Block::constant(p)};
    blocks.insert(blocks.end(), a.blocks().begin(), a.blocks().end());
    return BasicLfr<S>(std::move(M), blocks, p, p);
}

template <class S>
BasicLfr<S> leftFraction(const BasicLfr<S>& ND, Index p) {
    const Index m = ND.cols() - p, n = ND.n();
    if (ND.rows() != p || m < 0) throw InputError("left fraction: [N D] needs a square D of the row size");
    MatrixOf<S> M = MatrixOf<S>::Zero(p + n + p, p + n + m);
    M.block(0, 0, p, p) = ND.D().rightCols(p) + identity<S>(p);
    M.block(0, p, p, n) = ND.C();
    M.block(0, p + n, p, m) = ND.D().leftCols(m);
    M.block(p, 0, n, p) = ND.B().rightCols(p);
    M.block(p, p, n, n) = ND.A();
    M.block(p, p + n, n, m) = ND.B().leftCols(m);
    M.block(p + n, 0, p, p) = -identity<S>(p);
    std::vector<Block> blocks{Block::constant(p)};
    blocks.insert(blocks.end(), ND.blocks().begin(), ND.blocks().end());
    return BasicLfr<S>(std::move(M), blocks, p, m);
}

template <class S>
BasicLfr<S> rightFraction(const BasicLfr<S>& ND, Index p) {
    const Index q = ND.rows() - p, n = ND.n();
    if (ND.cols() != p || q < 0) throw InputError("right fraction: [N; D] needs a square D of the column size");
    MatrixOf<S> M = MatrixOf<S>::Zero(p + n + q, p + n + p);
    M.block(0, 0, p, p) = ND.D().bottomRows(p) + identity<S>(p);
    M.block(0, p, p, n) = ND.C().bottomRows(p);
    M.block(0, p + n, p, p) = -identity<S>(p);
    M.block(p, 0, n, p) = ND.B();
    M.block(p, p, n, n) = ND.A();
    M.block(p + n, 0, q, p) = ND.D().topRows(q);
    M.block(p + n, p, q, n) = ND.C().topRows(q);
    std::vector<Block> blocks{Block::constant(p)};
    blocks.insert(blocks.end(), ND.blocks().begin(), ND.blocks().end());
    return BasicLfr<S>(std::move(M), blocks, q, p);
}

namespace {
// The runs of consecutive old indices in a permutation: (new start, old start, length).
std::vector<std::array<Index, 3>> runsOf(const std::vector<Index>& order, Index tail) {
    std::vector<std::array<Index, 3>> runs;
    const Index n = static_cast<Index>(order.size());
    for (Index k = 0; k < n; ++k) {
        if (!runs.empty() && order[k] == runs.back()[1] + runs.back()[2]) ++runs.back()[2];
        else runs.push_back({k, order[k], 1});
    }
    if (tail > 0) runs.push_back({n, n, tail});  // the outputs' rows (inputs' columns) stay
    return runs;
}
}  // namespace

template <class S>
BasicLfr<S> permuteDelta(const BasicLfr<S>& a, const std::vector<Index>& order) {
    const Index n = a.n();
    const auto rowRuns = runsOf(order, a.rows()), colRuns = runsOf(order, a.cols());
    MatrixOf<S> M(a.M().rows(), a.M().cols());
    // A merge moves whole blocks: copied as blocks of M (column segments), not entry by entry
    // (the gather of an indexed view was a fifth of an order-1091 realization).
    if (rowRuns.size() * colRuns.size() <= static_cast<std::size_t>(M.size() / 64) + 4) {
        for (const auto& [newCol, oldCol, cols] : colRuns)
            for (const auto& [newRow, oldRow, rows] : rowRuns)
                M.block(newRow, newCol, rows, cols) = a.M().block(oldRow, oldCol, rows, cols);
    } else {
        Eigen::VectorXi indices(n + a.rows()), colIndices(n + a.cols());
        for (Index k = 0; k < n; ++k) indices[k] = colIndices[k] = static_cast<int>(order[k]);
        for (Index k = 0; k < a.rows(); ++k) indices[n + k] = static_cast<int>(n + k);
        for (Index k = 0; k < a.cols(); ++k) colIndices[n + k] = static_cast<int>(n + k);
        M = a.M()(indices, colIndices);
    }
    auto labels = coordinateLabels(a.blocks());
    std::vector<BlockLabel> permuted(n);
    for (Index k = 0; k < n; ++k) permuted[k] = labels[order[k]];
    return BasicLfr<S>(std::move(M), blocksOfLabels(permuted), a.rows(), a.cols());
}

template <class S>
BasicLfr<S> mergeBlocks(const BasicLfr<S>& a) {
    auto labels = coordinateLabels(a.blocks());
    std::vector<Index> order(labels.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](Index x, Index y) { return labels[x] < labels[y]; });
    return permuteDelta(a, order);
}

template <class S>
BasicLfr<S> mergeBlocks(BasicLfr<S>&& a) {
    // Realizations, normalization and the n-D reduction hand on merged LFRs: at order 1000 a
    // permutation that moves nothing was a tenth of a realization (copies and page faults).
    // Merged: no empty block, and each block's label after the one before it.
    const auto& blocks = a.blocks();
    const bool merged = std::none_of(blocks.begin(), blocks.end(), [](const Block& b) { return b.size == 0; }) &&
                        std::adjacent_find(blocks.begin(), blocks.end(), [](const Block& x, const Block& y) {
                            return !(BlockLabel(x) < BlockLabel(y));
                        }) == blocks.end();
    if (merged) return std::move(a);
    return mergeBlocks(static_cast<const BasicLfr<S>&>(a));
}

std::vector<BlockLabel> coordinateLabels(const std::vector<Block>& blocks) {
    std::vector<BlockLabel> labels;
    for (const auto& b : blocks) labels.insert(labels.end(), b.size, b);
    return labels;
}

const BlockKindInfo& kindInfo(BlockKind kind) {
    static const BlockKindInfo kinds[] = {
#define LFRC_BLOCK_KIND(kind, word, ofParameter, scalar, name, mussvSign) {word, ofParameter, scalar, name, mussvSign},
#include "lfrc/realize/lfr/block_kinds.inc"
#undef LFRC_BLOCK_KIND
    };
    return kinds[static_cast<int>(kind)];
}

std::optional<BlockKind> blockKindOfWord(const std::string& word) {
#define LFRC_BLOCK_KIND(kind, kindWord, ofParameter, scalar, name, mussvSign) \
    if (word == kindWord) return BlockKind::kind;
#include "lfrc/realize/lfr/block_kinds.inc"
#undef LFRC_BLOCK_KIND
    return std::nullopt;
}

std::optional<BlockKind> fixedBlockKindOfName(const std::string& blockName) {
#define LFRC_BLOCK_KIND(kind, word, ofParameter, scalar, name, mussvSign) \
    if (!(ofParameter) && blockName == name) return BlockKind::kind;
#include "lfrc/realize/lfr/block_kinds.inc"
#undef LFRC_BLOCK_KIND
    return std::nullopt;
}

Eigen::MatrixXi mussvBlocks(const std::vector<Block>& blocks) {
    std::vector<Block> parameterBlocks;
    std::copy_if(blocks.begin(), blocks.end(), std::back_inserter(parameterBlocks),
                 [](const Block& b) { return kindInfo(b.kind).mussvSign != 0; });
    Eigen::MatrixXi blk = Eigen::MatrixXi::Zero(static_cast<Index>(parameterBlocks.size()), 2);
    for (std::size_t k = 0; k < parameterBlocks.size(); ++k) {
        const Block& b = parameterBlocks[k];
        const int r = static_cast<int>(b.size);
        blk.row(static_cast<Index>(k)) << kindInfo(b.kind).mussvSign * r, b.scalar() ? 0 : r;
    }
    return blk;
}

template <>
Eigen::VectorXd Lfr::deltaDiagonal(const std::function<double(int)>& valueOf, std::optional<double> inverseS) const {
    Eigen::VectorXd d(n_);
    Index k = 0;
    for (const auto& b : blocks_) {
        LFRC_ASSERT(inverseS || !b.isIntegrator(), "a dynamic LFR's Delta needs 1/s");
        d.segment(k, b.size).setConstant(blockValue<double>(b, valueOf, inverseS.value_or(0.0)));
        k += b.size;
    }
    return d;
}

Lfr rounded(const ExactLfr& a) { return Lfr(cas::toDouble(a.M()), a.blocks(), a.rows(), a.cols()); }

// The algebra for both scalars.
#define LFRC_LFR_ALGEBRA(S)                                                              \
    template class BasicLfr<S>;                                                          \
    template BasicLfr<S> constantLfr<S>(const MatrixOf<S>&);                             \
    template BasicLfr<S> scalarIdentity<S>(const BlockLabel&, Index);                    \
    template BasicLfr<S> sum<S>(const std::vector<BasicLfr<S>>&);                        \
    template BasicLfr<S> add<S>(const BasicLfr<S>&, const BasicLfr<S>&);                 \
    template BasicLfr<S> subtract<S>(const BasicLfr<S>&, const BasicLfr<S>&);            \
    template BasicLfr<S> negate<S>(const BasicLfr<S>&);                                  \
    template BasicLfr<S> multiply<S>(const BasicLfr<S>&, const BasicLfr<S>&);            \
    template BasicLfr<S> scale<S>(const S&, const BasicLfr<S>&);                         \
    template BasicLfr<S> leftMultiply<S>(const MatrixOf<S>&, const BasicLfr<S>&);        \
    template BasicLfr<S> rightMultiply<S>(const BasicLfr<S>&, const MatrixOf<S>&);       \
    template BasicLfr<S> power<S>(const BasicLfr<S>&, int);                              \
    template BasicLfr<S> columns<S>(const std::vector<BasicLfr<S>>&);                    \
    template BasicLfr<S> rows<S>(const std::vector<BasicLfr<S>>&);                       \
    template BasicLfr<S> blockDiagonal<S>(const std::vector<BasicLfr<S>>&);              \
    template BasicLfr<S> transpose<S>(const BasicLfr<S>&);                               \
    template BasicLfr<S> inverse<S>(const BasicLfr<S>&);                                 \
    template BasicLfr<S> leftFraction<S>(const BasicLfr<S>&, Index);                     \
    template BasicLfr<S> rightFraction<S>(const BasicLfr<S>&, Index);                    \
    template BasicLfr<S> permuteDelta<S>(const BasicLfr<S>&, const std::vector<Index>&); \
    template BasicLfr<S> mergeBlocks<S>(const BasicLfr<S>&);                             \
    template BasicLfr<S> mergeBlocks<S>(BasicLfr<S> &&);
LFRC_LFR_ALGEBRA(double)
LFRC_LFR_ALGEBRA(cas::Rational)
template class BasicLfr<std::complex<double>>;
template ComplexLfr mergeBlocks<std::complex<double>>(ComplexLfr&&);  // of realize/lfr/normalize's centred
#undef LFRC_LFR_ALGEBRA

bool worthSparse(const Eigen::Ref<const MatrixXd>& A) {
    return A.rows() > 64 && (A.array() != 0).count() < A.size() / 8;
}

MatrixXd evaluate(const Lfr& a, const std::function<double(int)>& valueOf) {
    return evaluate(a, valueOf, Conditioning::Checked);
}

namespace {
// S with its rows, then its columns scaled to largest |entry| 1: ranks and conditions that do not
// depend on the parameters' units. S = rowScale^-1 * scaled * colScale^-1.
template <class Matrix>
struct Equilibrated {
    Eigen::VectorXd rowScale, colScale;
    Matrix scaled;
};
template <class Matrix>
Equilibrated<Matrix> equilibrate(const Matrix& S) {
    using Scalar = typename Matrix::Scalar;
    Equilibrated<Matrix> e;
    e.rowScale = S.cwiseAbs().rowwise().maxCoeff().cwiseInverse();
    const Matrix R = e.rowScale.template cast<Scalar>().asDiagonal() * S;
    e.colScale = R.cwiseAbs().colwise().maxCoeff().cwiseInverse().transpose();
    e.scaled = R * e.colScale.template cast<Scalar>().asDiagonal();
    return e;
}

// S^-1 B by a dense LU, S's rows and columns equilibrated first, so the singularity test does not
// depend on the parameters' units.
template <class Matrix>
Matrix equilibratedSolve(const Matrix& S, const Matrix& B, Conditioning conditioning, const char* singular) {
    const Equilibrated<Matrix> E = equilibrate<Matrix>(S);
    Eigen::PartialPivLU<Matrix> lu(E.scaled);
    if (conditioning == Conditioning::Checked && !(lu.rcond() > cas::kSingularRcond)) throw NumericalError(singular);
    using Scalar = typename Matrix::Scalar;
    return E.colScale.template cast<Scalar>().asDiagonal() *
           lu.solve(E.rowScale.template cast<Scalar>().asDiagonal() * B);
}

}  // namespace

// What evaluation at a point needs of the LFR, made once: A sparse (realizations mostly are; beyond
// small sizes a sparse LU is far cheaper than a dense one) or dense, B, C, D as matrices of their own.
struct Evaluator::Prepared {
    bool sparse = false;
    Eigen::SparseMatrix<double> A;
    MatrixXd B, C, D;
    // I - A Delta has A's pattern at every point: its column ordering is found at the first point
    // (COLAMD was a third of a sparse evaluation), each point factorizes in it.
    template <class Scalar>
    struct SparseSolver {
        Eigen::SparseLU<Eigen::SparseMatrix<Scalar>> lu;
        bool analyzed = false;
    };
    SparseSolver<double> real;
    SparseSolver<std::complex<double>> complex;
    template <class Scalar>
    SparseSolver<Scalar>& solver() {
        if constexpr (std::is_same_v<Scalar, double>) return real;
        else return complex;
    }
};

Evaluator::Evaluator(const Lfr& a) : lfr_(a), prepared_(std::make_unique<Prepared>()) {
    prepared_->sparse = worthSparse(a.A());
    if (prepared_->sparse) prepared_->A = a.A().sparseView();
    prepared_->B = a.B();
    prepared_->C = a.C();
    prepared_->D = a.D();
}

Evaluator::~Evaluator() = default;

// Fu(M, Delta) for the diagonal d of Delta, real or complex (the integrator block at complex s).
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> Evaluator::atDiagonal(
    const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& d, Conditioning conditioning) const {
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    Prepared& p = *prepared_;
    if (lfr_.n() == 0) return p.D.template cast<Scalar>();
    const char* singular = "the LFR is singular at this point (I - A Delta is not invertible)";
    const Matrix B = p.B.template cast<Scalar>();
    Matrix X;
    const Index n = lfr_.n();
    auto& sparse = p.solver<Scalar>();
    if (p.sparse) {
        const Eigen::SparseMatrix<Scalar> S = identityMinus<Scalar>(p.A, d);
        if (!sparse.analyzed) sparse.lu.analyzePattern(S);
        sparse.analyzed = true;
        sparse.lu.factorize(S);
    }
    if (p.sparse && sparse.lu.info() == Eigen::Success) {
        X = sparse.lu.solve(B);
    } else {
        // Dense: small, or where the sparse LU met a zero pivot (its pivoting is partial within a
        // column ordering chosen for sparsity: a nonsingular S can fail it).
        X = equilibratedSolve<Matrix>(Matrix::Identity(n, n) - lfr_.A().template cast<Scalar>() * d.asDiagonal(), B,
                                      conditioning, singular);
    }
    Matrix G = p.D.template cast<Scalar>() + p.C.template cast<Scalar>() * (d.asDiagonal() * X);
    if (!G.allFinite()) throw NumericalError(singular);
    return G;
}

namespace {
// The diagonal of Delta at real parameter values and complex 1/s.
Eigen::VectorXcd complexDeltaDiagonal(const Lfr& a, const ComplexParameterValue& parameterValue,
                                      std::complex<double> inverseS) {
    Eigen::VectorXcd d(a.n());
    Index k = 0;
    for (const auto& b : a.blocks()) {
        d.segment(k, b.size).setConstant(blockValue(b, parameterValue, inverseS));
        k += b.size;
    }
    return d;
}
}  // namespace

MatrixXd Evaluator::at(const std::function<double(int)>& valueOf, Conditioning conditioning) const {
    return atDiagonal<double>(lfr_.deltaDiagonal(valueOf), conditioning);
}

Eigen::MatrixXcd Evaluator::at(const ComplexParameterValue& parameterValue, std::complex<double> inverseS,
                               Conditioning conditioning) const {
    return atDiagonal<std::complex<double>>(complexDeltaDiagonal(lfr_, parameterValue, inverseS), conditioning);
}

MatrixXd evaluate(const Lfr& a, const std::function<double(int)>& valueOf, Conditioning conditioning) {
    return Evaluator(a).at(valueOf, conditioning);
}

Eigen::MatrixXcd Evaluator::at(const ComplexParameterValue& parameterValue, std::complex<double> inverseS,
                               const FullBlockValue& fullValue, Conditioning conditioning) const {
    if (!lfr_.hasFullBlocks()) return at(parameterValue, inverseS, conditioning);
    const Index n = lfr_.n();
    Eigen::MatrixXcd Delta = Eigen::MatrixXcd::Zero(n, n);
    Index k = 0;
    for (const auto& b : lfr_.blocks()) {
        if (b.scalar()) Delta.diagonal().segment(k, b.size).setConstant(blockValue(b, parameterValue, inverseS));
        else Delta.block(k, k, b.size, b.size) = fullValue(b.param);
        k += b.size;
    }
    const char* singular = "I - A Delta is singular at the given values and full blocks";
    const Eigen::MatrixXcd X =
        equilibratedSolve<Eigen::MatrixXcd>(Eigen::MatrixXcd::Identity(n, n) - lfr_.A() * Delta,
                                            lfr_.B().cast<std::complex<double>>(), conditioning, singular);
    const Eigen::MatrixXcd G = lfr_.D() + lfr_.C() * (Delta * X);
    if (!G.allFinite()) throw NumericalError("the LFR's value is not finite at the given values and full blocks");
    return G;
}

std::complex<double> integratorValue(const Lfr& a, std::optional<std::complex<double>> s) {
    const bool dynamic = a.integratorSize() > 0;
    if (dynamic != s.has_value())
        throw InputError(dynamic ? "a dynamic LFR (with the integrator block 1/s) is evaluated at a frequency s"
                                 : "a static LFR has no frequency s");
    if (!s) return 0.0;
    if (*s == 0.0) throw InputError("s = 0 is the pole of the integrator block 1/s");
    return 1.0 / *s;
}

Eigen::MatrixXcd evaluate(const Lfr& a, const ComplexParameterValue& parameterValue, std::complex<double> inverseS,
                          Conditioning conditioning) {
    return Evaluator(a).at(parameterValue, inverseS, conditioning);
}

namespace {
// LAPACK's LU with partial pivoting and solve, the routines behind NumPy's solve and Octave's
// backslash (on this machine the same library: the system's LAPACK).
extern "C" void dgesv_(const int* n, const int* nrhs, double* a, const int* lda, int* ipiv, double* b, const int* ldb,
                       int* info);
extern "C" void zgesv_(const int* n, const int* nrhs, std::complex<double>* a, const int* lda, int* ipiv,
                       std::complex<double>* b, const int* ldb, int* info);
extern "C" void dgetrf_(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info);
extern "C" void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv, int* info);
extern "C" void dgecon_(const char* norm, const int* n, const double* a, const int* lda, const double* anorm,
                        double* rcond, double* work, int* iwork, int* info);
extern "C" void zgecon_(const char* norm, const int* n, const std::complex<double>* a, const int* lda,
                        const double* anorm, double* rcond, std::complex<double>* work, double* rwork, int* info);

// OpenBLAS (Debian's LAPACK of choice) starts threads of its own; the solves here are small, and
// run in forked workers too, so it is kept to the calling thread where it is the LAPACK linked.
void singleThreadedLapack() {
    static const bool once = [] {
        using SetThreads = void (*)(int);
        if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
        return true;
    }();
    (void)once;
}

template <class Matrix>
bool lapackSolve(Matrix S, Matrix& X) {  // solves S X = B, B given in X; false where S is singular
    singleThreadedLapack();
    const int n = static_cast<int>(S.rows()), nrhs = static_cast<int>(X.cols());
    std::vector<int> pivots(static_cast<std::size_t>(n));
    int info = 0;
    if constexpr (std::is_same_v<typename Matrix::Scalar, double>)
        dgesv_(&n, &nrhs, S.data(), &n, pivots.data(), X.data(), &n, &info);
    else zgesv_(&n, &nrhs, S.data(), &n, pivots.data(), X.data(), &n, &info);
    return info == 0;
}

// The reciprocal condition number (1-norm, LAPACK's estimate) of S; 0 where S is singular.
template <class Matrix>
double lapackRcond(Matrix S) {
    singleThreadedLapack();
    const int n = static_cast<int>(S.rows());
    const double norm = S.cwiseAbs().colwise().sum().maxCoeff();
    std::vector<int> pivots(static_cast<std::size_t>(n));
    int info = 0;
    double rcond = 0;
    if constexpr (std::is_same_v<typename Matrix::Scalar, double>) {
        dgetrf_(&n, &n, S.data(), &n, pivots.data(), &info);
        std::vector<double> work(4 * static_cast<std::size_t>(n));
        if (info == 0) dgecon_("1", &n, S.data(), &n, &norm, &rcond, work.data(), pivots.data(), &info);
    } else {
        zgetrf_(&n, &n, S.data(), &n, pivots.data(), &info);
        std::vector<std::complex<double>> work(2 * static_cast<std::size_t>(n));
        std::vector<double> real(2 * static_cast<std::size_t>(n));
        if (info == 0) zgecon_("1", &n, S.data(), &n, &norm, &rcond, work.data(), real.data(), &info);
    }
    return info == 0 ? rcond : 0.0;
}

template <class Matrix>
DenseSolve denseSolveAtDiagonal(const Lfr& a, const Eigen::Matrix<typename Matrix::Scalar, Eigen::Dynamic, 1>& d) {
    using Scalar = typename Matrix::Scalar;
    const Matrix S = Matrix::Identity(a.n(), a.n()) - a.A().template cast<Scalar>() * d.asDiagonal();
    // The condition after equilibration: what no scaling of the parameters' units removes.
    const double rcond = lapackRcond(equilibrate(S).scaled);
    Matrix X = a.B().template cast<Scalar>();
    if (!lapackSolve(S, X)) return {Eigen::MatrixXcd::Constant(a.rows(), a.cols(), INFINITY), INFINITY};
    const Matrix G = a.D().template cast<Scalar>() + a.C().template cast<Scalar>() * (d.asDiagonal() * X);
    return {G.template cast<std::complex<double>>(), rcond > 0 ? 1.0 / rcond : INFINITY};
}
}  // namespace

DenseSolve evaluateByDenseSolve(const Lfr& a, const std::function<double(int)>& parameterValue,
                                std::complex<double> inverseS) {
    if (a.n() == 0) return {a.D().cast<std::complex<double>>(), 1.0};
    // Real where Delta is (a static model), as a user's code would have it.
    if (a.integratorSize() == 0) return denseSolveAtDiagonal<MatrixXd>(a, a.deltaDiagonal(parameterValue));
    return denseSolveAtDiagonal<Eigen::MatrixXcd>(a, complexDeltaDiagonal(a, parameterValue, inverseS));
}

namespace {
// The coordinates `closed` of Delta fixed at `values`: M_oo + M_oc Dc (I - M_cc Dc)^-1 M_co, the
// coordinates `open` (labelled openLabels) left. Singular where I - M_cc Dc is.
template <class S>
std::optional<BasicLfr<S>> closeCoordinates(const BasicLfr<S>& a, const std::vector<int>& closed,
                                            const std::vector<S>& values, const std::vector<int>& open,
                                            const std::vector<BlockLabel>& openLabels) {
    using Matrix = MatrixOf<S>;
    const Index n = a.n();
    std::vector<int> outRows(a.rows()), outCols(a.cols());
    std::iota(outRows.begin(), outRows.end(), static_cast<int>(n));
    std::iota(outCols.begin(), outCols.end(), static_cast<int>(n));
    const Matrix& M = a.M();
    using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
    const Vector dc = Eigen::Map<const Vector>(values.data(), static_cast<Index>(values.size()));
    const Matrix Acc = M(closed, closed);
    const Eigen::PartialPivLU<Matrix> lu(Matrix(identity<S>(Acc.rows()) - Acc * dc.asDiagonal()));
    bool singular;
    if constexpr (std::is_same_v<S, cas::Rational>) singular = lu.determinant() == 0;
    else singular = !(lu.rcond() > 1e-15);
    if (singular) return std::nullopt;
    // K = Dc (I - Acc Dc)^-1, applied to [A_co B_c] at once.
    std::vector<int> openAndIn = open;
    openAndIn.insert(openAndIn.end(), outCols.begin(), outCols.end());
    const Matrix right = dc.asDiagonal() * lu.solve(Matrix(M(closed, openAndIn)));
    std::vector<int> openAndOut = open;
    openAndOut.insert(openAndOut.end(), outRows.begin(), outRows.end());
    Matrix out = M(openAndOut, openAndIn) + M(openAndOut, closed) * right;
    return BasicLfr<S>(std::move(out), blocksOfLabels(openLabels), a.rows(), a.cols());
}
}  // namespace

template <class S>
BasicLfr<S> closeBlocks(const BasicLfr<S>& a,
                        const std::function<std::optional<typename BasicLfr<S>::Scalar>(const BlockLabel&)>& valueOf) {
    auto labels = coordinateLabels(a.blocks());
    std::vector<int> closed, open;
    std::vector<BlockLabel> openLabels;
    std::vector<S> values;
    for (std::size_t k = 0; k < labels.size(); ++k) {
        std::optional<S> v = labels[k].isConstant() ? std::optional<S>(S(1)) : std::nullopt;
        if (auto given = valueOf(labels[k])) {
            if (!labels[k].scalar()) throw InputError("a full block is closed by a matrix, not a value");
            v = given;
        }
        if (v) {
            closed.push_back(static_cast<int>(k));
            values.push_back(*v);
        } else {
            open.push_back(static_cast<int>(k));
            openLabels.push_back(labels[k]);
        }
    }
    if (closed.empty()) return a;
    auto out = closeCoordinates(a, closed, values, open, openLabels);
    if (!out) throw NumericalError("closing blocks: I - A Delta is singular at the given values");
    return std::move(*out);
}

template Lfr closeBlocks<double>(const Lfr&, const std::function<std::optional<double>(const BlockLabel&)>&);
template ExactLfr closeBlocks<cas::Rational>(const ExactLfr&,
                                             const std::function<std::optional<cas::Rational>(const BlockLabel&)>&);
template ComplexLfr closeBlocks<std::complex<double>>(
    const ComplexLfr&, const std::function<std::optional<std::complex<double>>(const BlockLabel&)>&);

template <class S>
BasicLfr<S> interconnect(const BasicLfr<S>& a, const MatrixOf<S>& F, const MatrixOf<S>& E, const MatrixOf<S>& select) {
    const Index n = a.n(), m = a.cols(), p = a.rows(), inputs = E.cols(), outputs = select.rows();
    if (F.rows() != m || F.cols() != p || E.rows() != m || select.cols() != p)
        throw InputError("interconnection: F must be " + std::to_string(m) + " x " + std::to_string(p) + ", E have " +
                         std::to_string(m) + " rows and the output selection " + std::to_string(p) + " columns");
    // Delta = diag(I_m (the loop, w = u), Delta_a): z_loop = F y + E r, y = C w + D u.
    MatrixOf<S> M = MatrixOf<S>::Zero(m + n + outputs, m + n + inputs);
    M.topLeftCorner(m, m) = F * a.D();
    M.block(0, m, m, n) = F * a.C();
    M.topRightCorner(m, inputs) = E;
    M.block(m, 0, n, m) = a.B();
    M.block(m, m, n, n) = a.A();
    M.bottomLeftCorner(outputs, m) = select * a.D();
    M.block(m + n, m, outputs, n) = select * a.C();
    std::vector<Block> blocks{Block::constant(m)};
    blocks.insert(blocks.end(), a.blocks().begin(), a.blocks().end());
    const BasicLfr<S> open(std::move(M), std::move(blocks), outputs, inputs);
    // Only the loop is closed (a's own constant blocks may need its parameter blocks to be invertible).
    std::vector<int> loop(static_cast<std::size_t>(m)), rest(static_cast<std::size_t>(n));
    std::iota(loop.begin(), loop.end(), 0);
    std::iota(rest.begin(), rest.end(), static_cast<int>(m));
    const std::vector<BlockLabel> restLabels = coordinateLabels(a.blocks());
    auto closed = closeCoordinates(open, loop, std::vector<S>(static_cast<std::size_t>(m), S(1)), rest, restLabels);
    if (!closed)
        throw NumericalError(
            "the interconnection is not well-posed: I - F D (the loop of the connected signals) is "
            "singular");
    return std::move(*closed);
}
template Lfr interconnect<double>(const Lfr&, const MatrixXd&, const MatrixXd&, const MatrixXd&);
template ExactLfr interconnect<cas::Rational>(const ExactLfr&, const MatrixOf<cas::Rational>&,
                                              const MatrixOf<cas::Rational>&, const MatrixOf<cas::Rational>&);

Lfr substitute(const Lfr& a, int param, const Lfr& by) {
    if (by.rows() != 1 || by.cols() != 1) throw InputError("substitution needs a scalar LFR");
    auto labels = coordinateLabels(a.blocks());
    std::vector<int> rest, replaced;
    std::vector<BlockLabel> restLabels;
    for (std::size_t k = 0; k < labels.size(); ++k) {
        if (labels[k].isOf(param)) replaced.push_back(static_cast<int>(k));
        else {
            rest.push_back(static_cast<int>(k));
            restLabels.push_back(labels[k]);
        }
    }
    if (replaced.empty()) return a;
    const Index nR = rest.size(), r = replaced.size(), nb = by.n(), n = a.n();
    const Index nNew = nR + r + r * nb, p = a.rows(), m = a.cols();
    std::vector<int> outRows(p), outCols(m);
    std::iota(outRows.begin(), outRows.end(), static_cast<int>(n));
    std::iota(outCols.begin(), outCols.end(), static_cast<int>(n));
    const MatrixXd& M = a.M();
    // I_r (x) C_by and friends.
    MatrixXd IC = MatrixXd::Zero(r, r * nb), IB = MatrixXd::Zero(r * nb, r), IA = MatrixXd::Zero(r * nb, r * nb);
    for (Index k = 0; k < r; ++k) {
        IC.block(k, k * nb, 1, nb) = by.C();
        IB.block(k * nb, k, nb, 1) = by.B();
        IA.block(k * nb, k * nb, nb, nb) = by.A();
    }
    const double Db = by.D()(0, 0);
    std::vector<int> restAndOut = rest;
    restAndOut.insert(restAndOut.end(), outRows.begin(), outRows.end());
    MatrixXd out = MatrixXd::Zero(nNew + p, nNew + m);
    // Row groups: rest (z_R), constant block (z_J), copies of `by` (z_hat), outputs.
    auto place = [&](const std::vector<int>& rowSel, Index rowAt) {
        out.block(rowAt, 0, rowSel.size(), nR) = M(rowSel, rest);
        out.block(rowAt, nR, rowSel.size(), r) = Db * M(rowSel, replaced);
        out.block(rowAt, nR + r, rowSel.size(), r * nb) = M(rowSel, replaced) * IC;
        out.block(rowAt, nNew, rowSel.size(), m) = M(rowSel, outCols);
    };
    place(rest, 0);
    place(replaced, nR);
    out.block(nR + r, nR, r * nb, r) = IB;
    out.block(nR + r, nR + r, r * nb, r * nb) = IA;
    place(outRows, nNew);
    std::vector<BlockLabel> newLabels = restLabels;
    newLabels.insert(newLabels.end(), r, BlockLabel::constant());
    auto byLabels = coordinateLabels(by.blocks());
    for (Index k = 0; k < r; ++k) newLabels.insert(newLabels.end(), byLabels.begin(), byLabels.end());
    return mergeBlocks(Lfr(std::move(out), blocksOfLabels(newLabels), p, m));
}

Lfr randomLfr(const std::vector<Block>& blocks, Index rows, Index cols, unsigned seed) {
    std::mt19937 gen(seed);
    std::normal_distribution<double> normal;
    const Index n = totalSize(blocks);
    MatrixXd M(n + rows, n + cols);
    for (Index i = 0; i < M.rows(); ++i)
        for (Index j = 0; j < M.cols(); ++j) M(i, j) = normal(gen) / std::sqrt(double(std::max<Index>(n, 1)));
    return Lfr(std::move(M), blocks, rows, cols);
}

}  // namespace lfrc::realize
