#include <catch2/catch.hpp>
#include <complex>

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/check/reference.hpp"
#include "lfrc/realize/check/verify.hpp"
#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/realize/lfr/normalize.hpp"

using namespace lfrc;
using namespace lfrc::realize;

TEST_CASE("Lemma 2.8: the normalized LFR at t equals the LFR at delta = map(t)", "[realize][normalize]") {
    // 1/d0 + d0*d1^2 + d1: needs the constant block before normalization.
    Lfr a = add(add(inverse(elementary(0)), multiply(elementary(0), power(elementary(1), 2))), elementary(1));
    a = mergeBlocks(a);
    REQUIRE(a.constantSize() == 1);
    std::vector<NormalizationMap> maps{{2.0, 0.5, 0.0}, {1.0, 3.0, 0.4}};  // second: nominal off-centre
    Lfr n = normalize(a, maps);
    CHECK(n.constantSize() == 0);
    CHECK(n.order() == a.order());
    for (double t0 : {-1.0, -0.3, 0.7})
        for (double t1 : {-0.9, 0.0, 1.0}) {
            double g = evaluate(a, [&](int p) { return maps[p](p == 0 ? t0 : t1); })(0, 0);
            double h = evaluate(n, [&](int p) { return p == 0 ? t0 : t1; })(0, 0);
            CHECK(h == Approx(g).epsilon(1e-12));
        }
}

TEST_CASE("an integrator block is kept by normalization", "[realize][normalize]") {
    Lfr a = mergeBlocks(multiply(elementary(BlockLabel::integrator()), add(elementary(0), inverse(elementary(0)))));
    std::vector<NormalizationMap> maps{{2.0, 0.5, 0.0}};
    Lfr n = normalize(a, maps);
    CHECK(n.integratorSize() == 1);
    CHECK(n.constantSize() == 0);
    auto value = [&](double s, double t) {
        return evaluate(
                   n, [&](int) { return t; }, 1 / s)(0, 0)
            .real();
    };
    double d = maps[0](0.4);
    CHECK(value(3.0, 0.4) == Approx((d + 1 / d) / 3.0));
}

TEST_CASE("evaluation at physical values takes s itself, and only where the LFR has an integrator",
          "[realize][normalize]") {
    // (d + 1/d) / s, normalized: at d = 2.2 and s = 3 + 1i.
    const Lfr a =
        mergeBlocks(multiply(elementary(BlockLabel::integrator()), add(elementary(0), inverse(elementary(0)))));
    const std::vector<NormalizationMap> maps{{2.0, 0.5, 0.0}};
    const Lfr n = normalize(a, maps);
    const std::complex<double> s(3.0, 1.0);
    CHECK(std::abs(evaluateAtValues(n, maps, {2.2}, s)(0, 0) - (2.2 + 1 / 2.2) / s) < 1e-12);
    CHECK_THROWS_AS(evaluateAtValues(n, maps, {2.2}), InputError);  // a descriptor LFR needs s
    CHECK_THROWS_WITH(evaluateAtValues(n, maps, {2.2}, 0.0), Catch::Contains("pole of the integrator"));
    const Lfr staticLfr = add(elementary(0), inverse(elementary(0)));
    CHECK(evaluateAtValues(staticLfr, {}, {2.0})(0, 0).real() == Approx(2.5));
    CHECK_THROWS_AS(evaluateAtValues(staticLfr, {}, {2.0}, s), InputError);
}

TEST_CASE("normalizing an LFR with a pole at the nominal point is an error", "[realize][normalize]") {
    Lfr pole = inverse(add(elementary(0), constantLfr(MatrixXd::Constant(1, 1, -1.5))));
    std::vector<NormalizationMap> maps{{1.5, 0.5, 0.0}};
    CHECK_THROWS_WITH(normalize(pole, maps), Catch::Contains("singular at the nominal point"));
}

TEST_CASE("a nominal value at an end of its range is refused: the map (2.31) would be constant",
          "[realize][normalize]") {
    cas::Model model("boundary");
    model.addParameter("mu", GiNaC::numeric(1, 2), 1, 1);  // road adhesion: nominal 1 in [0.5, 1]
    model.addParameter("x", 1, 2, GiNaC::numeric(3, 2));
    model.setMatrix({{"mu*x + mu^2", "x"}});
    CHECK_THROWS_WITH(model.checkNominalPoint(), Catch::Contains("parameter 'mu'") &&
                                                     Catch::Contains("at the end of its range") &&
                                                     Catch::Contains("do not normalize"));
    CHECK_THROWS_AS(normalizationMaps(model), InputError);
    // Numerically at the end (within 1e-9 of the width): refused as well; just inside: a bijection.
    cas::Model near("near");
    near.addParameter("mu", 0, 1, GiNaC::numeric(999999999999LL, 1000000000000LL));
    CHECK_THROWS_AS(normalizationMaps(near), InputError);
    cas::Model inside("inside");
    inside.addParameter("mu", 0, 1, GiNaC::numeric(999, 1000));
    const auto map = normalizationMaps(inside).at(0);
    CHECK(map(-1) == Approx(0).margin(1e-15));
    CHECK(map(0) == Approx(0.999));
    CHECK(map(1) == Approx(1));
}

TEST_CASE("the check samples the physical box, the LFR's coordinates through the inverse map",
          "[realize][normalize][verify]") {
    // A nominal close to the top: the map crowds most of [-1, 1] near the nominal, the box is still
    // sampled evenly (a map that missed part of the box could not verify).
    cas::Model model("skewed");
    model.addParameter("mu", GiNaC::numeric(1, 2), 1, GiNaC::numeric(99, 100));
    model.setMatrix({{"mu"}});
    const auto set = samplePoints(model, modelReference(model), true, false, 400, 1);
    REQUIRE(set.points.size() == 400);
    int lowerHalf = 0;
    const auto map = normalizationMaps(model).at(0);
    for (const auto& point : set.points) {
        const double value = static_cast<double>(point.values.at(0));
        CHECK(value >= 0.5);
        CHECK(value <= 1.0);
        lowerHalf += value < 0.75;
        CHECK(map(point.lfrValues.at(0)) == Approx(value).epsilon(1e-12));
    }
    CHECK(lowerHalf > 150);  // uniform in [0.5, 1]: about 200 of 400 below 0.75
    CHECK(lowerHalf < 250);
}
