// Order reduction: known minimal orders, the represented matrix unchanged, n-D seeing what 1-D
// cannot, and the non-commuting Example 3.2 left alone.
#include <catch2/catch.hpp>

#include "lfrc/realize/lfr/minimize.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {
double valueOf(int p) { return 0.35 - 0.2 * p; }
void sameMatrix(const Lfr& a, const Lfr& b) {
    for (double shift : {0.0, 0.13, -0.21}) {
        auto at = [&](const Lfr& x) { return evaluate(x, [&](int p) { return valueOf(p) + shift * (p + 1); }); };
        CHECK((at(a) - at(b)).norm() <= 1e-9 * std::max(1.0, at(a).norm()));
    }
}
}  // namespace

TEST_CASE("Example 3.1: d1 + d1 built with the object API reduces to order 1", "[realize][minimize]") {
    Lfr twice = mergeBlocks(add(elementary(0), elementary(0)));
    REQUIRE(twice.order() == 2);
    for (const Lfr& r : {minimizeNd(twice), minimize1d(twice)}) {
        CHECK(r.order() == 1);
        sameMatrix(twice, r);
    }
}

TEST_CASE("a shared rational function of two parameters: 1-D leaves it, n-D reduces it", "[realize][minimize]") {
    // [g; g], g = 1/(d0 + d1), realized entry by entry: order 4; minimal [1; 1] g, order 2.
    Lfr g = inverse(add(elementary(0), elementary(1)));
    Lfr column = mergeBlocks(rows({g, g}));
    REQUIRE(column.order() == 4);
    Lfr oneD = minimize1d(column);
    CHECK(oneD.order() == 4);
    Lfr nD = minimizeNd(column);
    CHECK(nD.order() == 2);
    CHECK(nD.parameterSize(0) == 1);
    CHECK(nD.parameterSize(1) == 1);
    sameMatrix(column, nD);
    sameMatrix(column, oneD);
}

TEST_CASE("Example 3.2: d1 d2 - d2 d1 cannot be reduced by structured transformations", "[realize][minimize]") {
    Lfr d1d2 = multiply(elementary(0), elementary(1)), d2d1 = multiply(elementary(1), elementary(0));
    Lfr difference = mergeBlocks(subtract(d1d2, d2d1));
    REQUIRE(difference.order() == 4);
    CHECK(minimizeNd(difference).order() == 4);
}

TEST_CASE("an LFR with a known non-minimal part reduces to its minimal core", "[realize][minimize]") {
    // A random (generically minimal) core of order {2, 3} hidden behind a block-diagonal similarity
    // and extended by uncontrollable and unobservable coordinates.
    Lfr core = randomLfr({{0, 2}, {1, 3}}, 2, 2, 5);
    REQUIRE(minimizeNd(core).order() == 5);
    Lfr redundant = mergeBlocks(columns({core, core}));  // [G, G] = G [I, I]
    REQUIRE(redundant.order() == 10);
    Lfr extended = mergeBlocks(
        add(core, multiply(multiply(constantLfr(MatrixXd::Zero(2, 1)), randomLfr({{0, 1}, {1, 1}}, 1, 1, 6)),
                           constantLfr(MatrixXd::Zero(1, 2)))));
    REQUIRE(extended.order() == 7);
    Lfr reduced = minimizeNd(extended);
    CHECK(reduced.order() == 5);
    CHECK(reduced.parameterSize(0) == 2);
    CHECK(reduced.parameterSize(1) == 3);
    sameMatrix(extended, reduced);
    Lfr halved = minimizeNd(redundant);
    CHECK(halved.order() == 5);
    sameMatrix(redundant, halved);
}

TEST_CASE("balancing keeps the represented matrix", "[realize][minimize]") {
    Lfr a = randomLfr({{0, 3}, Block::constant(1), {1, 2}}, 2, 3, 7);
    MatrixXd M = a.M();
    M.row(0) *= 1e6;
    M.col(0) /= 1e6;
    Lfr skewed(M, a.blocks(), 2, 3);
    Lfr balanced = balance(skewed);
    sameMatrix(skewed, balanced);
    CHECK(balanced.M().cwiseAbs().maxCoeff() < skewed.M().cwiseAbs().maxCoeff());
}

TEST_CASE("approximation truncates by balanced values and changes the matrix little", "[realize][minimize]") {
    // d0 + 1e-7 * d0^2 * d1: the second term is nearly invisible on [-1, 1].
    Lfr small = scale(1e-7, multiply(power(elementary(0), 2), elementary(1)));
    Lfr g = mergeBlocks(add(elementary(0), small));
    REQUIRE(minimizeNd(g).order() >= 3);
    Lfr approx = approximate(g, 1e-4);
    CHECK(approx.order() == 1);
    for (double t : {-1.0, 0.3, 1.0}) {
        auto at = [&](const Lfr& x) { return evaluate(x, [&](int p) { return p == 0 ? t : -t; })(0, 0); };
        CHECK(std::abs(at(approx) - at(g)) < 1e-6);
    }
    CHECK(approximate(g, 1e-12).order() == minimizeNd(g).order());
}
