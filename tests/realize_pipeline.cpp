// The figures of the foundation issue, measured through the pipeline.
#include <catch2/catch.hpp>

#include "tests/support.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/normalize.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {
using test::example;
RealizeResult run(const cas::Model& m, const std::string& method, bool normalizeLast = false, bool first = false) {
    RealizeOptions o;
    o.method = method;
    o.normalize = normalizeLast;
    o.normalizeFirst = first;
    return realizeModel(m, o);
}
using test::blockSizes;
}  // namespace

TEST_CASE("a29 direct: 69 {12,30,18,9}, accurate, normalized without constant block", "[realize][pipeline]") {
    auto m = example("hecker_rcam_a29");
    auto r = run(m, "none");
    CHECK(r.lfr.order() == 69);
    CHECK(blockSizes(m, r.lfr) == std::vector<Index>{12, 30, 18, 9});
    CHECK(r.check.maxRelativeError <= 1e-10);
    auto n = run(m, "none", true);
    CHECK(n.lfr.order() == 69);
    CHECK(n.lfr.constantSize() == 0);
    CHECK(n.check.maxRelativeError <= 1e-10);
    CHECK(n.check.samples == 200);
}

TEST_CASE("ex2_3: order 5 with a constant block; normalized, none", "[realize][pipeline]") {
    auto m = example("hecker_ex2_3");
    auto r = run(m, "none");
    CHECK(r.lfr.order() == 5);
    CHECK(blockSizes(m, r.lfr) == std::vector<Index>{1, 2, 1, 1});
    CHECK(r.lfr.constantSize() > 0);
    auto n = run(m, "none", true);
    CHECK(n.lfr.order() == 5);
    CHECK(n.lfr.constantSize() == 0);
    CHECK(n.check.maxRelativeError <= 1e-12);
}

TEST_CASE("ex2_2: normalizing last gives 2, normalizing first 3", "[realize][pipeline]") {
    auto m = example("hecker_ex2_2");
    CHECK(run(m, "none", true).lfr.order() == 2);
    auto first = run(m, "none", false, true);
    CHECK(first.lfr.order() == 3);
    CHECK(first.check.maxRelativeError <= 1e-12);
}

TEST_CASE("written keeps factors: (d1+d2)^5*(d3+d4)^5 is 20, expanded 360", "[realize][pipeline]") {
    cas::Model m("power");
    for (const char* p : {"d1", "d2", "d3", "d4"}) m.addParameter(p);
    m.setMatrix({{"(d1+d2)^5*(d3+d4)^5"}});
    auto written = run(m, "written");
    CHECK(written.lfr.order() == 20);
    CHECK(written.check.maxRelativeError <= 1e-10);
    auto none = run(m, "none");
    CHECK(none.lfr.order() == 360);
    CHECK(none.check.maxRelativeError <= 1e-10);
}

TEST_CASE("every matrix example realizes and verifies, raw and normalized", "[realize][pipeline]") {
    for (const char* name :
         {"belcastro_generic", "belcastro_missile", "hecker_bound_diag", "hecker_ex3_10", "hecker_ex3_11",
          "hecker_ex3_4", "hecker_ex3_5", "hecker_ex3_6", "hecker_ex3_7", "hecker_ex3_9", "hecker_single_track_std",
          "marcos_aoa", "marcos_lht_ex1", "marcos_lht_ex2", "marcos_lht_ex3"}) {
        INFO(name);
        auto m = example(name);
        for (const char* method : {"none", "written"}) {
            auto r = run(m, method);
            CHECK(r.check.maxRelativeError <= 1e-9);
            auto n = run(m, method, true);
            CHECK(n.lfr.constantSize() == 0);
            CHECK(n.lfr.order() == r.lfr.order());
            CHECK(n.check.maxRelativeError <= 1e-9);
        }
    }
}

TEST_CASE("a pole at the nominal point is refused under normalization", "[realize][pipeline]") {
    cas::Model m("pole");
    m.addParameter("d", 1, 2);
    m.setMatrix({{"1/(d - 3/2)"}});
    CHECK_THROWS_WITH(run(m, "none", true), Catch::Contains("pole at the nominal point"));
    CHECK_THROWS_WITH(run(m, "none"), Catch::Contains("has a pole in the parameter box") && Catch::Contains("d = 1.5"));
    RealizeOptions allow;
    allow.allowPoles = true;
    CHECK_NOTHROW(realizeModel(m, allow));
}

