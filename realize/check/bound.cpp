#include "lfrc/realize/check/bound.hpp"

#include <functional>
#include <random>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interrupt.hpp"
#include "lfrc/cas/linear_algebra.hpp"
#include "lfrc/cas/modular.hpp"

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

namespace {

// Step 1: the one-parameter matrix G_i(x): the others fixed at random rational points of the box
// (another point when one hits a pole), each entry as numerator and denominator, expanded.
// `fixedAt` gives the matrix with the others fixed (a descriptor system's transfer at a frequency).
struct OneParameter {
    std::vector<std::pair<ex, ex>> entries;  // row-major
    unsigned rows = 0, cols = 0;
    long degreeSum = 0, degreeMax = 0;
};
OneParameter fixOthers(const std::function<matrix(const exmap&)>& fixedAt,
                       const std::vector<cas::Parameter>& parameters, std::size_t i, std::mt19937_64& gen) {
    const symbol& x = parameters[i].symbol;
    for (int attempt = 0;; ++attempt) {
        exmap fixed;
        for (std::size_t j = 0; j < parameters.size(); ++j)
            if (j != i) fixed[parameters[j].symbol] = randomRational(parameters[j], gen);
        try {
            const matrix G = fixedAt(fixed);
            OneParameter out;
            out.rows = G.rows();
            out.cols = G.cols();
            for (unsigned r = 0; r < G.rows(); ++r)
                for (unsigned c = 0; c < G.cols(); ++c) {
                    const ex nd = G(r, c).normal().numer_denom();
                    out.entries.emplace_back(nd.op(0).expand(), nd.op(1).expand());
                    const long d = std::max(nd.op(0).degree(x), nd.op(1).degree(x));
                    out.degreeSum += d;
                    out.degreeMax = std::max(out.degreeMax, d);
                }
            return out;
        } catch (const std::domain_error&) {
            if (attempt > 20)
                throw NumericalError("lower bound: no regular point found for parameter " + parameters[i].name);
        }
    }
}

// Step 2: an upper bound of the McMillan degree: per row, the degree of the row's common denominator
// plus its excess of numerator degree (a row realizes in that many states), summed over the rows;
// the same by columns; the sum of the entries' degrees; the smallest of the three.
long mcMillanUpperBound(const OneParameter& g, unsigned rows, unsigned cols, const symbol& x) {
    auto lineBound = [&](unsigned lines, unsigned length, bool byRows) {
        long total = 0;
        for (unsigned a = 0; a < lines; ++a) {
            ex common = 1;
            long excess = 0;
            for (unsigned b = 0; b < length; ++b) {
                const auto& [n, d] = g.entries[byRows ? a * cols + b : b * cols + a];
                if (n.is_zero()) continue;
                common = lcm(common, d);
                excess = std::max<long>(excess, n.degree(x) - d.degree(x));
            }
            total += common.expand().degree(x) + excess;
        }
        return total;
    };
    return std::min({lineBound(rows, cols, true), lineBound(cols, rows, false), g.degreeSum});
}

// How many block rows the Hankel matrix needs: at least the McMillan degree. A polynomial matrix of
// degree d: exactly d (its Taylor coefficients c_1..c_d at any point hold everything); a rational
// one: the upper bound of step 2.
long hankelSize(const OneParameter& g, unsigned rows, unsigned cols, const symbol& x) {
    bool polynomial = true;
    for (const auto& [n, d] : g.entries) polynomial &= d.degree(x) == 0;
    if (polynomial) return std::max(1L, g.degreeMax);
    return std::max(1L, mcMillanUpperBound(g, rows, cols, x));
}

// Step 3: a rational expansion point where no denominator vanishes.
numeric expansionPoint(const OneParameter& g, const cas::Parameter& parameter, std::mt19937_64& gen) {
    for (int attempt = 0; attempt <= 50; ++attempt) {
        const numeric x0 = randomRational(parameter, gen);
        bool regular = true;
        for (const auto& [n, d] : g.entries) regular &= !d.subs(parameter.symbol == x0).is_zero();
        if (regular) return x0;
    }
    throw NumericalError("lower bound: no regular expansion point for " + parameter.name);
}

// Step 4, exact over Q: the rank of the block Hankel matrix of the Taylor coefficients c_1..c_2N.
long rationalHankelRank(const OneParameter& g, const symbol& x, const numeric& x0, unsigned p, unsigned m, int N) {
    std::vector<std::vector<numeric>> coefficients;
    for (const auto& [n, d] : g.entries) coefficients.push_back(taylor(n, d, x, x0, 2 * N));
    matrix H(N * p, N * m);
    cas::forEachBlockHankelEntry(
        N, N, p, m, [&](Eigen::Index row, Eigen::Index col, Eigen::Index k, Eigen::Index r, Eigen::Index c) {
            H(row, col) = coefficients[r * m + c][k];
        });
    return static_cast<long>(H.rank());
}

// The coefficients of q(x0 + e) in e, modulo the prime (q's coefficients and x0 reduced first);
// empty when the prime divides a denominator.
std::optional<std::vector<std::uint64_t>> shiftedModulo(const ex& q, const symbol& x, std::uint64_t x0,
                                                        const cas::PrimeField& f) {
    const int degree = q.degree(x);
    std::vector<std::uint64_t> c(degree + 1);
    for (int k = 0; k <= degree; ++k) {
        const auto v = f.of(ex_to<numeric>(q.coeff(x, k)));
        if (!v) return std::nullopt;
        c[k] = *v;
    }
    // Taylor shift by repeated synthetic division: after pass k, c[k] is the k-th coefficient.
    for (int k = 0; k < degree; ++k)
        for (int j = degree - 1; j >= k; --j) c[j] = f.add(c[j], f.mul(x0, c[j + 1]));
    return c;
}

// Step 4, modulo a prime: the same Hankel rank, its Taylor coefficients computed modulo the prime
// (power-series division of the shifted numerator by the shifted denominator). Empty when the
// prime divides a denominator or the constant term of a shifted denominator.
std::optional<long> modularHankelRank(const OneParameter& g, const symbol& x, const numeric& x0, unsigned p, unsigned m,
                                      int N, const cas::PrimeField& f) {
    const auto point = f.of(x0);
    if (!point) return std::nullopt;
    std::vector<std::vector<std::uint64_t>> coefficients;  // per entry: c_0 .. c_2N
    for (const auto& [n, d] : g.entries) {
        const auto a = shiftedModulo(n, x, *point, f), b = shiftedModulo(d, x, *point, f);
        if (!a || !b || (*b)[0] == 0) return std::nullopt;
        const std::uint64_t inverse = f.inverse((*b)[0]);
        std::vector<std::uint64_t> c(2 * N + 1, 0);
        for (int k = 0; k <= 2 * N; ++k) {
            std::uint64_t s = k < static_cast<int>(a->size()) ? (*a)[k] : 0;
            for (int j = 1; j <= std::min<int>(k, static_cast<int>(b->size()) - 1); ++j)
                s = f.sub(s, f.mul((*b)[j], c[k - j]));
            c[k] = f.mul(s, inverse);
        }
        coefficients.push_back(c);
    }
    const std::size_t rows = static_cast<std::size_t>(N) * p, cols = static_cast<std::size_t>(N) * m;
    std::vector<std::uint64_t> H(rows * cols);
    cas::forEachBlockHankelEntry(
        N, N, p, m, [&](Eigen::Index row, Eigen::Index col, Eigen::Index k, Eigen::Index r, Eigen::Index c) {
            H[row * cols + col] = coefficients[r * m + c][k + 1];
        });
    return cas::rankModulo(std::move(H), rows, cols, f);
}

// Primes tried for each Hankel rank: each gives a lower bound of the rank over Q; their maximum
// is the rank unless every one of them divides all maximal minors.
constexpr int kBoundPrimes = 2;

}  // namespace

