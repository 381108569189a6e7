#include "lfrc/cas/rational.hpp"

#include <cln/float.h>
#include <cln/integer.h>
#include <cln/rational_io.h>
#include <cln/real.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"

namespace lfrc::cas {

Rational rationalOf(const GiNaC::numeric& x) {
    if (!x.is_rational()) throw InputError("not a rational number: " + toText(x));
    return cln::the<cln::cl_RA>(x.to_cl_N());
}

GiNaC::numeric numericOf(const Rational& x) { return GiNaC::numeric(cln::cl_N(x)); }

Rational rationalOf(double x) {
    if (!std::isfinite(x)) throw InputError("not a finite number");
    return cln::rational(cln::cl_DF(x));
}

double toDouble(const Rational& x) { return cln::double_approx(x); }

Eigen::MatrixXd toDouble(const RationalMatrix& X) {
    return X.unaryExpr([](const Rational& x) { return toDouble(x); });
}

std::string text(const Rational& x) {
    std::ostringstream out;
    cln::fprint(out, x);
    return out.str();
}

long bits(const Rational& x) {
    return static_cast<long>(
        std::max(cln::integer_length(cln::abs(cln::numerator(x))), cln::integer_length(cln::denominator(x))));
}

long largestBits(const RationalMatrix& X) {
    long most = 0;
    for (Eigen::Index k = 0; k < X.size(); ++k) most = std::max(most, bits(X.data()[k]));
    return most;
}

namespace {
// The rows of X at the pivots of its LU with full pivoting: r independent rows.
std::vector<Eigen::Index> pivotRows(const Eigen::FullPivLU<RationalMatrix>& lu) {
    const Eigen::PermutationMatrix<Eigen::Dynamic> rowsFirst = lu.permutationP().inverse();
    return {rowsFirst.indices().data(), rowsFirst.indices().data() + lu.rank()};
}
}  // namespace

namespace {
// X's pivot columns (independent, spanning its column space) and the pivot rows of its LU with
// full pivoting (where those columns are independent).
struct Pivots {
    RationalMatrix columns;
    std::vector<Eigen::Index> rows;
};
Pivots pivots(const RationalMatrix& X) {
    if (X.size() == 0) return {RationalMatrix(X.rows(), 0), {}};
    const Eigen::FullPivLU<RationalMatrix> lu(X);
    Pivots out{RationalMatrix(X.rows(), lu.rank()), pivotRows(lu)};
    for (Eigen::Index k = 0; k < lu.rank(); ++k) out.columns.col(k) = X.col(lu.permutationQ().indices()(k));
    return out;
}
}  // namespace

RationalMatrix columnBasis(const RationalMatrix& X) {
    const Pivots p = pivots(X);
    if (p.columns.cols() == 0) return p.columns;
    // Scaled so that its pivot rows are the identity: the entries stay small, and a left inverse
    // is a selection of rows.
    return RationalMatrix(p.columns(p.rows, Eigen::all))
        .transpose()
        .partialPivLu()
        .solve(RationalMatrix(p.columns.transpose()))
        .transpose();
}

RationalMatrix leftInverse(const RationalMatrix& T) {
    if (T.cols() == 0) return RationalMatrix(0, T.rows());
    const Eigen::FullPivLU<RationalMatrix> lu(T);
    LFRC_ASSERT(lu.rank() == T.cols(), "a left inverse of independent columns");
    const std::vector<Eigen::Index> rows = pivotRows(lu);
    // L = T_R^-1 E_R: T_R the independent rows (the identity for a columnBasis).
    RationalMatrix selection = RationalMatrix::Zero(T.cols(), T.rows());
    for (Eigen::Index k = 0; k < T.cols(); ++k) selection(k, rows[static_cast<std::size_t>(k)]) = 1;
    const RationalMatrix square = T(rows, Eigen::all);
    if (square == RationalMatrix::Identity(T.cols(), T.cols())) return selection;
    return square.partialPivLu().solve(selection);
}

ExactRankFactorization exactRankFactorization(const RationalMatrix& X) {
    Pivots p = pivots(X);
    if (p.columns.cols() == 0) return {std::move(p.columns), RationalMatrix(0, X.cols())};
    // L R = X with L the pivot columns has the exact solution R = the coefficients of each column
    // in that basis: the square system of L's independent rows (the pivot rows).
    const RationalMatrix square = p.columns(p.rows, Eigen::all), rhs = X(p.rows, Eigen::all);
    RationalMatrix right = square.partialPivLu().solve(rhs);
    LFRC_ASSERT(p.columns * right == X, "an exact rank factorization");
    return {std::move(p.columns), std::move(right)};
}

}  // namespace lfrc::cas
