// Generalized LFR objects in the special form of [Hecker, §2.3.5]: a standard upper LFT
// G = D + C Delta (I - A Delta)^-1 B whose Delta = diag(I_r0, delta_1 I_r1, ...) may hold the
// constant block `1` (and, for descriptor models, the integrator block `1/s`).
#pragma once
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <complex>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/rational.hpp"

namespace lfrc::realize {

using Eigen::Index;
using Eigen::MatrixXd;

// The kinds of block, from realize/lfr/block_kinds.inc.
enum class BlockKind {
#define LFRC_BLOCK_KIND(kind, word, ofParameter, scalar, name, mussvSign) kind,
#include "lfrc/realize/lfr/block_kinds.inc"
#undef LFRC_BLOCK_KIND
};
struct BlockKindInfo {
    const char* word;
    bool ofParameter;
    bool scalar;
    const char* name;  // of a fixed kind's blocks ("1/s", "1"); a parameter's are named by it
    int mussvSign;
};
const BlockKindInfo& kindInfo(BlockKind kind);
std::optional<BlockKind> blockKindOfWord(const std::string& word);
std::optional<BlockKind> fixedBlockKindOfName(const std::string& name);  // "1/s" -> Integrator

// What one coordinate of Delta is: a kind, for the kinds of a parameter its index, and for a full
// block which occurrence of it (the coordinates of one occurrence form one block).
struct BlockLabel {
    BlockKind kind = BlockKind::Constant;
    int param = -1;  // the parameter's index (>= 0) for the kinds ofParameter, -1 otherwise
    int copy = 0;    // a full block's occurrence

    static BlockLabel integrator() { return {BlockKind::Integrator, -1}; }
    static BlockLabel constant() { return {BlockKind::Constant, -1}; }
    static BlockLabel real(int param) { return {BlockKind::Real, param}; }
    static BlockLabel complex(int param) { return {BlockKind::Complex, param}; }
    static BlockLabel full(int param, int copy = 0) { return {BlockKind::Full, param, copy}; }
    bool ofParameter() const { return kindInfo(kind).ofParameter; }
    bool scalar() const { return kindInfo(kind).scalar; }
    bool isIntegrator() const { return kind == BlockKind::Integrator; }
    bool isConstant() const { return kind == BlockKind::Constant; }
    bool isOf(int parameter) const { return ofParameter() && param == parameter; }
    bool operator==(const BlockLabel& o) const { return kind == o.kind && param == o.param && copy == o.copy; }
    bool operator!=(const BlockLabel& o) const { return !(*this == o); }
    // mergeBlocks' order: the fixed kinds in list order, then the parameters' blocks by parameter.
    bool operator<(const BlockLabel& o) const {
        const auto rank = [](const BlockLabel& l) { return l.ofParameter() ? 1 << 20 : static_cast<int>(l.kind); };
        if (rank(*this) != rank(o)) return rank(*this) < rank(o);
        return param != o.param ? param < o.param : copy < o.copy;
    }
};

// A block of Delta: `size` coordinates of one label.
struct Block : BlockLabel {
    Index size = 0;

    Block() = default;
    Block(BlockLabel label, Index coordinates) : BlockLabel(label), size(coordinates) {}
    Block(int realParameter, Index coordinates) : BlockLabel(BlockLabel::real(realParameter)), size(coordinates) {}
    static Block integrator(Index coordinates) { return {BlockLabel::integrator(), coordinates}; }
    static Block constant(Index coordinates) { return {BlockLabel::constant(), coordinates}; }
    static Block real(int param, Index coordinates) { return {BlockLabel::real(param), coordinates}; }
    bool operator==(const Block& o) const { return BlockLabel::operator==(o) && size == o.size; }
};

// The value a block takes: the parameter's (for the kinds of a parameter), 1, or 1/s.
template <class S, class ParameterValue>
S blockValue(const BlockLabel& label, const ParameterValue& parameterValue, const S& inverseS) {
    switch (label.kind) {
        case BlockKind::Integrator: return inverseS;
        case BlockKind::Constant: return S(1);
        case BlockKind::Real:
        case BlockKind::Complex: return S(parameterValue(label.param));
        case BlockKind::Full: break;  // a matrix, not a value per coordinate: evaluateWithDelta
    }
    LFRC_ASSERT(false, "a full block is evaluated with its matrix");
    return S(0);
}

// Each parameter's value where an LFR is evaluated in complex arithmetic (a complex parameter's may
// be complex; real parameters' real ones convert).
using ComplexParameterValue = std::function<std::complex<double>(int)>;

// Scalar double, or cas::Rational for an exact LFR (--exact): the algebra below is one template for both.
template <class ScalarType>
class BasicLfr {
public:
    using Scalar = ScalarType;
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    BasicLfr() = default;
    // M is (n + rows) x (n + cols), n the sum of the block sizes.
    BasicLfr(Matrix M, std::vector<Block> blocks, Index rows, Index cols);