namespace {

// A descriptor system at a fixed frequency: G(delta, s0) = C (s0 E - A)^-1 B + D. Its LFR is the
// system's with the integrator block 1/s closed at 1/s0, parameter blocks unchanged, so each of its
// one-parameter minimal orders bounds the system's block of that parameter too. The other
// parameters are fixed first (`fixed`), so the solve is in one parameter: the transfer in all of
// them at once grows exponentially with their number. The first regular s0 among 1/2 + k/7.
matrix transferAt(const cas::DescriptorSystem& system, const exmap& fixed) {
    const matrix E = ex_to<matrix>(system.E.subs(fixed)), A = ex_to<matrix>(system.A.subs(fixed));
    const matrix B = ex_to<matrix>(system.B.subs(fixed)), C = ex_to<matrix>(system.C.subs(fixed));
    const matrix D = ex_to<matrix>(system.D.subs(fixed));
    for (int k = 0; k <= 20; ++k) {
        const numeric s0 = numeric(1, 2) + numeric(k, 7);
        const matrix pencil = E.mul_scalar(s0).sub(A);
        try {
            // (s0 E - A) X = B solved, not inverted: B has few columns.
            matrix unknowns(B.rows(), B.cols());
            for (unsigned i = 0; i < B.rows(); ++i)
                for (unsigned j = 0; j < B.cols(); ++j) unknowns(i, j) = symbol();
            const matrix X = pencil.solve(unknowns, B);
            // A singular pencil leaves unknowns free in X (or throws, when inconsistent).
            bool regular = true;
            for (unsigned k = 0; k < unknowns.nops(); ++k) regular &= !X.has(unknowns.op(k));
            if (!regular) continue;
            const matrix G = C.mul(X).add(D);
            matrix out(G.rows(), G.cols());
            for (unsigned i = 0; i < G.rows(); ++i)
                for (unsigned j = 0; j < G.cols(); ++j) out(i, j) = G(i, j).normal();
            return out;
        } catch (const std::runtime_error&) {  // singular at this s0
        }
    }
    throw InputError("lower bound: s E - A is singular at every frequency tried");
}

}  // namespace

