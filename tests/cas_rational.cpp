// Exact rational matrices (cas/rational): conversions, and the exact rank decisions --exact rests on.
#include <catch2/catch.hpp>
#include <random>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/rational.hpp"

using namespace lfrc;
using cas::Rational;
using cas::RationalMatrix;

namespace {
RationalMatrix randomRational(Eigen::Index rows, Eigen::Index cols, std::mt19937& gen) {
    std::uniform_int_distribution<int> numerator(-3, 3), denominator(1, 4);
    RationalMatrix X(rows, cols);
    for (Eigen::Index k = 0; k < X.size(); ++k) X.data()[k] = Rational(numerator(gen)) / denominator(gen);
    return X;
}
}  // namespace

TEST_CASE("numbers convert exactly: a double is its dyadic value, a float numeric is refused", "[cas][exact]") {
    CHECK(cas::text(cas::rationalOf(0.5)) == "1/2");
    CHECK(cas::text(cas::rationalOf(0.1)) == "3602879701896397/36028797018963968");  // 0.1 as a double
    CHECK(cas::text(cas::rationalOf(GiNaC::numeric(61601, 1000000))) == "61601/1000000");
    CHECK(cas::toDouble(Rational(1) / 3) == 1.0 / 3);
    CHECK(cas::bits(Rational(5) / 3) == 3);
    CHECK(cas::bits(Rational(-1024)) == 11);
    CHECK_THROWS_AS(cas::rationalOf(GiNaC::numeric(0.1)), InputError);
    CHECK_THROWS_AS(cas::rationalOf(std::nan("")), InputError);
}

TEST_CASE("exact rank factorizations and bases: L R = X of the true rank, L T = I", "[cas][exact]") {
    std::mt19937 gen(3);
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Index rows = 1 + trial % 6, cols = 1 + (trial / 6) % 6, rank = trial % 4;
        // A product of random factors has rank min(rank, rows, cols) except on a set of measure zero
        // that small rationals can hit: the rank is checked against Eigen's own exact LU.
        const RationalMatrix X = randomRational(rows, rank, gen) * randomRational(rank, cols, gen);
        const Eigen::Index trueRank = X.size() == 0 ? 0 : Eigen::FullPivLU<RationalMatrix>(X).rank();
        INFO("trial " << trial);
        CHECK(trueRank <= std::min({rank, rows, cols}));
        const cas::ExactRankFactorization LR = cas::exactRankFactorization(X);
        CHECK(LR.left.cols() == trueRank);
        CHECK(LR.left * LR.right == X);
        const RationalMatrix T = cas::columnBasis(X);
        CHECK(T.cols() == trueRank);
        if (T.cols() > 0) CHECK(Eigen::FullPivLU<RationalMatrix>(T).rank() == trueRank);  // (no LU of an empty T)
        // T spans X's columns: X = T (L X).
        CHECK(T * (cas::leftInverse(T) * X) == X);
        CHECK(cas::leftInverse(T) * T == RationalMatrix::Identity(trueRank, trueRank));
    }
    // A rank the SVD would misjudge: 1 + 1e-20 differs from 1 exactly.
    RationalMatrix nearlySingular(2, 2);
    nearlySingular << 1, 1, 1, 1 + Rational(1) / cln::expt(Rational(10), 20);
    CHECK(cas::exactRankFactorization(nearlySingular).left.cols() == 2);
    CHECK(cas::exactRankFactorization(RationalMatrix::Zero(3, 2)).left.cols() == 0);
}
