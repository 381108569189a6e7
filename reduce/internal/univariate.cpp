#include "lfrc/reduce/internal/univariate.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {
void trim(UnivariatePolynomial& p) {
    while (!p.coefficients.empty() && p.coefficients.back().is_zero()) p.coefficients.pop_back();
}
}  // namespace

UnivariatePolynomial univariate(const ex& p, const symbol& x) {
    ex e = p.expand();
    UnivariatePolynomial out;
    const int d = e.degree(x);
    for (int k = 0; k <= d; ++k) out.coefficients.push_back(e.coeff(x, k).normal());
    trim(out);
    return out;
}

ex expression(const UnivariatePolynomial& p, const symbol& x) {
    ex sum = 0;
    for (int k = 0; k <= p.degree(); ++k) sum += p.coefficients[k] * pow(x, k);
    return sum;
}

void divide(const UnivariatePolynomial& a, const UnivariatePolynomial& b, UnivariatePolynomial& q,
            UnivariatePolynomial& r) {
    r = a;
    q.coefficients.assign(std::max(0, a.degree() - b.degree() + 1), 0);
    const ex lead = b.coefficients.back();
    while (!r.isZero() && r.degree() >= b.degree()) {
        const int shift = r.degree() - b.degree();
        const ex t = (r.coefficients.back() / lead).normal();
        q.coefficients[shift] = t;
        for (int k = 0; k <= b.degree(); ++k)
            r.coefficients[k + shift] = (r.coefficients[k + shift] - t * b.coefficients[k]).normal();
        r.coefficients.back() = 0;  // exactly cancelled
        trim(r);
    }
    trim(q);
}

ex hornerInOne(const std::vector<ex>& coefficients, int lowest, const symbol& x,
               const std::function<ex(const ex&)>& inner) {
    auto c = [&](int k) -> ex {
        const int i = k - lowest;
        return i >= 0 && i < static_cast<int>(coefficients.size()) ? inner(coefficients[i]) : ex(0);
    };
    const int highest = lowest + static_cast<int>(coefficients.size()) - 1;
    ex result = c(0);
    if (highest >= 1) {
        ex acc = c(highest);
        for (int k = highest - 1; k >= 1; --k) acc = c(k) + x * acc;
        result += x * acc;
    }
    if (lowest <= -1) {
        ex acc = c(lowest);
        for (int k = lowest + 1; k <= -1; ++k) acc = c(k) + acc / x;
        result += acc / x;
    }
    return result;
}

}  // namespace lfrc::reduce
