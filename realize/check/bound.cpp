#include "realize/check/bound.hpp"

#include <random>

#include "cas/error.hpp"

namespace lfrc::realize {
using namespace GiNaC;

namespace {

// A random rational in [min, max] with a small denominator (exact arithmetic stays cheap).
numeric randomRational(const cas::Parameter& p, std::mt19937_64& gen) {
    std::uniform_int_distribution<int> k(1, 96);
    return p.min + (p.max - p.min) * numeric(k(gen), 97);
}

// Taylor coefficients c_1..c_count of n(x0 + e)/d(x0 + e) in e (d(x0) != 0), exactly.
std::vector<numeric> taylor(const ex& num, const ex& den, const symbol& x, const numeric& x0, int count) {
    symbol e("e");
    ex n = num.subs(x == x0 + e).expand(), d = den.subs(x == x0 + e).expand();
    const int dn = n.degree(e), dd = d.degree(e);
    std::vector<numeric> a(count + 1, 0), b(dd + 1, 0), c(count + 1, 0);
    for (int k = 0; k <= std::min(dn, count); ++k) a[k] = ex_to<numeric>(n.coeff(e, k));
    for (int k = 0; k <= dd; ++k) b[k] = ex_to<numeric>(d.coeff(e, k));
    for (int k = 0; k <= count; ++k) {  // c = a / b as power series
        numeric s = a[k];
        for (int j = 1; j <= std::min(k, dd); ++j) s -= b[j] * c[k - j];
        c[k] = s / b[0];
    }
    return std::vector<numeric>(c.begin() + 1, c.end());
}

}  // namespace

OrderBound orderBound(const cas::Model& model, std::uint64_t seed) {
    if (!model.hasMatrix()) throw InputError("the lower bound needs a matrix model");
    const auto& parameters = model.parameters();
    const matrix& G = model.matrix();
    std::mt19937_64 gen(seed);
    OrderBound bound;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const symbol& x = parameters[i].symbol;
        // Fix the others; retry a few points if one hits a pole.
        std::vector<std::pair<ex, ex>> entries;
        long degreeSum = 0, degreeMax = 0;
        for (int attempt = 0;; ++attempt) {
            exmap fixed;
            for (std::size_t j = 0; j < parameters.size(); ++j)
                if (j != i) fixed[parameters[j].symbol] = randomRational(parameters[j], gen);
            try {
                entries.clear();
                degreeSum = degreeMax = 0;
                for (unsigned r = 0; r < G.rows(); ++r)
                    for (unsigned c = 0; c < G.cols(); ++c) {
                        ex nd = G(r, c).subs(fixed).normal().numer_denom();
                        entries.emplace_back(nd.op(0).expand(), nd.op(1).expand());
                        long d = std::max(nd.op(0).degree(x), nd.op(1).degree(x));
                        degreeSum += d;
                        degreeMax = std::max(degreeMax, d);
                    }
                break;
            } catch (const std::domain_error&) {
                if (attempt > 20)
                    throw NumericalError("lower bound: no regular point found for parameter " + parameters[i].name);
            }
        }
        bound.simpleBlocks.push_back(degreeMax);
        bound.simpleBound += degreeMax;
        // A regular expansion point for every entry.
        numeric x0;
        for (int attempt = 0;; ++attempt) {
            x0 = randomRational(parameters[i], gen);
            bool regular = true;
            for (const auto& [n, d] : entries) regular &= !d.subs(x == x0).is_zero();
            if (regular) break;
            if (attempt > 50) throw NumericalError("lower bound: no regular expansion point for " + parameters[i].name);
        }
        // The McMillan degree is at most the sum of the entries' degrees: a Hankel matrix of that many
        // block rows and columns has the full rank.
        const int N = static_cast<int>(std::max(1L, degreeSum));
        std::vector<std::vector<numeric>> coefficients;
        for (const auto& [n, d] : entries) coefficients.push_back(taylor(n, d, x, x0, 2 * N));
        const unsigned p = G.rows(), m = G.cols();
        matrix H(N * p, N * m);
        for (int bi = 0; bi < N; ++bi)
            for (int bj = 0; bj < N; ++bj)
                for (unsigned r = 0; r < p; ++r)
                    for (unsigned c = 0; c < m; ++c) H(bi * p + r, bj * m + c) = coefficients[r * m + c][bi + bj];
        const long rank = degreeSum == 0 ? 0 : static_cast<long>(H.rank());
        bound.blocks.push_back(rank);
        bound.lowerBound += rank;
    }
    return bound;
}

}  // namespace lfrc::realize
