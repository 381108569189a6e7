// The numerical matrix method of [Belcastro et al., §2.1]: the Theorem's claims on univariate
// matrix polynomials, augmentation for cross terms of three parameters, parameter orders, the
// figures of their Table 1, and the one-sweep 1-D reduction of §2.2.3.
#include <catch2/catch.hpp>
#include <random>

#include "tests/support.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/evaluate.hpp"
#include "lfrc/cas/linear_algebra.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/nasa.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {

// A random integer matrix (entries -3..3).
GiNaC::matrix randomIntegers(unsigned rows, unsigned cols, std::mt19937& gen) {
    std::uniform_int_distribution<int> entry(-3, 3);
    GiNaC::matrix m(rows, cols);
    for (unsigned i = 0; i < rows; ++i)
        for (unsigned j = 0; j < cols; ++j) m(i, j) = entry(gen);
    return m;
}

// The largest |LFR - matrix| at random points in [-1, 1]^k, relative to max(1, |matrix|).
double sampledError(const Lfr& lfr, const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters) {
    const cas::CompiledMatrix compiled(m, parameters);
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> value(-1, 1);
    double worst = 0;
    for (int sample = 0; sample < 20; ++sample) {
        std::vector<long double> point;
        for (std::size_t k = 0; k < parameters.size(); ++k) point.push_back(value(gen));
        const MatrixXd G = evaluate(lfr, [&](int p) { return p < 0 ? 1.0 : static_cast<double>(point[p]); });
        const auto reference = compiled(point);
        for (unsigned e = 0; e < reference.size(); ++e) {
            const double exact = static_cast<double>(reference[e]);
            worst = std::max(worst, std::abs(G(e / m.cols(), e % m.cols()) - exact) / std::max(1.0, std::abs(exact)));
        }
    }
    return worst;
}

Eigen::Index numericalRank(const MatrixXd& X) { return cas::rankedSvd(X, 1e-10, 0).rank; }

}  // namespace

TEST_CASE("nasa, the Theorem: a univariate matrix polynomial gets a minimal nilpotent realization", "[realize][nasa]") {
    GiNaC::symbol x("x");
    for (unsigned seed = 1; seed <= 6; ++seed) {
        INFO("seed " << seed);
        std::mt19937 gen(seed);
        const int eta = 2 + static_cast<int>(seed % 3);
        // Low-rank coefficients so the Hankel rank is below its size.
        std::vector<MatrixXd> coefficients;
        GiNaC::matrix S = randomIntegers(3, 4, gen);
        for (int k = 1; k <= eta; ++k) {
            const GiNaC::matrix c = randomIntegers(3, 1, gen).mul(randomIntegers(1, 4, gen));
            S = S.add(c.mul_scalar(GiNaC::pow(x, k)));
            MatrixXd d(3, 4);
            for (unsigned i = 0; i < 12; ++i) d(i / 4, i % 4) = GiNaC::ex_to<GiNaC::numeric>(c.op(i)).to_double();
            coefficients.push_back(d);
        }
        NasaDiagnostics diagnostics;
        const Lfr lfr = nasaLaurent(S, {x}, {}, diagnostics);
        // Its order is the rank of the block Hankel matrix (15): the minimal 1-D order.
        CHECK(lfr.order() == numericalRank(cas::blockHankel(coefficients, 0, eta, 3, 4)));
        CHECK(diagnostics.failedConditions == 0);
        CHECK(diagnostics.coefficientError <= 1e-12);
        CHECK(sampledError(lfr, S, {x}) <= 1e-12);
        // P nilpotent of index eta (S_eta != 0), {P, R} controllable and {L, P} observable.
        const MatrixXd P = lfr.A();
        MatrixXd power = MatrixXd::Identity(P.rows(), P.cols());
        for (int k = 0; k < eta - 1; ++k) power *= P;
        CHECK(power.norm() > 1e-8);
        CHECK((power * P).norm() <= 1e-10 * std::max(1.0, std::pow(P.norm(), eta)));
        MatrixXd controllability(P.rows(), eta * 4), observability(eta * 3, P.cols());
        for (int k = 0; k < eta; ++k) {
            MatrixXd Pk = MatrixXd::Identity(P.rows(), P.cols());
            for (int t = 0; t < k; ++t) Pk *= P;
            controllability.middleCols(k * 4, 4) = Pk * lfr.B();
            observability.middleRows(k * 3, 3) = lfr.C() * Pk;
        }
        CHECK(numericalRank(controllability) == lfr.order());
        CHECK(numericalRank(observability) == lfr.order());
    }
}

