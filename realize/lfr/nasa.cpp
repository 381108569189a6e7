#include "lfrc/realize/lfr/nasa.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <optional>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/cas/laurent.hpp"
#include "lfrc/cas/linear_algebra.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/realize_form.hpp"
#include "lfrc/reduce/etd.hpp"
#include "lfrc/reduce/scalar.hpp"

namespace lfrc::realize {
using namespace GiNaC;

namespace {

// The stacked observability matrices hold one block row per word of the cross terms (13), every
// combination of powers up to the degrees: beyond this many rows the method is not the tool.
constexpr Index kMaxStackedRows = 200000;
// A rank decision whose singular values on either side of the cut differ by less is reported.
constexpr double kCloseRankRatio = 1e3;

}  // namespace

CoefficientMatrices coefficientMatrices(const matrix& m, const std::vector<symbol>& parameters,
                                        const std::vector<int>& order) {
    const std::size_t k = parameters.size();
    std::vector<std::vector<cas::LaurentTerm>> entries;  // row-major
    std::vector<int> highest(k, 0), lowest(k, 0);
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            entries.push_back(cas::laurentTerms(m(i, j), parameters));
            for (const auto& t : entries.back())
                for (std::size_t p = 0; p < k; ++p) {
                    highest[p] = std::max(highest[p], t.exponents[p]);
                    lowest[p] = std::min(lowest[p], t.exponents[p]);
                }
        }
    CoefficientMatrices out;
    out.rows = m.rows();
    out.cols = m.cols();
    std::vector<int> positive(k, -1), negative(k, -1);
    auto addVariable = [&](int p, bool reciprocal, int degree) {
        (reciprocal ? negative : positive)[p] = static_cast<int>(out.parameter.size());
        out.parameter.push_back(p);
        out.reciprocal.push_back(reciprocal);
        out.degree.push_back(degree);
    };
    for (int p : order) {
        if (highest[p] > 0) addVariable(p, false, highest[p]);
        if (lowest[p] < 0) addVariable(p, true, -lowest[p]);
    }
    for (std::size_t e = 0; e < entries.size(); ++e)
        for (const auto& t : entries[e]) {
            std::vector<int> alpha(out.parameter.size(), 0);
            for (std::size_t p = 0; p < k; ++p) {
                if (t.exponents[p] > 0) alpha[positive[p]] = t.exponents[p];
                if (t.exponents[p] < 0) alpha[negative[p]] = -t.exponents[p];
            }
            const ex value = t.coefficient.evalf();
            LFRC_ASSERT(is_a<numeric>(value), "a Laurent coefficient is a number");
            auto it = out.terms.try_emplace(alpha, MatrixXd::Zero(out.rows, out.cols)).first;
            it->second(e / m.cols(), e % m.cols()) += ex_to<numeric>(value).to_double();
        }
    return out;
}

void NasaDiagnostics::merge(const NasaDiagnostics& other) {
    coefficientError = std::max(coefficientError, other.coefficientError);
    nilpotencyError = std::max(nilpotencyError, other.nilpotencyError);
    augmentedStates += other.augmentedStates;
    failedConditions += other.failedConditions;
    closeRanks.insert(closeRanks.end(), other.closeRanks.begin(), other.closeRanks.end());
}

std::string NasaDiagnostics::summary() const {
    std::string out = "maxtest: coefficients to " + cas::scientific(coefficientError, 1) + ", P_ii nilpotent to " +
                      cas::scientific(nilpotencyError, 1) + "; ";
    out += failedConditions == 0 ? std::string("every rank condition (27) held")
                                 : std::to_string(failedConditions) + " rank conditions (27) met by adding " +
                                       std::to_string(augmentedStates) + " states";
    if (!closeRanks.empty()) {
        out += "; close rank decisions (sigma ratio below 1e3, see --svd-tol):";
        for (const auto& c : closeRanks) out += " " + c + ";";
        out.pop_back();
    }
    return out;
}