TEST_CASE("off-centre nominal values normalize with beta != 0", "[realize][pipeline]") {
    cas::Model m("skew");
    m.addParameter("a", 1, 5, 2);
    m.addParameter("b", -1, 3, 0);
    m.setMatrix({{"a^2/b + 1/a", "a*b"}});
    auto maps = normalizationMaps(m);
    CHECK(maps[0](-1) == Approx(1));
    CHECK(maps[0](1) == Approx(5));
    CHECK(maps[0](0) == Approx(2));
    // b has nominal 0, so 1/b has a pole there.
    CHECK_THROWS_WITH(run(m, "none", true), Catch::Contains("pole at the nominal point"));
    cas::Model m2("skew2");
    m2.addParameter("a", 1, 5, 2);
    m2.setMatrix({{"a^2 + 1/a"}});
    auto n = run(m2, "none", true);
    CHECK(n.lfr.order() == 3);
    CHECK(n.check.maxRelativeError <= 1e-12);
}

TEST_CASE("a29 with reduction: Table 5.8 and 5.10 figures", "[realize][pipeline][minimize]") {
    auto m = example("hecker_rcam_a29");
    auto with = [&](const std::string& method, const std::string& reduce, bool tryHard) {
        RealizeOptions o;
        o.method = method;
        o.minimize = reduce;
        o.normalize = true;
        o.tryHard = tryHard;
        o.search.progress = false;
        return realizeModel(m, o);
    };
    auto none = with("none", "nd", false);
    CHECK(none.unminimized.order() == 69);
    CHECK(none.lfr.order() <= 20);
    CHECK(none.check.maxRelativeError <= 1e-10);
    // The LFR handed on is checked as a user's dense solve too (every point at order <= 32); the one the
    // minimization replaced by lfrc's own solve at the same 200 points.
    CHECK(none.check.denseSamples == 200);
    CHECK(none.unminimizedCheck.samples == 200);
    CHECK(none.unminimizedCheck.denseSamples == 0);
    CHECK(with("none", "none", false).check.denseSamples == kDenseSolveSamples);
    for (const char* method : {"horner", "confrac"}) {
        INFO(method);
        auto r = with(method, "nd", true);
        CHECK(r.lfr.order() <= 13);  // Table 5.8: Horner 13, confrac 14
        CHECK(r.check.maxRelativeError <= 1e-10);
    }
    CHECK(with("horner", "1d", true).lfr.order() <= 13);
    auto approx = with("horner", "approx:1e-4", true);
    CHECK(approx.lfr.order() < 11);
    CHECK(approx.check.maxRelativeError < 1e-3);
}

TEST_CASE("n-D reduction at every node (--reduce-nodes) gives the n-D order without --minimize, never a higher one",
          "[realize][pipeline][minimize]") {
    struct Case {
        const char* example;
        const char* method;
        long written, reduced;  // the realization as written, and with every node reduced
    };
    // a29 horner 25 -> 15, the missile's `none` 39 -> 11, generic etd 96 -> 71: the orders of --minimize nd.
    // (generic `none` 1091 -> 87 is in lfrc-bench: under the sanitizers it took 96 s.)
    for (const Case& c : {Case{"hecker_rcam_a29", "horner", 25, 15}, Case{"belcastro_missile", "none", 39, 11},
                          Case{"belcastro_generic", "etd", 96, 71}}) {
        INFO(c.example << " " << c.method);
        const cas::Model m = example(c.example);
        RealizeOptions o;
        o.method = c.method;
        o.normalize = true;
        const RealizeResult plain = realizeModel(m, o);
        o.reduceNodes = true;
        const RealizeResult nodes = realizeModel(m, o);
        CHECK(plain.lfr.order() == c.written);
        CHECK(nodes.lfr.order() == c.reduced);
        CHECK(nodes.check.passed);
        CHECK(nodes.nodeReduction.ran);
        CHECK(nodes.nodeReduction.reduced > 0);
        CHECK(nodes.nodeReduction.nodes >= nodes.nodeReduction.reduced);
        CHECK_FALSE(plain.nodeReduction.ran);
        // The final n-D reduction ends at the same order either way.
        o.minimize = "nd";
        const long withNodes = realizeModel(m, o).lfr.order();
        o.reduceNodes = false;
        CHECK(withNodes == realizeModel(m, o).lfr.order());
    }
    RealizeOptions numerical;
    numerical.method = "nasa";
    numerical.reduceNodes = true;
    CHECK_THROWS_AS(realizeModel(example("hecker_ex3_4"), numerical), InputError);
}