TEST_CASE("nasa: triple cross terms of three parameters need augmentation, and get it", "[realize][nasa]") {
    GiNaC::symbol x("x"), y("y"), z("z");
    const std::vector<GiNaC::symbol> xyz{x, y, z};
    std::mt19937 gen(3);
    // Only cross terms (no pure powers: every diagonal block starts empty), with a triple term of
    // every degree pattern up to (2, 1, 2).
    GiNaC::matrix S(2, 3);
    const GiNaC::ex monomials[] = {
        x * y, y * z, x * z, x * y * z, pow(x, 2) * y * pow(z, 2), x * pow(y, 1) * pow(z, 2), pow(x, 2) * z};
    for (const auto& mono : monomials) S = S.add(randomIntegers(2, 3, gen).mul_scalar(mono));
    NasaDiagnostics diagnostics;
    const Lfr lfr = nasaLaurent(S, xyz, {}, diagnostics);
    CHECK(diagnostics.failedConditions > 0);
    CHECK(diagnostics.augmentedStates > 0);
    CHECK(diagnostics.coefficientError <= 1e-12);
    CHECK(diagnostics.nilpotencyError <= 1e-12);
    CHECK(sampledError(lfr, S, xyz) <= 1e-11);
    // P is block upper-triangular: the blocks of z see nothing of x and y below the diagonal.
    const Index nx = lfr.parameterSize(0), ny = lfr.parameterSize(1), nz = lfr.parameterSize(2);
    CHECK(lfr.A().block(nx, 0, ny + nz, nx).norm() == 0);
    CHECK(lfr.A().block(nx + ny, nx, nz, ny).norm() == 0);

    SECTION("every parameter order gives a verified LFR") {
        for (const std::vector<int>& order : {std::vector<int>{2, 1, 0}, {1, 2, 0}, {2, 0, 1}}) {
            NasaDiagnostics d;
            NasaOptions options;
            options.order = order;
            const Lfr other = nasaLaurent(S, xyz, options, d);
            CHECK(d.coefficientError <= 1e-12);
            CHECK(sampledError(other, S, xyz) <= 1e-11);
        }
    }
}

TEST_CASE("nasa: Laurent entries through reciprocals, rational matrices through a fraction", "[realize][nasa]") {
    GiNaC::symbol a("a"), b("b");
    GiNaC::matrix laurent{{a + 1 / a, 2}, {pow(a, -2) * b, b * b}};
    const NumericalRealization r = nasaRealization(laurent, {a, b}, {{}, {2.0, 1.0}, cas::kSvdTolerance});
    CHECK(r.lfr.order() <= 7);  // the order metric of `none`: a + 1/a 2, a^-2 b 3, b^2 2
    CHECK(r.note.find("maxtest") != std::string::npos);
    auto at = [](const Lfr& l, double av, double bv) { return evaluate(l, [&](int p) { return p == 0 ? av : bv; }); };
    const MatrixXd G = at(r.lfr, 1.5, -0.5);
    CHECK(std::abs(G(0, 0) - (1.5 + 1 / 1.5)) <= 1e-12);
    CHECK(std::abs(G(1, 0) - (-0.5 / 2.25)) <= 1e-12);

    GiNaC::matrix rational{{1 / (1 + a * b), a}, {b / (2 + a), 1}};
    const NumericalRealization f = nasaRealization(rational, {a, b}, {});
    const MatrixXd F = at(f.lfr, 0.5, 0.25);
    CHECK(std::abs(F(0, 0) - 1 / (1 + 0.125)) <= 1e-12);
    CHECK(std::abs(F(1, 0) - 0.25 / 2.5) <= 1e-12);
}