namespace {

// The words of the cross terms (13) that end at variable n, as exponent vectors: a prefix (the
// exponents of the variables before n, each 0..eta, mixed radix with the first variable fastest)
// and a power 1..eta_n of n; word index (power - 1) * prefixCount(n) + prefix index, so the words
// of one power of n are contiguous.
class Words {
public:
    explicit Words(std::vector<int> degree) : degree_(std::move(degree)) {}
    std::size_t variables() const { return degree_.size(); }
    int degree(std::size_t v) const { return degree_[v]; }
    Index prefixCount(std::size_t n) const {
        Index count = 1;
        for (std::size_t v = 0; v < n; ++v) count *= degree_[v] + 1;
        return count;
    }
    Index wordCount(std::size_t n) const { return degree_[n] * prefixCount(n); }
    Index prefixIndex(const std::vector<int>& alpha, std::size_t n) const {
        Index index = 0, radix = 1;
        for (std::size_t v = 0; v < n; ++v) {
            index += alpha[v] * radix;
            radix *= degree_[v] + 1;
        }
        return index;
    }
    std::vector<int> word(Index index, std::size_t n) const {
        std::vector<int> alpha(degree_.size(), 0);
        Index prefix = index % prefixCount(n);
        alpha[n] = static_cast<int>(index / prefixCount(n)) + 1;
        for (std::size_t v = 0; v < n; ++v) {
            alpha[v] = static_cast<int>(prefix % (degree_[v] + 1));
            prefix /= degree_[v] + 1;
        }
        return alpha;
    }

private:
    std::vector<int> degree_;
};

// L, R and the blocks of P of (8) as they are solved; P[v][w] (v < w) is empty until solved.
struct Blocks {
    Index rows, cols;
    std::vector<MatrixXd> L, R;
    std::vector<std::vector<std::optional<MatrixXd>>> P;
    Index size(std::size_t v) const { return L[v].cols(); }
};

struct Problem {
    const CoefficientMatrices& S;
    Words words;
    double tolerance;  // relative rank tolerance of the SVDs
    double residual;   // absolute: what of C outside the span of A counts as zero
    NasaDiagnostics& diagnostics;
    std::vector<std::string> names;  // of the variables, for messages

