// Exact rational matrices: CLN's rationals as an Eigen scalar. Eigen's dense algebra works on them
// unchanged (products, blocks, PartialPivLU and FullPivLU, whose rank with epsilon 0 counts the
// nonzero pivots: an exact rank), so exact and double code share one implementation.
#pragma once
#include <cln/rational.h>
#include <cln/rational_io.h>  // operator<<, for Eigen's printing of rational matrices
#include <ginac/ginac.h>

#include <Eigen/Dense>
#include <string>

namespace lfrc::cas {
using Rational = cln::cl_RA;
}  // namespace lfrc::cas

namespace cln {
// What Eigen asks of a real scalar type, found by argument-dependent lookup.
inline const cl_RA& conj(const cl_RA& x) { return x; }
inline const cl_RA& real(const cl_RA& x) { return x; }
inline cl_RA imag(const cl_RA&) { return 0; }
inline cl_RA abs2(const cl_RA& x) { return x * x; }
}  // namespace cln

namespace Eigen {
template <>
struct NumTraits<cln::cl_RA> : GenericNumTraits<cln::cl_RA> {
    using Real = cln::cl_RA;
    using NonInteger = cln::cl_RA;
    using Nested = cln::cl_RA;
    using Literal = cln::cl_RA;
    enum {
        IsComplex = 0,
        IsInteger = 0,
        IsSigned = 1,
        RequireInitialization = 1,
        ReadCost = 1,
        AddCost = 8,
        MulCost = 8
    };
    // Exact: nothing is negligible, so a rank or a singularity decision is exact.
    static Real epsilon() { return 0; }
    static Real dummy_precision() { return 0; }
    static int digits10() { return 0; }
};
}  // namespace Eigen

namespace lfrc::cas {

using RationalMatrix = Eigen::Matrix<Rational, Eigen::Dynamic, Eigen::Dynamic>;

// A GiNaC number as a rational (InputError where it is not one: a float or a complex number).
Rational rationalOf(const GiNaC::numeric& x);
GiNaC::numeric numericOf(const Rational& x);
// A double's exact value (every finite double is a dyadic rational).
Rational rationalOf(double x);
double toDouble(const Rational& x);
Eigen::MatrixXd toDouble(const RationalMatrix& X);
// "61601/1000000", "-3", "0".
std::string text(const Rational& x);
// The larger of the bit lengths of the numerator and the denominator.
long bits(const Rational& x);
long largestBits(const RationalMatrix& X);

// A basis T of the column space of X: its columns at the pivots of its LU with full pivoting, scaled
// so that T's rows at the row pivots are the identity.
RationalMatrix columnBasis(const RationalMatrix& X);
// L with L T = I, for T of independent columns: a selection of rows where T is a columnBasis.
RationalMatrix leftInverse(const RationalMatrix& T);

// X = L R of rank r, exactly: L = the r columns of X at the pivots of its LU with full pivoting,
// R the r x cols solution of L R = X (rows of the reduced echelon form, reordered).
struct ExactRankFactorization {
    RationalMatrix left, right;
};
ExactRankFactorization exactRankFactorization(const RationalMatrix& X);

}  // namespace lfrc::cas