TEST_CASE("nasa: the figures of [Belcastro et al., Table 1]", "[realize][nasa]") {
    auto run = [](const std::string& name, const std::string& minimize, std::vector<std::string> order) {
        RealizeOptions options;
        options.method = "nasa";
        options.minimize = minimize;
        options.ordering = std::move(order);
        return realizeModel(test::example(name), options);
    };
    SECTION("generic example: theirs 94 {9,64,21}, 1-D 45 {9,24,12}") {
        const RealizeResult none = run("belcastro_generic", "none", {});
        CHECK(none.check.passed);
        CHECK(none.lfr.order() <= 94);
        const RealizeResult oneD = run("belcastro_generic", "nasa1d", {});
        REQUIRE(oneD.check.passed);
        CHECK(test::blockSizes(test::example("belcastro_generic"), oneD.lfr) == std::vector<Index>{9, 24, 12});
    }
    SECTION("missile: theirs 12 {4,8}, 1-D 10 {4,6}, n-D 9 {4,5}") {
        const auto model = test::example("belcastro_missile");
        const RealizeResult none = run("belcastro_missile", "none", {"M", "alpha"});
        CHECK(none.check.passed);
        CHECK(none.lfr.order() <= 12);
        for (const char* how : {"nasa1d", "nd"}) {
            const RealizeResult reduced = run("belcastro_missile", how, {"M", "alpha"});
            REQUIRE(reduced.check.passed);
            CHECK(test::blockSizes(model, reduced.lfr) == std::vector<Index>{4, 5});
        }
    }
    SECTION("--tryhard finds the better parameter order of the missile") {
        RealizeOptions options;
        options.method = "nasa";
        options.minimize = "nasa1d";
        options.tryHard = true;
        options.search.workers = 2;
        options.search.progress = false;
        const RealizeResult result = realizeModel(test::example("belcastro_missile"), options);
        REQUIRE(result.search);
        CHECK(result.search->evaluated == 2);
        REQUIRE(result.choices.parameterOrder.size() == 2);
        CHECK(result.choices.parameterOrder[0].get_name() == "M");
        CHECK(result.lfr.order() == 9);
    }
}

TEST_CASE("nasa: one 1-D sweep (2.2.3) keeps the matrix and never beats the repeated 1-D", "[realize][nasa]") {
    const auto model = test::example("belcastro_generic");
    NasaDiagnostics d;
    const Lfr lfr = nasaLaurent(model.matrix(), model.symbols(), {}, d);
    const Lfr swept = minimizeOneSweep(lfr), repeated = minimize1d(lfr);
    CHECK(swept.order() < lfr.order());
    CHECK(repeated.order() <= swept.order());
    CHECK(sampledError(swept, model.matrix(), model.symbols()) <= 1e-10);
}

TEST_CASE("nasa refuses what it cannot hold: too many cross terms", "[realize][nasa]") {
    // One monomial of degree 9 in five parameters: the last block alone has 9 * 10^4 words.
    std::vector<GiNaC::symbol> many;
    GiNaC::ex monomial = 1;
    for (int k = 0; k < 5; ++k) {
        many.emplace_back("p" + std::to_string(k));
        monomial *= pow(many.back(), 9);
    }
    NasaDiagnostics d;
    CHECK_THROWS_AS(nasaLaurent(GiNaC::matrix{{monomial}, {monomial}, {monomial}}, many, {}, d), InputError);
}

TEST_CASE("nasa says when a rank decision was close, and --svd-tol moves the cut", "[realize][nasa]") {
    // x * (ones + diag(0, a, b)) with a = 1e-11, b = 1e-13: singular values about 3, 7e-12 and 5e-14,
    // so the default cut 1e-12 falls between two values a factor ~100 apart (no row or column
    // scaling separates them).
    GiNaC::symbol x("x");
    const GiNaC::numeric a(1, 100000000000), b(1, 10000000000000);
    const GiNaC::matrix S{{x, x, x}, {x, x * (1 + a), x}, {x, x, x * (1 + b)}};
    NasaDiagnostics close;
    CHECK(nasaLaurent(S, {x}, {}, close).order() == 2);
    REQUIRE(close.closeRanks.size() == 1);
    CHECK_THAT(close.closeRanks[0], Catch::Contains("Hankel matrix of x: rank 2"));
    CHECK_THAT(close.summary(), Catch::Contains("close rank decisions"));
    NasaDiagnostics fine;
    CHECK(nasaLaurent(S, {x}, {{}, {}, 1e-15}, fine).order() == 3);
    CHECK(fine.closeRanks.empty());
}