    MatrixXd coefficient(const std::vector<int>& alpha) const {
        const auto it = S.terms.find(alpha);
        return it == S.terms.end() ? MatrixXd::Zero(S.rows, S.cols) : it->second;
    }
};

void noteCloseRank(const Eigen::VectorXd& sigma, Index rank, const std::string& what, Problem& problem) {
    if (rank == 0 || rank >= sigma.size() || sigma(rank) <= 0) return;
    const double ratio = sigma(rank - 1) / sigma(rank);
    if (ratio < kCloseRankRatio)
        problem.diagnostics.closeRanks.push_back(what + ": rank " + std::to_string(rank) + ", ratio " +
                                                 cas::scientific(ratio, 1));
}

// [Belcastro et al., Theorem, Eqs. (15)-(20)]: out * state^(k-1) * in = H_k for k = 1..eta and
// zero beyond, from the SVD of the block Hankel matrix (15) and its shift (16): the minimal
// realization of a finite sequence, controllable and observable, state nilpotent of index <= eta.
struct Chain {
    MatrixXd out, state, in;
};
Chain realizeSequence(const std::vector<MatrixXd>& H, const std::string& what, Problem& problem) {
    const auto eta = static_cast<Index>(H.size());
    const Index p = H[0].rows(), m = H[0].cols();
    const MatrixXd H0 = cas::blockHankel(H, 0, eta, p, m), H1 = cas::blockHankel(H, 1, eta, p, m);
    const cas::RankedSvd s = cas::rankedSvd(H0, problem.tolerance, Eigen::ComputeThinU | Eigen::ComputeThinV);
    noteCloseRank(s.singularValues, s.rank, what, problem);
    const Index r = s.rank;
    const Eigen::VectorXd root = s.singularValues.head(r).cwiseSqrt();
    const MatrixXd U = s.U.leftCols(r), V = s.V.leftCols(r);
    Chain c;
    // L_bar = U root, R_bar = root V^T (18); their pseudo-inverses are root^-1 U^T and V root^-1 (20).
    c.out = (U * root.asDiagonal()).topRows(p);
    c.in = (root.asDiagonal() * V.transpose()).leftCols(m);
    c.state = root.cwiseInverse().asDiagonal() * U.transpose() * H1 * V * root.cwiseInverse().asDiagonal();
    return c;
}

// Obs_0..Obs_upTo of (22b), (23b): for each word ending at n, the row block
// L_i1 P_i1i1^(xi-1) P_i1i2 ... P_(.)n P_nn^(xi_n - 1), stacked in the order of Words. Built from
// the entry rows (the empty prefix: L_n; a prefix ending at i: Obs_i P_in) times powers of P_nn.
std::vector<MatrixXd> observabilities(const Blocks& b, const Problem& problem, std::size_t upTo) {
    const Words& words = problem.words;
    std::vector<MatrixXd> obs;
    for (std::size_t n = 0; n <= upTo; ++n) {
        const Index prefixes = words.prefixCount(n), p = b.rows;
        MatrixXd entry = MatrixXd::Zero(prefixes * p, b.size(n));
        entry.topRows(p) = b.L[n];
        for (std::size_t i = 0; i < n; ++i) {
            LFRC_ASSERT(b.P[i][n].has_value(), "P_in is solved before block row n");
            const MatrixXd through = obs[i] * *b.P[i][n];
            for (Index w = 0; w < words.wordCount(i); ++w)
                entry.middleRows(words.prefixIndex(words.word(w, i), n) * p, p) = through.middleRows(w * p, p);
        }
        MatrixXd o(words.wordCount(n) * p, b.size(n));
        for (int k = 0; k < words.degree(n); ++k) {
            o.middleRows(k * prefixes * p, prefixes * p) = entry;
            entry = entry * *b.P[n][n];
        }
        obs.push_back(std::move(o));
    }
    return obs;
}

// B_j of (24): [R_j, P_jj R_j, ..., P_jj^(eta_j - 1) R_j].
MatrixXd controllability(const Blocks& b, const Problem& problem, std::size_t j) {
    const int eta = problem.words.degree(j);
    MatrixXd out(b.size(j), eta * b.cols), power = b.R[j];
    for (int k = 0; k < eta; ++k) {
        out.middleCols(k * b.cols, b.cols) = power;
        power = *b.P[j][j] * power;
    }
    return out;
}

// S_bar of (25): block (word u ending at n, power t of j) is S_(u delta_j^t).
MatrixXd crossTerms(const Problem& problem, std::size_t n, std::size_t j) {
    const Index p = problem.S.rows, q = problem.S.cols;
    const int eta = problem.words.degree(j);
    MatrixXd out(problem.words.wordCount(n) * p, eta * q);
    for (Index w = 0; w < problem.words.wordCount(n); ++w) {
        std::vector<int> alpha = problem.words.word(w, n);
        for (int t = 1; t <= eta; ++t) {
            alpha[j] = t;
            out.block(w * p, (t - 1) * q, p, q) = problem.coefficient(alpha);
        }
    }
    return out;
}

// An orthonormal basis of the part of the columns of C outside the column space of A (empty when
// the column rank condition rank[A C] = rank[A] of (27) holds).
MatrixXd outsideColumns(const MatrixXd& A, const MatrixXd& C, const Problem& problem) {
    MatrixXd residual = C;
    if (A.cols() > 0 && A.norm() > 0) {
        const MatrixXd Q = cas::orthonormalBasis(A, problem.tolerance * A.norm());
        residual -= Q * (Q.transpose() * C);
    }
    return cas::orthonormalBasis(residual, problem.residual);
}

// The least-norm least-squares solution of A X = C (zero when A has no rows, columns or rank, or C
// no columns).
MatrixXd leastSquares(const MatrixXd& A, const MatrixXd& C) {
    if (A.rows() == 0 || A.cols() == 0 || C.cols() == 0) return MatrixXd::Zero(A.cols(), C.cols());
    const Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(A);
    // Rank 0 would solve an empty triangular system, which Eigen does through a null pointer.
    if (cod.rank() == 0) return MatrixXd::Zero(A.cols(), C.cols());
    return cod.solve(C);
}

// (29): L_v <- [L_v L_hat], P_vv <- diag(P_vv, P_hat), R_v <- [R_v; R_hat]; every solved P_iv gains
// zero columns and every solved P_vw zero rows, so the earlier solutions are kept.
void appendStates(Blocks& b, std::size_t v, const MatrixXd& newL, const MatrixXd& newP, const MatrixXd& newR) {
    const Index old = b.size(v), added = newP.rows();
    MatrixXd L(b.rows, old + added), R(old + added, b.cols), P = MatrixXd::Zero(old + added, old + added);
    L << b.L[v], newL;
    R << b.R[v], newR;
    P.topLeftCorner(old, old) = *b.P[v][v];
    P.bottomRightCorner(added, added) = newP;
    b.L[v] = std::move(L);
    b.R[v] = std::move(R);
    b.P[v][v] = std::move(P);
    for (std::size_t i = 0; i < v; ++i)
        if (b.P[i][v])
            b.P[i][v]->conservativeResize(Eigen::NoChange, old + added), b.P[i][v]->rightCols(added).setZero();
    for (std::size_t w = v + 1; w < b.P.size(); ++w)
        if (b.P[v][w])
            b.P[v][w]->conservativeResize(old + added, Eigen::NoChange), b.P[v][w]->bottomRows(added).setZero();
}

// The row rank condition of (27) for block column j: R_j and P_jj are augmented by a nilpotent
// chain of index <= eta_j [Belcastro et al., Lemma, Eq. (28)] whose B_j rows span D (the rows of
// S_bar outside the row space of B_j): the minimal realization of D read as a sequence in delta_j.
void augmentRows(Blocks& b, Problem& problem, std::size_t j, const MatrixXd& D) {
    const int eta = problem.words.degree(j);
    std::vector<MatrixXd> sequence;
    for (int t = 0; t < eta; ++t) sequence.push_back(D.middleCols(t * b.cols, b.cols));
    const Chain c = realizeSequence(sequence, "row augmentation of " + problem.names[j], problem);
    problem.diagnostics.augmentedStates += c.state.rows();
    appendStates(b, j, MatrixXd::Zero(b.rows, c.state.rows()), c.state, c.in);
}

// The column rank condition of (27) for block row n: new states of block n whose Obs_n columns
// span E. They form a nilpotent chain (the dual of the Lemma) entered from every prefix: from the
// empty one through L_hat_n, from a prefix ending at i through P_in's new columns, which needs the
// entry rows inside the column space of Obs_i (augmented the same way first when they are not).
void augmentColumns(Blocks& b, Problem& problem, std::size_t n, const MatrixXd& E) {
    const Words& words = problem.words;
    const Index p = b.rows, prefixes = words.prefixCount(n);
    std::vector<MatrixXd> sequence;
    for (int t = 0; t < words.degree(n); ++t) sequence.push_back(E.middleRows(t * prefixes * p, prefixes * p));
    const Chain c = realizeSequence(sequence, "column augmentation of " + problem.names[n], problem);
    const Index added = c.state.rows();
    if (added == 0) return;
    std::vector<MatrixXd> enter(n);
    for (std::size_t i = 0; i < n; ++i) {
        MatrixXd F(words.wordCount(i) * p, added);
        for (Index w = 0; w < words.wordCount(i); ++w)
            F.middleRows(w * p, p) = c.out.middleRows(words.prefixIndex(words.word(w, i), n) * p, p);
        MatrixXd obs = observabilities(b, problem, i)[i];
        const MatrixXd outside = outsideColumns(obs, F, problem);
        if (outside.cols() > 0) {
            augmentColumns(b, problem, i, outside);
            obs = observabilities(b, problem, i)[i];
        }
        enter[i] = leastSquares(obs, F);
    }
    problem.diagnostics.augmentedStates += added;
    appendStates(b, n, c.out.topRows(p), c.state, MatrixXd::Zero(added, b.cols));
    for (std::size_t i = 0; i < n; ++i) b.P[i][n]->rightCols(added) = enter[i];
}

// Step 2: L_i, R_i, P_ii from the pure powers of variable i (Theorem).
void diagonalBlock(Blocks& b, Problem& problem, std::size_t i) {
    std::vector<MatrixXd> powers;
    for (int k = 1; k <= problem.words.degree(i); ++k) {
        std::vector<int> alpha(problem.words.variables(), 0);
        alpha[i] = k;
        powers.push_back(problem.coefficient(alpha));
    }
    const Chain c = realizeSequence(powers, "Hankel matrix of " + problem.names[i], problem);
    b.L[i] = c.out;
    b.R[i] = c.in;
    b.P[i][i] = c.state;
}

// Step 3: P_nj from Obs_n P_nj B_j = S_bar (21) once both rank conditions (27) hold.
void offDiagonalBlock(Blocks& b, Problem& problem, std::size_t n, std::size_t j) {
    const MatrixXd C = crossTerms(problem, n, j);
    MatrixXd B = controllability(b, problem, j);
    const MatrixXd outsideRows = outsideColumns(B.transpose(), C.transpose(), problem);
    if (outsideRows.cols() > 0) {
        ++problem.diagnostics.failedConditions;
        augmentRows(b, problem, j, outsideRows.transpose());
        B = controllability(b, problem, j);
    }
    MatrixXd A = observabilities(b, problem, n)[n];
    const MatrixXd outside = outsideColumns(A, C, problem);
    if (outside.cols() > 0) {
        ++problem.diagnostics.failedConditions;
        augmentColumns(b, problem, n, outside);
        A = observabilities(b, problem, n)[n];
    }
    // The least-norm solution X = A^+ C B^+ (exact now that both conditions hold).
    b.P[n][j] = leastSquares(B.transpose(), leastSquares(A, C).transpose()).transpose();
}

// Step 4, the paper's maxtest: every coefficient of the LFR (Obs_j R_j holds those of the words
// ending at j) against the model's, and the nilpotency of each P_ii.
void maxtest(const Blocks& b, Problem& problem, double scale) {
    const std::size_t k = problem.words.variables();
    if (k == 0) return;
    const auto obs = observabilities(b, problem, k - 1);
    const Index p = b.rows;
    for (std::size_t j = 0; j < k; ++j) {
        const MatrixXd coefficients = obs[j] * b.R[j];
        for (Index w = 0; w < problem.words.wordCount(j); ++w) {
            const double error =
                (coefficients.middleRows(w * p, p) - problem.coefficient(problem.words.word(w, j))).norm();
            problem.diagnostics.coefficientError = std::max(problem.diagnostics.coefficientError, error / scale);
        }
        const MatrixXd& Pjj = *b.P[j][j];
        MatrixXd power = MatrixXd::Identity(Pjj.rows(), Pjj.cols());
        for (int t = 0; t < problem.words.degree(j); ++t) power = power * Pjj;
        const double size = std::pow(std::max(Pjj.norm(), 1.0), problem.words.degree(j));
        problem.diagnostics.nilpotencyError = std::max(problem.diagnostics.nilpotencyError, power.norm() / size);
    }
}

// Powers of two that balance the rows and then the columns of the coefficients.
Eigen::VectorXd balancingScale(const std::vector<const MatrixXd*>& terms, Index count, bool rowsNotColumns) {
    Eigen::VectorXd scale = Eigen::VectorXd::Ones(count);
    for (Index i = 0; i < count; ++i) {
        double largest = 0;
        for (const MatrixXd* t : terms)
            largest =
                std::max(largest, rowsNotColumns ? t->row(i).cwiseAbs().maxCoeff() : t->col(i).cwiseAbs().maxCoeff());
        if (largest > 0) scale(i) = std::exp2(-std::round(std::log2(largest)));
    }
    return scale;
}

}  // namespace

