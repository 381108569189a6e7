#include <catch2/catch.hpp>

#include "cas/error.hpp"
#include "realize/lfr/lfr.hpp"
#include "realize/lfr/normalize.hpp"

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
    Lfr a = mergeBlocks(multiply(elementary(kIntegratorBlock), add(elementary(0), inverse(elementary(0)))));
    std::vector<NormalizationMap> maps{{2.0, 0.5, 0.0}};
    Lfr n = normalize(a, maps);
    CHECK(n.blockSize(kIntegratorBlock) == 1);
    CHECK(n.constantSize() == 0);
    auto value = [&](double s, double t) {
        return evaluate(n, [&](int p) { return p == kIntegratorBlock ? 1 / s : t; })(0, 0);
    };
    double d = maps[0](0.4);
    CHECK(value(3.0, 0.4) == Approx((d + 1 / d) / 3.0));
}

TEST_CASE("normalizing an LFR with a pole at the nominal point is an error", "[realize][normalize]") {
    Lfr pole = inverse(add(elementary(0), constantLfr(MatrixXd::Constant(1, 1, -1.5))));
    std::vector<NormalizationMap> maps{{1.5, 0.5, 0.0}};
    CHECK_THROWS_WITH(normalize(pole, maps), Catch::Contains("pole at the nominal point"));
}