    Index n() const { return n_; }
    Index rows() const { return rows_; }
    Index cols() const { return cols_; }
    const Matrix& M() const { return M_; }
    const std::vector<Block>& blocks() const { return blocks_; }

    auto A() const { return M_.topLeftCorner(n_, n_); }
    auto B() const { return M_.topRightCorner(n_, cols_); }
    auto C() const { return M_.bottomLeftCorner(rows_, n_); }
    auto D() const { return M_.bottomRightCorner(rows_, cols_); }

    // Total order: parameter blocks only (neither the constant nor the integrator block).
    Index order() const;
    Index blockSize(const BlockLabel& label) const;  // total size of the blocks of that label
    Index parameterSize(int param) const;            // of that parameter's blocks, of any kind
    Index constantSize() const { return blockSize(BlockLabel::constant()); }
    Index integratorSize() const { return blockSize(BlockLabel::integrator()); }
    bool hasFullBlocks() const;

    // The diagonal of Delta for given parameter values (constant block 1, integrator inverseS, which a
    // dynamic LFR needs; double only).
    Eigen::VectorXd deltaDiagonal(const std::function<double(int)>& valueOf,
                                  std::optional<double> inverseS = std::nullopt) const;

private:
    Matrix M_;
    std::vector<Block> blocks_;
    Index n_ = 0, rows_ = 0, cols_ = 0;
};
using Lfr = BasicLfr<double>;
using ExactLfr = BasicLfr<cas::Rational>;
// M complex: an LFR with its integrator block closed at a frequency (the hand-off to mu analysis).
using ComplexLfr = BasicLfr<std::complex<double>>;
template <>
Eigen::VectorXd Lfr::deltaDiagonal(const std::function<double(int)>& valueOf, std::optional<double> inverseS) const;

// The nearest double of every entry of an exact LFR.
Lfr rounded(const ExactLfr& a);

// The parameter blocks in mussv's convention, one row each: [-r 0] a real parameter repeated r times
// (the constant and integrator blocks are not uncertainties: closed before mu analysis).
Eigen::MatrixXi mussvBlocks(const std::vector<Block>& blocks);

// The label of each coordinate of Delta, in order.
std::vector<BlockLabel> coordinateLabels(const std::vector<Block>& blocks);

// The operations take both scalars; where nothing names the scalar (a braced list of LFRs, a
// matrix expression) it is double.
template <class S>
using MatrixOf = typename BasicLfr<S>::Matrix;

// --- Elementary objects [Hecker, Example 2.1] ---
template <class S = double>
BasicLfr<S> constantLfr(const MatrixOf<S>& D);
template <class S = double>
BasicLfr<S> scalarIdentity(const BlockLabel& label, Index size);  // delta * I_size
template <class S = double>
BasicLfr<S> elementary(const BlockLabel& label) {  // delta = Fu([0 1; 1 0], delta)
    return scalarIdentity<S>(label, 1);
}
template <class S = double>
BasicLfr<S> elementary(int param) {  // a real parameter
    return elementary<S>(BlockLabel::real(param));
}

// --- [Hecker, Lemma 2.1] ---
template <class S = double>
BasicLfr<S> sum(const std::vector<BasicLfr<S>>& terms);  // (i) parallel connection, any number of terms
template <class S>
BasicLfr<S> add(const BasicLfr<S>& a, const BasicLfr<S>& b);
template <class S>
BasicLfr<S> subtract(const BasicLfr<S>& a, const BasicLfr<S>& b);
template <class S>
BasicLfr<S> negate(const BasicLfr<S>& a);
template <class S>
BasicLfr<S> multiply(const BasicLfr<S>& a, const BasicLfr<S>& b);  // (ii) series connection a * b
template <class S>
BasicLfr<S> scale(const typename BasicLfr<S>::Scalar& c, const BasicLfr<S>& a);
template <class S>
BasicLfr<S> leftMultiply(const MatrixOf<S>& K, const BasicLfr<S>& a);  // K * a
template <class S>
BasicLfr<S> rightMultiply(const BasicLfr<S>& a, const MatrixOf<S>& K);  // a * K
template <class S>
BasicLfr<S> power(const BasicLfr<S>& a, int k);  // a^k by repeated products, k >= 1
template <class S = double>
BasicLfr<S> columns(const std::vector<BasicLfr<S>>& parts);  // (iii) [a b ...]
template <class S = double>
BasicLfr<S> rows(const std::vector<BasicLfr<S>>& parts);  // (iv) [a; b; ...]
template <class S = double>
BasicLfr<S> blockDiagonal(const std::vector<BasicLfr<S>>& parts);
template <class S>
BasicLfr<S> transpose(const BasicLfr<S>& a);  // (v)

// --- Interconnection [Hecker, Lemma 2.1] generalized: the inputs u of `a` driven by its own outputs y
// through u = F y + E r, the new outputs select * y, the new inputs r. The loop is the constant block of
// [Hecker, Corollary 2.2] (nothing inverted while building), closed at once with every constant block
// of `a`: NumericalError where the interconnection is not well-posed (I - F D singular there).
template <class S>
BasicLfr<S> interconnect(const BasicLfr<S>& a, const MatrixOf<S>& F, const MatrixOf<S>& E, const MatrixOf<S>& select);

// --- Inversion and fractions without numeric inversion [Hecker, Corollaries 2.2-2.4] ---
template <class S>
BasicLfr<S> inverse(const BasicLfr<S>& a);  // a must be square
template <class S>
BasicLfr<S> leftFraction(const BasicLfr<S>& ND, Index p);  // [N D] (D: last p columns) -> D^-1 N
template <class S>
BasicLfr<S> rightFraction(const BasicLfr<S>& ND, Index p);  // [N; D] (D: last p rows) -> N D^-1

// --- [Hecker, Lemma 2.4]: permutation of Delta; merging the blocks of one parameter ---
template <class S>
BasicLfr<S> permuteDelta(const BasicLfr<S>& a, const std::vector<Index>& order);  // new coordinate k = old order[k]
template <class S>
BasicLfr<S> mergeBlocks(const BasicLfr<S>& a);  // Delta = diag(1/s, 1, delta_1 I, delta_2 I, ...) in index order
template <class S>
BasicLfr<S> mergeBlocks(BasicLfr<S>&& a);  // M moved, not copied, where the blocks are merged already

// --- Evaluation and partial closing ---
// Fu(M, Delta) at given values (valueOf(param); the constant block is 1). Throws lfrc::Error when
// I - A Delta is singular there.
MatrixXd evaluate(const Lfr& a, const std::function<double(int)>& valueOf);
// Unchecked: no condition-number test, for the accuracy check, which compares the value with the
// model anyway (a chain like x^30 with x up to 10 is ill-conditioned, yet its triangular solve is
// exact); only a non-finite value throws.
enum class Conditioning { Checked, Unchecked };
MatrixXd evaluate(const Lfr& a, const std::function<double(int)>& valueOf, Conditioning conditioning);
// At complex s (the integrator block 1/s given as inverseS), a complex parameter's value complex.
Eigen::MatrixXcd evaluate(const Lfr& a, const ComplexParameterValue& parameterValue, std::complex<double> inverseS,
                          Conditioning conditioning = Conditioning::Checked);
// A full block's value: the r x r matrix of its parameter (Delta then a matrix, not a diagonal).
using FullBlockValue = std::function<Eigen::MatrixXcd(int)>;
// 1/s where `a` is evaluated at s: 0 (unused) for a static LFR; InputError when a dynamic LFR has
// no s, a static one has one, or s = 0 (the integrator's pole).
std::complex<double> integratorValue(const Lfr& a, std::optional<std::complex<double>> s);
// The same evaluations of one LFR at many points (the accuracy check's samples): what does not
// depend on the point (A as a sparse matrix and its LU's pattern, B, C, D) is made once. The LFR
// must outlive it; one thread at a time (the LU's column ordering is found at the first point).
class Evaluator {
public:
    explicit Evaluator(const Lfr& a);
    ~Evaluator();
    Evaluator(const Evaluator&) = delete;
    Evaluator& operator=(const Evaluator&) = delete;
    MatrixXd at(const std::function<double(int)>& valueOf, Conditioning conditioning = Conditioning::Checked) const;
    Eigen::MatrixXcd at(const ComplexParameterValue& parameterValue, std::complex<double> inverseS,
                        Conditioning conditioning = Conditioning::Checked) const;
    // With full blocks: the scalar blocks as above, each full block fullValue(its parameter).
    Eigen::MatrixXcd at(const ComplexParameterValue& parameterValue, std::complex<double> inverseS,
                        const FullBlockValue& fullValue, Conditioning conditioning = Conditioning::Checked) const;

private:
    template <class Scalar>
    Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> atDiagonal(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& d,
                                                                     Conditioning conditioning) const;
    struct Prepared;
    const Lfr& lfr_;
    std::unique_ptr<Prepared> prepared_;
};
// G as a user's code computes it: D + C Delta X with X from LAPACK's dense LU with partial pivoting
// (gesv) of I - A Delta, neither equilibrated nor sparse (NumPy's solve, Octave's backslash), and
// the condition number of I - A Delta with rows and columns equilibrated (1-norm, Eigen's estimate;
// infinite where it is singular: the part of the condition no choice of units removes). lfrc's own evaluation above
// equilibrates, so an ill-conditioned LFR can evaluate well there and badly in the user's hands: the accuracy check
// compares both.
struct DenseSolve {
    Eigen::MatrixXcd value;
    double condition;
};
DenseSolve evaluateByDenseSolve(const Lfr& a, const std::function<double(int)>& parameterValue,
                                std::complex<double> inverseS);
// Shared by evaluation and normalization: whether I - A Delta deserves a sparse LU (beyond small
// sizes, mostly zeros, as realizations are), and that matrix for the diagonal d of Delta.
bool worthSparse(const Eigen::Ref<const MatrixXd>& A);
template <class Scalar>
Eigen::SparseMatrix<Scalar> identityMinus(const Eigen::SparseMatrix<double>& A,
                                          const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& d) {
    Eigen::SparseMatrix<Scalar> identity(A.rows(), A.cols());
    identity.setIdentity();
    Eigen::SparseMatrix<Scalar> S = identity - Eigen::SparseMatrix<Scalar>(A.cast<Scalar>() * d.asDiagonal());
    S.makeCompressed();
    return S;
}
template <class Scalar>
Eigen::SparseMatrix<Scalar> identityMinus(const MatrixXd& A, const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& d) {
    return identityMinus<Scalar>(Eigen::SparseMatrix<double>(A.sparseView()), d);
}

// Closes the blocks for which valueOf returns a value, leaving an LFR in the other blocks.
template <class S>
BasicLfr<S> closeBlocks(const BasicLfr<S>& a,
                        const std::function<std::optional<typename BasicLfr<S>::Scalar>(const BlockLabel&)>& valueOf);
// Nested substitution of parameter `param` by the scalar LFR `by`
// [Marcos et al., Lemma 2]; the interconnection is kept in a constant block, so nothing is inverted.
Lfr substitute(const Lfr& a, int param, const Lfr& by);

// What a numerical method hands on: the LFR and what its user should know about the numerics.
struct NumericalRealization {
    Lfr lfr;
    std::string note;
};

// Random matrices for tests and benchmarks.
Lfr randomLfr(const std::vector<Block>& blocks, Index rows, Index cols, unsigned seed);

}  // namespace lfrc::realize