std::vector<int> completeOrder(const std::vector<int>& given, const std::vector<std::string>& names) {
    std::vector<int> order;
    for (int p : given) {
        LFRC_ASSERT(p >= 0 && p < static_cast<int>(names.size()), "an order names parameters");
        if (std::find(order.begin(), order.end(), p) != order.end())
            throw OptionError("{order}: " + names[p] + " is given twice");
        order.push_back(p);
    }
    for (int p = 0; p < static_cast<int>(names.size()); ++p)
        if (std::find(order.begin(), order.end(), p) == order.end()) order.push_back(p);
    return order;
}

CoefficientMatrices reorder(const CoefficientMatrices& S, const std::vector<int>& order) {
    std::vector<std::size_t> from;  // new variable -> old variable
    for (int p : order)
        for (bool reciprocal : {false, true})
            for (std::size_t v = 0; v < S.parameter.size(); ++v)
                if (S.parameter[v] == p && S.reciprocal[v] == reciprocal) from.push_back(v);
    CoefficientMatrices out;
    out.rows = S.rows;
    out.cols = S.cols;
    for (std::size_t v : from) {
        out.parameter.push_back(S.parameter[v]);
        out.reciprocal.push_back(S.reciprocal[v]);
        out.degree.push_back(S.degree[v]);
    }
    for (const auto& [alpha, c] : S.terms) {
        std::vector<int> beta(from.size());
        for (std::size_t v = 0; v < from.size(); ++v) beta[v] = alpha[from[v]];
        out.terms.emplace(std::move(beta), c);
    }
    return out;
}

