#include "lfrc/realize/lfr/jacobian.hpp"

#include <cmath>

#include "lfrc/cas/error.hpp"

namespace lfrc::realize {
using GiNaC::ex;

Lfr derivative(const Lfr& a, int param) {
    const std::vector<BlockLabel> labels = coordinateLabels(a.blocks());
    std::vector<Index> coordinates;
    for (std::size_t k = 0; k < labels.size(); ++k)
        if (labels[k].isOf(param)) coordinates.push_back(static_cast<Index>(k));
    const Index n = a.n(), r = static_cast<Index>(coordinates.size());
    if (r == 0) return constantLfr(MatrixXd::Zero(a.rows(), a.cols()));
    MatrixXd S = MatrixXd::Zero(n, r);  // the selection of p's coordinates
    for (Index k = 0; k < r; ++k) S(coordinates[k], k) = 1;
    // C (I - Delta A)^-1 S = Fu([A  A S; C  C S], Delta) and S' (I - A Delta)^-1 B = Fu([A  B; S' A  S' B], Delta).
    MatrixXd left(n + a.rows(), n + r), right(n + r, n + a.cols());
    left << a.A(), a.A() * S, a.C(), a.C() * S;
    right << a.A(), a.B(), S.transpose() * a.A(), S.transpose() * a.B();
    return mergeBlocks(
        multiply(Lfr(std::move(left), a.blocks(), a.rows(), r), Lfr(std::move(right), a.blocks(), r, a.cols())));
}

GiNaC::numeric exactCoefficient(double x) {
    LFRC_ASSERT(std::isfinite(x), "an LFR's coefficients are finite");
    if (x == 0) return 0;
    // Continued fraction of |x| until a convergent p/q rounds to the double itself.
    const double target = std::abs(x);
    double rest = target;
    long double p0 = 1, q0 = 0, p1 = std::floor(rest), q1 = 1;
    for (int step = 0; step < 40 && double(p1 / q1) != target; ++step) {
        const double fraction = rest - std::floor(rest);
        if (fraction == 0) break;
        rest = 1 / fraction;
        const long double a = std::floor(rest), p2 = a * p1 + p0, q2 = a * q1 + q0;
        if (q2 > 1e15L || p2 > 1e15L) break;
        p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    }
    if (double(p1 / q1) == target) {
        const GiNaC::numeric value = GiNaC::numeric(static_cast<long>(p1)) / GiNaC::numeric(static_cast<long>(q1));
        return x < 0 ? -value : value;
    }
    int exponent = 0;
    const double mantissa = std::frexp(x, &exponent);  // x = mantissa 2^exponent exactly
    const auto integer = static_cast<long long>(std::ldexp(mantissa, 53));
    return GiNaC::numeric(std::to_string(integer).c_str()) * GiNaC::numeric(2).power(exponent - 53);
}

GiNaC::matrix deltaPartDerivative(const Lfr& nonlinear, const std::function<ex(int)>& blockValue,
                                  const GiNaC::matrix& v, const std::vector<GiNaC::symbol>& variables) {
    const Index n = nonlinear.n();
    LFRC_ASSERT(static_cast<Index>(v.rows()) == nonlinear.cols(), "v has one entry per column of the LFT");
    const std::vector<BlockLabel> labels = coordinateLabels(nonlinear.blocks());
    GiNaC::matrix deltaA(n, n), deltaBv(n, 1), unknowns(n, 1);
    for (Index i = 0; i < n; ++i) {
        LFRC_ASSERT(!labels[i].isIntegrator(), "a nonlinear LFT is static");
        const ex delta = labels[i].isConstant() ? ex(1) : blockValue(labels[i].param);
        ex bv = 0;
        for (Index j = 0; j < nonlinear.cols(); ++j) bv += exactCoefficient(nonlinear.B()(i, j)) * v(j, 0);
        deltaBv(i, 0) = delta * bv;
        for (Index j = 0; j < n; ++j)
            deltaA(i, j) = (i == j ? ex(1) : ex(0)) - delta * exactCoefficient(nonlinear.A()(i, j));
        unknowns(i, 0) = GiNaC::symbol("w" + std::to_string(i));
    }
    // (16): w = (I - Delta A)^-1 Delta B v; (19): its derivative in the variables.
    const GiNaC::matrix w = n == 0 ? GiNaC::matrix(0, 1) : deltaA.solve(unknowns, deltaBv);
    GiNaC::matrix L(n, variables.size());
    for (Index i = 0; i < n; ++i)
        for (std::size_t k = 0; k < variables.size(); ++k) L(i, k) = w(i, 0).diff(variables[k]).normal();
    return L;
}

Lfr linearizedLft(const Lfr& nonlinear, Index differentiated, const Lfr& L) {
    LFRC_ASSERT(L.rows() == nonlinear.n() && L.cols() == differentiated, "L is dw/dv");
    const Index nJ = L.n(), p = nonlinear.rows();
    const MatrixXd C = nonlinear.C();
    MatrixXd M(nJ + p, nJ + differentiated);
    M << L.A(), L.B(), C * L.C(), nonlinear.D().leftCols(differentiated) + C * L.D();
    return Lfr(std::move(M), L.blocks(), p, differentiated);
}

}  // namespace lfrc::realize