TEST_CASE("nasa: the place of a parameter in no cross term changes nothing (what --tryhard skips)", "[realize][nasa]") {
    GiNaC::symbol x("x"), y("y"), z("z");
    const std::vector<GiNaC::symbol> xyz{x, y, z};
    std::mt19937 gen(9);
    GiNaC::matrix S = randomIntegers(2, 2, gen).mul_scalar(x * y).add(randomIntegers(2, 2, gen).mul_scalar(x * x * y));
    S = S.add(randomIntegers(2, 2, gen).mul_scalar(pow(z, 3))).add(randomIntegers(2, 2, gen).mul_scalar(z));
    std::vector<Index> sizes;
    for (const std::vector<int>& order : {std::vector<int>{0, 1, 2}, {2, 0, 1}, {0, 2, 1}}) {
        NasaDiagnostics d;
        NasaOptions options;
        options.order = order;
        const Lfr lfr = nasaLaurent(S, xyz, options, d);
        CHECK(sampledError(lfr, S, xyz) <= 1e-11);
        const std::vector<Index> these{lfr.parameterSize(0), lfr.parameterSize(1), lfr.parameterSize(2)};
        if (sizes.empty()) sizes = these;
        CHECK(these == sizes);
    }
    reduce::PassOptions options;
    options.parameters = xyz;
    CHECK(nasaSearch(S, options).candidates == 2);  // only x and y are permuted
}

TEST_CASE("nasa on the thesis' RCAM S is normalized (its S at the nominal point once failed the sparse LU)",
          "[realize][nasa]") {
    // At the centre of the box the normalized parameters are 0: A Delta_nom keeps only the constant
    // block's columns, and a sparse LU of that pattern met a zero pivot ("pole at the nominal point"
    // on a static model). Now the pattern of A is kept, and a failed sparse LU falls back to a dense one.
    const cas::Model model = cas::readModelFile(test::testModelPath("hecker_rcam_s"));
    RealizeOptions o;
    o.method = "nasa";
    o.normalize = true;
    const RealizeResult r = realizeModel(model, o);
    CHECK(r.normalized);
    CHECK(r.lfr.constantSize() == 0);
    CHECK(r.check.passed);
    CHECK(r.lfr.order() <= 102);
}

TEST_CASE("nasa on the thesis' RCAM S: no parameter order gives a non-finite LFR, the search's winner normalizes",
          "[realize][nasa]") {
    // With the order Xcg, m, Zcg, V the row augmentation of V realizes an orthonormal sequence whose
    // singular values repeat, where Eigen 3.4.0's BDCSVD returned NaN in V: an LFR that was not finite
    // scored 89 and won the search, then failed its normalization ("E - A Delta_nom is singular").
    const cas::Model model = cas::readModelFile(test::testModelPath("hecker_rcam_s"));
    RealizeOptions o;
    o.method = "nasa";
    o.ordering = {"Xcg", "m", "Zcg", "V"};
    const RealizeResult fixed = realizeModel(model, o);
    CHECK(fixed.lfr.M().allFinite());
    CHECK(fixed.check.passed);
    CHECK(fixed.lfr.order() == 82);
    o.ordering.clear();
    o.tryHard = true;
    o.normalize = true;
    o.minimize = "nd";
    o.search.progress = false;
    const RealizeResult searched = realizeModel(model, o);
    CHECK(searched.check.passed);
    CHECK(searched.unminimized.order() == 73);  // Xcg, Zcg, m, V
    CHECK(searched.lfr.order() <= 70);
}