Lfr nasaLaurent(const matrix& m, const std::vector<symbol>& parameters, const NasaOptions& options,
                NasaDiagnostics& diagnostics) {
    std::vector<std::string> names;
    for (const auto& p : parameters) names.push_back(p.get_name());
    return nasaFromCoefficients(coefficientMatrices(m, parameters, completeOrder(options.order, names)), names, options,
                                diagnostics);
}

Lfr nasaFromCoefficients(CoefficientMatrices S, const std::vector<std::string>& parameterNames,
                         const NasaOptions& options, NasaDiagnostics& diagnostics) {
    const std::size_t k = S.parameter.size();
    const MatrixXd S0 =
        S.terms.count(std::vector<int>(k, 0)) ? S.terms.at(std::vector<int>(k, 0)) : MatrixXd::Zero(S.rows, S.cols);
    if (k == 0) return constantLfr(S0);
    S.terms.erase(std::vector<int>(k, 0));

    // Conditioning: each variable scaled by its magnitude over the box, the coefficients balanced by
    // powers of two on rows and columns; both undone on the LFR.
    Eigen::VectorXd variableScale = Eigen::VectorXd::Ones(static_cast<Index>(k));
    for (std::size_t v = 0; v < k; ++v)
        if (!options.magnitudes.empty()) {
            const double magnitude = options.magnitudes.at(S.parameter[v]);
            variableScale(v) = S.reciprocal[v] ? 1 / magnitude : magnitude;
        }
    for (auto& [alpha, c] : S.terms)
        for (std::size_t v = 0; v < k; ++v) c *= std::pow(variableScale(v), alpha[v]);
    std::vector<const MatrixXd*> terms;
    for (const auto& t : S.terms) terms.push_back(&t.second);
    const Eigen::VectorXd rowScale = balancingScale(terms, S.rows, true);
    for (auto& t : S.terms) t.second = rowScale.asDiagonal() * t.second;
    const Eigen::VectorXd colScale = balancingScale(terms, S.cols, false);
    double scale = 0;
    for (auto& t : S.terms) {
        t.second = t.second * colScale.asDiagonal();
        scale = std::max(scale, t.second.norm());
    }
    Words words(S.degree);
    Index stacked = 0;
    for (std::size_t v = 0; v < k; ++v) stacked += words.wordCount(v) * S.rows;
    if (stacked > kMaxStackedRows)
        throw InputError("the numerical method would stack " + std::to_string(stacked) +
                         " rows of cross terms (every combination of powers up to the degrees): too many; use a "
                         "symbolic method");

    NasaDiagnostics local;
    Problem problem{S, words, options.svdTolerance, 1e3 * options.svdTolerance * std::max(scale, 1e-300), local, {}};
    for (std::size_t v = 0; v < k; ++v)
        problem.names.push_back((S.reciprocal[v] ? "1/" : "") + parameterNames[S.parameter[v]]);
    Blocks b{S.rows, S.cols, std::vector<MatrixXd>(k), std::vector<MatrixXd>(k),
             std::vector<std::vector<std::optional<MatrixXd>>>(k, std::vector<std::optional<MatrixXd>>(k))};
    for (std::size_t v = 0; v < k; ++v) diagonalBlock(b, problem, v);
    for (std::size_t n = 0; n + 1 < k; ++n)
        for (std::size_t j = n + 1; j < k; ++j) offDiagonalBlock(b, problem, n, j);
    maxtest(b, problem, std::max(scale, 1e-300));
    diagnostics.merge(local);

    // Assembly (2.1.3): A = P, B = R, C = L, D = S_0 (S_0 + L (I - Delta P)^-1 Delta R is
    // D + C Delta (I - A Delta)^-1 B), scalings undone: P and R rows of block v over its scale.
    std::vector<Index> offset(k + 1, 0);
    for (std::size_t v = 0; v < k; ++v) offset[v + 1] = offset[v] + b.size(v);
    const Index n = offset[k];
    MatrixXd M = MatrixXd::Zero(n + S.rows, n + S.cols);
    std::vector<Block> blocks;
    const int reciprocalBase = static_cast<int>(parameterNames.size());
    for (std::size_t v = 0; v < k; ++v) {
        const Index r = b.size(v);
        for (std::size_t w = v; w < k; ++w)
            if (b.P[v][w]) M.block(offset[v], offset[w], r, b.size(w)) = *b.P[v][w] / variableScale(v);
        M.block(offset[v], n, r, S.cols) = b.R[v] * colScale.cwiseInverse().asDiagonal() / variableScale(v);
        M.block(n, offset[v], S.rows, r) = rowScale.cwiseInverse().asDiagonal() * b.L[v];
        blocks.push_back({S.reciprocal[v] ? reciprocalBase + S.parameter[v] : S.parameter[v], r});
    }
    M.bottomRightCorner(S.rows, S.cols) = S0;
    // (A search scores a parameter order by its LFR: one that is not finite must fail, not win.)
    if (!M.allFinite())
        throw NumericalError("the numerical method's LFR is not finite (an SVD or least-squares step of " +
                             std::string("its realization failed)"));
    Lfr lfr(std::move(M), blocks, S.rows, S.cols);
    // delta^-1, a variable of its own, substituted by the LFR of 1/delta (its constant block is
    // removed by normalization).
    for (std::size_t v = 0; v < k; ++v)
        if (S.reciprocal[v])
            lfr = substitute(lfr, reciprocalBase + S.parameter[v], inverse(elementary(S.parameter[v])));
    return mergeBlocks(lfr);
}

