// Every LFR operation checked against direct evaluation of its operands.
#include <catch2/catch.hpp>
#include <random>

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/lfr/lfr.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {

// Parameter values of modest size, so the random LFRs stay well-posed.
double valueOf(int p) { return 0.3 + 0.17 * p; }

MatrixXd at(const Lfr& a) { return evaluate(a, valueOf); }

void same(const MatrixXd& x, const MatrixXd& y) {
    REQUIRE(x.rows() == y.rows());
    REQUIRE(x.cols() == y.cols());
    CHECK((x - y).norm() <= 1e-10 * std::max(1.0, y.norm()));
}

Lfr random(std::vector<Block> blocks, Index rows, Index cols, unsigned seed) {
    return randomLfr(blocks, rows, cols, seed);
}

}  // namespace

TEST_CASE("elementary LFRs and constants", "[realize][lfr]") {
    same(at(elementary(2)), MatrixXd::Constant(1, 1, valueOf(2)));
    same(at(scalarIdentity(BlockLabel::real(1), 3)), valueOf(1) * MatrixXd::Identity(3, 3));
    MatrixXd K(2, 3);
    K << 1, 2, 3, 4, 5, 6;
    same(at(constantLfr(K)), K);
    CHECK(elementary(0).order() == 1);
}

TEST_CASE("sum, difference, negation, scaling", "[realize][lfr]") {
    Lfr a = random({{0, 2}, {1, 1}}, 2, 3, 1), b = random({{1, 2}, {2, 1}}, 2, 3, 2), c = random({{0, 1}}, 2, 3, 3);
    same(at(sum({a, b, c})), at(a) + at(b) + at(c));
    same(at(add(a, b)), at(a) + at(b));
    same(at(subtract(a, b)), at(a) - at(b));
    same(at(negate(a)), -at(a));
    same(at(scale(2.5, a)), 2.5 * at(a));
    CHECK(sum({a, b, c}).order() == a.order() + b.order() + c.order());
}

TEST_CASE("products of non-square and matrix-valued LFRs", "[realize][lfr]") {
    Lfr a = random({{0, 2}, {2, 1}}, 2, 3, 4), b = random({{1, 3}}, 3, 4, 5);
    same(at(multiply(a, b)), at(a) * at(b));
    MatrixXd K = MatrixXd::Random(5, 2), R = MatrixXd::Random(4, 1);
    same(at(leftMultiply(K, a)), K * at(a));
    same(at(rightMultiply(b, R)), at(b) * R);
    Lfr s = random({{0, 1}, {1, 1}}, 2, 2, 6);
    same(at(power(s, 3)), at(s) * at(s) * at(s));
    CHECK_THROWS_AS(multiply(b, a), Error);
}

TEST_CASE("inverse and fractions need no numeric inversion", "[realize][lfr]") {
    Lfr a = random({{0, 2}, {1, 2}}, 3, 3, 7);
    Lfr inv = inverse(a);
    same(at(inv), at(a).inverse());
    CHECK(inv.constantSize() == 3);
    CHECK(inv.order() == a.order());
    // Inverse of 1/delta: delta itself, through two constant blocks.
    same(at(inverse(inverse(elementary(0)))), MatrixXd::Constant(1, 1, valueOf(0)));

    Lfr N = random({{0, 1}, {2, 2}}, 2, 3, 8), D = random({{1, 2}}, 2, 2, 9);
    Lfr lf = leftFraction(columns({N, D}), 2);
    same(at(lf), at(D).inverse() * at(N));
    Lfr Nr = random({{0, 1}}, 3, 2, 10), Dr = random({{2, 1}, {1, 1}}, 2, 2, 11);
    Lfr rf = rightFraction(rows({Nr, Dr}), 2);
    same(at(rf), at(Nr) * at(Dr).inverse());
}

TEST_CASE("concatenation, block diagonal, transpose", "[realize][lfr]") {
    Lfr a = random({{0, 1}}, 2, 1, 12), b = random({{1, 2}}, 2, 3, 13), c = random({{2, 1}}, 1, 1, 14);
    MatrixXd ab(2, 4);
    ab << at(a), at(b);
    same(at(columns({a, b})), ab);
    Lfr d = random({{0, 1}}, 3, 1, 15);
    MatrixXd ad(5, 1);
    ad << at(a), at(d);
    same(at(rows({a, d})), ad);
    MatrixXd diag = MatrixXd::Zero(3, 2);
    diag.topLeftCorner(2, 1) = at(a);
    diag.bottomRightCorner(1, 1) = at(c);
    same(at(blockDiagonal({a, c})), diag);
    same(at(transpose(b)), at(b).transpose());
}

TEST_CASE("merging blocks orders Delta by parameter and keeps the matrix", "[realize][lfr]") {
    Lfr a = random({{2, 1}, {0, 2}, Block::constant(1), {2, 2}, {1, 1}, {0, 1}}, 2, 2, 16);
    Lfr merged = mergeBlocks(a);
    same(at(merged), at(a));
    REQUIRE(merged.blocks().size() == 4);
    CHECK(merged.blocks()[0] == Block::constant(1));
    CHECK(merged.blocks()[1] == Block{0, 3});
    CHECK(merged.blocks()[2] == Block{1, 1});
    CHECK(merged.blocks()[3] == Block{2, 3});
    CHECK(merged.order() == 7);
}

TEST_CASE("closing blocks at values and nested substitution", "[realize][lfr]") {
    Lfr a = random({{0, 2}, {1, 2}, {2, 1}}, 2, 2, 17);
    Lfr partial = closeBlocks(a, [](const BlockLabel& label) -> std::optional<double> {
        if (label.isOf(1)) return valueOf(1);
        return std::nullopt;
    });
    CHECK(partial.parameterSize(1) == 0);
    same(at(partial), at(a));

    // delta_1 := 2 + delta_0 * delta_2 substituted into a.
    Lfr by = add(constantLfr(MatrixXd::Constant(1, 1, 2.0)), multiply(elementary(0), elementary(2)));
    Lfr sub = substitute(a, 1, by);
    CHECK(sub.parameterSize(1) == 0);
    CHECK(sub.parameterSize(0) == 2 + 2);
    const double v1 = 2 + valueOf(0) * valueOf(2);
    MatrixXd expected = evaluate(a, [&](int p) { return p == 1 ? v1 : valueOf(p); });
    same(at(sub), expected);
}

TEST_CASE("a singular point is an error, not a wrong number", "[realize][lfr]") {
    // 1/(delta_0 - 0.3) at delta_0 = 0.3.
    Lfr pole = inverse(add(elementary(0), constantLfr(MatrixXd::Constant(1, 1, -valueOf(0)))));
    CHECK_THROWS_AS(at(pole), Error);
}
