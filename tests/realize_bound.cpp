#include <catch2/catch.hpp>

#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "tests/benchmark_models.hpp"
#include "tests/support.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {
OrderBound boundOf(const std::string& name) {
    return orderBound(cas::readModelFile(std::string(LFRC_EXAMPLES) + "/" + name + ".json"));
}
}  // namespace

TEST_CASE("lower bounds of section 3.6 on the thesis examples", "[realize][bound]") {
    auto a29 = boundOf("hecker_rcam_a29");
    CHECK(a29.lowerBound == 9);
    CHECK(a29.blocks == std::vector<long>{2, 4, 2, 1});
    auto diag = boundOf("hecker_bound_diag");
    CHECK(diag.lowerBound == 10);  // s(s+1)/2, where the simple bound sees only s
    CHECK(diag.simpleBound == 4);
    CHECK(boundOf("hecker_ex3_11").lowerBound == 2);
    CHECK(boundOf("hecker_ex3_4").blocks == std::vector<long>{3, 1});
    CHECK(boundOf("hecker_ex3_5").blocks == std::vector<long>{3, 2});
    CHECK(boundOf("hecker_ex3_6").blocks == std::vector<long>{2, 1, 1});
}

TEST_CASE("the bound of a rational one-parameter matrix is its McMillan degree", "[realize][bound]") {
    cas::Model m("mcmillan");
    m.addParameter("d", 1, 2);
    // Poles at 3 (order 2) and at infinity (order 1), the same pole at 3 shared by two entries.
    m.setMatrix({{"1/(d-3)^2 + d", "2/(d-3)^2"}, {"0", "d/(d+5)"}});
    CHECK(orderBound(m).lowerBound == 4);
}

TEST_CASE("the modular bound equals the rational one on the examples", "[realize][bound]") {
    for (const char* name :
         {"hecker_rcam_a29", "hecker_bound_diag", "hecker_ex3_11", "hecker_ex3_4", "hecker_ex3_5", "hecker_ex3_6",
          "belcastro_missile", "belcastro_generic", "marcos_lht_ex1", "marcos_lht_ex3", "hecker_single_track_std"}) {
        INFO(name);
        const auto model = test::example(name);
        const OrderBound modular = orderBound(model, 1, BoundArithmetic::Modular);
        const OrderBound rational = orderBound(model, 1, BoundArithmetic::Rational);
        CHECK(modular.blocks == rational.blocks);
        CHECK(modular.lowerBound == rational.lowerBound);
    }
}

TEST_CASE("the modular bound of a high power is fast and exact", "[realize][bound]") {
    cas::Model m("power");
    m.addParameter("d1");
    m.addParameter("d2");
    m.setMatrix({{"(d1 + d2)^300"}});
    const OrderBound b = orderBound(m);
    CHECK(b.blocks == std::vector<long>{300, 300});
}

TEST_CASE("the bound of a descriptor system: its transfer matrix at a rational frequency", "[realize][bound]") {
    // The single-track model as a descriptor system and in standard form have the same bound.
    const auto descriptor = orderBound(test::example("hecker_single_track_descriptor"));
    const auto standard = orderBound(test::example("hecker_single_track_std"));
    CHECK(descriptor.lowerBound == 6);
    CHECK(descriptor.blocks == standard.blocks);
    // Roll dynamics: 11 {1,1,2,1,2,2,2}, which vs_etd and nasa reach, so 11 is its minimal order.
    const auto roll = orderBound(test::example("hecker_roll_descriptor"));
    CHECK(roll.lowerBound == 11);
    CHECK(roll.blocks == std::vector<long>{1, 1, 2, 1, 2, 2, 2});
    RealizeOptions options;
    options.method = "vs_etd";
    CHECK(realizeModel(test::example("hecker_roll_descriptor"), options).lfr.order() >= roll.lowerBound);
}

TEST_CASE("the bound of a many-parameter descriptor system equals its standard form's", "[realize][bound]") {
    // A chain of 6 masses (18 parameters): each m, k and c of order 1, as a matrix A = [0 I; -M^-1 K,
    // -M^-1 C] and as E x' = A x + B u. The descriptor bound fixes the other parameters before the
    // transfer is formed (symbolically in all 18 it would not finish).
    const cas::Model matrix = cas::readModelText(bench::chainModel(6, false), "chain");
    const cas::Model system = cas::readModelText(bench::chainModel(6, true), "chain");
    const auto a = orderBound(matrix), b = orderBound(system);
    CHECK(a.lowerBound == 18);
    CHECK(b.lowerBound == 18);
    CHECK(b.blocks == std::vector<long>(18, 1));
    // The default method stops its split search there: order 18 after one split.
    RealizeOptions options;
    const RealizeResult r = realizeModel(system, options);
    CHECK(r.lfr.order() == 18);
    CHECK(r.check.passed);
    CHECK(r.choices.splitsSearched == 1);
}