NumericalRealization nasaRealization(const matrix& m, const std::vector<symbol>& parameters,
                                     const NasaOptions& options) {
    NasaDiagnostics diagnostics;
    const reduce::Form form = reduce::laurentFractions(m, parameters);
    Lfr lfr = realizeForm(
        form, [&](const matrix& laurent) { return nasaLaurent(laurent, parameters, options, diagnostics); });
    return {mergeBlocks(lfr), diagnostics.summary()};
}

namespace {

// The rank-th permutation of `permuted`, followed by `fixed`.
reduce::Ordering orderOf(const reduce::Ordering& permuted, const reduce::Ordering& fixed, long rank) {
    reduce::Ordering out = reduce::nthPermutationLeadingFirst(permuted, rank);
    out.insert(out.end(), fixed.begin(), fixed.end());
    return out;
}

NasaOptions nasaOptions(const reduce::PassOptions& options, const reduce::Ordering& ordering) {
    NasaOptions out;
    for (const auto& s : ordering)
        out.order.push_back(static_cast<int>(std::find(options.parameters.begin(), options.parameters.end(), s) -
                                             options.parameters.begin()));
    out.magnitudes = options.magnitudes;
    out.svdTolerance = options.svdTolerance;
    return out;
}

}  // namespace

NumericalRealization nasa(const matrix& m, const reduce::PassOptions& options) {
    return nasaRealization(m, options.parameters, nasaOptions(options, options.ordering));
}