OrderBound orderBound(const cas::Model& model, std::uint64_t seed, BoundArithmetic arithmetic) {
    model.checkComplete();
    const auto& parameters = model.parameters();
    std::mt19937_64 gen(seed);
    std::function<matrix(const exmap&)> fixedAt;
    if (model.hasMatrix()) {
        fixedAt = [G = model.matrix()](const exmap& fixed) { return ex_to<matrix>(G.subs(fixed)); };
    } else {
        fixedAt = [&system = *model.system()](const exmap& fixed) { return transferAt(system, fixed); };
    }
    OrderBound bound;
    const cas::InterruptGuard interrupt;  // Ctrl-C: the parameters done so far still bound the order
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        if (interrupt.requested()) {
            bound.note = "interrupted after " + std::to_string(i) + " of " + std::to_string(parameters.size()) +
                         " parameters: the sum of those done is still a lower bound";
            break;
        }
        const OneParameter g = fixOthers(fixedAt, parameters, i, gen);
        const unsigned rows = g.rows, cols = g.cols;
        bound.simpleBlocks.push_back(g.degreeMax);
        bound.simpleBound += g.degreeMax;
        // Where the largest degree (a lower bound) meets the upper bound, that is the rank: no Hankel
        // matrix (x^1000 + 1: 14 s of modular ranks for the 1000 known at once).
        if (mcMillanUpperBound(g, rows, cols, parameters[i].symbol) <= g.degreeMax) {
            bound.blocks.push_back(g.degreeMax);
            bound.lowerBound += g.degreeMax;
            continue;
        }
        const numeric x0 = expansionPoint(g, parameters[i], gen);
        const int N = static_cast<int>(hankelSize(g, rows, cols, parameters[i].symbol));
        long rank = 0;
        if (g.degreeSum > 0 && arithmetic == BoundArithmetic::Rational) {
            rank = rationalHankelRank(g, parameters[i].symbol, x0, rows, cols, N);
        } else if (g.degreeSum > 0) {
            int used = 0;
            for (int k = 0; used < kBoundPrimes && k < 20; ++k) {
                const cas::PrimeField field(cas::largePrime(k));
                if (auto r = modularHankelRank(g, parameters[i].symbol, x0, rows, cols, N, field)) {
                    rank = std::max(rank, *r);
                    ++used;
                }
            }
            LFRC_ASSERT(used > 0, "no prime avoids the denominators of the Taylor coefficients");
        }
        bound.blocks.push_back(rank);
        bound.lowerBound += rank;
    }
    return bound;
}

}  // namespace lfrc::realize