TEST_CASE("approx with a budget (--max-error): the lowest order whose estimated worst error is within the budget",
          "[realize][pipeline][minimize]") {
    const auto m = example("hecker_rcam_a29");
    auto within = [&](double budget) {
        RealizeOptions o;
        o.method = "vs_etd";
        o.normalize = true;
        o.minimize = "approx";
        o.approximationBudget = budget;
        return realizeModel(m, o);
    };
    // Table 5.10: VS+ETD and approximate 1-D reduction give 7 at 1e-4.
    const auto loose = within(1e-3), tight = within(1e-4), exact = within(1e-7);
    CHECK(loose.lfr.order() == 4);
    CHECK(loose.check.maxRelativeError <= 1e-3);
    CHECK(tight.lfr.order() <= 9);
    CHECK(tight.check.maxRelativeError <= 1e-4);
    CHECK(tight.check.localStarts == kLocalMaximizationStarts);
    CHECK_THAT(tight.approximationNote, Catch::Contains("the lowest order within --max-error"));
    CHECK(exact.lfr.order() == 11);  // nothing within 1e-7: the exact minimization
    CHECK_THAT(exact.approximationNote, Catch::Contains("the exact n-D minimization is kept"));
    RealizeOptions noBudget;
    noBudget.minimize = "approx";
    CHECK_THROWS_WITH(realizeModel(m, noBudget), Catch::Contains("max-error") && !Catch::Contains("--"));
}

TEST_CASE("the worst-error estimate: local maximization from the worst samples finds more than sampling",
          "[realize][check]") {
    const auto m = example("hecker_rcam_a29");
    RealizeOptions o;
    o.method = "vs_etd";
    o.normalize = true;
    const Lfr exact = realizeModel(m, o).lfr;
    const Lfr rough = approximate(minimizeNd(exact), 0.1);
    const Reference reference = modelReference(m);
    const VerifyOptions few{20, 1, 0.5};  // few samples: sampling alone underrates the error
    const Verification sampled = verify(rough, m, reference, true, few);
    const Verification estimated = worstError(rough, m, reference, true, few);
    CHECK(estimated.samples == sampled.samples);
    CHECK(estimated.localEvaluations > 0);
    CHECK(estimated.maxRelativeError > 1.2 * sampled.maxRelativeError);
    CHECK(estimated.maxRelativeError <= worstError(rough, m, reference, true, {2000, 2, 0.5}).maxRelativeError * 1.5);
}

TEST_CASE("the nodes of a realization do not depend on how GiNaC wrote a sign (--reduce-nodes is deterministic)",
          "[realize][pipeline][reduce-nodes]") {
    // -y*(z - y*(z - 1)) and y*(y*(z - 1) - z) are one expression; GiNaC writes it either way from
    // run to run (which term leads a sum follows its hash order), the inner -z once as the term z
    // of a sum with a minus in front and once as the product z*(-1). Held, the first keeps its form.
    GiNaC::symbol y("y"), z("z");
    const std::vector<GiNaC::symbol> parameters{y, z};
    const GiNaC::ex one = GiNaC::mul(GiNaC::exvector{-1, y, z - y * (z - 1)}).hold(), other = y * (y * (z - 1) - z);
    REQUIRE((one - other).expand().is_zero());
    auto nodes = [&](const GiNaC::ex& e) {
        std::vector<long> orders;
        const Lfr lfr = realizeForm(reduce::Form::ofEntries(GiNaC::matrix{{e}}), parameters, kDefaultMaxOrder,
                                    [&](const Lfr& node) {
                                        orders.push_back(node.order());
                                        return node;
                                    });
        orders.push_back(lfr.order());
        return orders;
    };
    CHECK(nodes(one) == nodes(other));  // were 11 and 13 nodes
}