reduce::SearchSpace nasaSearch(const matrix& m, const reduce::PassOptions& options) {
    // The symbolic part once, here: the fraction form and each leaf's coefficients in model order; a
    // candidate only reorders the variables (the forked workers inherit all of it).
    struct Leaves {
        reduce::Form form;
        std::vector<CoefficientMatrices> coefficients;
        std::vector<std::string> names;
    };
    auto data = std::make_shared<Leaves>();
    const std::size_t count = options.parameters.size();
    for (const auto& p : options.parameters) data->names.push_back(p.get_name());
    std::vector<int> modelOrder(count);
    std::iota(modelOrder.begin(), modelOrder.end(), 0);
    data->form = reduce::laurentFractions(m, options.parameters);
    realizeForm(data->form, [&](const matrix& leaf) {
        data->coefficients.push_back(coefficientMatrices(leaf, options.parameters, modelOrder));
        return constantLfr(MatrixXd::Zero(leaf.rows(), leaf.cols()));
    });
    // Only parameters that share a monomial with another one are permuted: the blocks of P of an
    // isolated parameter solve equations with zero right-hand sides (their solutions are zero and
    // need no augmentation), so its place in the order changes nothing but the order of Delta.
    std::vector<bool> occurs(count, false), coupled(count, false);
    for (const auto& S : data->coefficients)
        for (const auto& [alpha, c] : S.terms) {
            std::vector<int> present;
            for (std::size_t v = 0; v < alpha.size(); ++v)
                if (alpha[v] != 0) present.push_back(S.parameter[v]);
            for (int p : present) {
                occurs[p] = true;
                if (present.size() > 1) coupled[p] = true;
            }
        }
    reduce::Ordering permuted, fixed;
    for (std::size_t p = 0; p < count; ++p)
        if (coupled[p] && permuted.size() < reduce::kMaxPermutedParameters) permuted.push_back(options.parameters[p]);
    for (std::size_t p = 0; p < count; ++p)
        if (occurs[p] && std::find(permuted.begin(), permuted.end(), options.parameters[p]) == permuted.end())
            fixed.push_back(options.parameters[p]);
    reduce::SearchSpace space;
    space.candidates = reduce::factorial(permuted.size());
    space.what = "parameter orders";
    space.scoresAreOrders = false;  // the order after the 1-D reduction, then before it
    space.groupOf = [](long) { return std::size_t{0}; };
    space.score = [data, options, permuted, fixed](long candidate) {
        NasaOptions chosen = nasaOptions(options, orderOf(permuted, fixed, candidate));
        chosen.order = completeOrder(chosen.order, data->names);
        NasaDiagnostics diagnostics;
        std::size_t leaf = 0;
        const Lfr lfr = mergeBlocks(realizeForm(data->form, [&](const matrix&) {
            return nasaFromCoefficients(reorder(data->coefficients[leaf++], chosen.order), data->names, chosen,
                                        diagnostics);
        }));
        const auto scale = [&options](int p) { return options.magnitudes.empty() ? 1.0 : options.magnitudes.at(p); };
        const Lfr reduced = minimizeOneSweep(lfr, cas::kRankTolerance, scale);
        return reduced.order() * (kLargestMaxOrder + 1) + lfr.order();
    };
    space.assemble = [permuted, fixed](const reduce::Winners& winners) {
        if (winners.best[0] < 0) throw NumericalError("no parameter order gave an LFR: " + winners.failureReason());
        reduce::Rewritten out;
        out.choices.parameterOrder = orderOf(permuted, fixed, winners.best[0]);
        return out;
    };
    return space;
}

}  // namespace lfrc::realize
