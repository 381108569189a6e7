// The figures of the matrix-decomposition issue, through the pipeline (verified LFRs).
#include <catch2/catch.hpp>

#include "tests/support.hpp"

#include "lfrc/realize/driver/pipeline.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {
using test::example;
RealizeResult run(const cas::Model& m, const std::string& method, const std::string& descriptor = "invertible",
                  bool tryHard = false) {
    RealizeOptions o;
    o.method = method;
    o.normalize = true;
    o.descriptor = descriptorProcedure(descriptor);
    o.tryHard = tryHard;
    o.search.progress = false;
    auto r = realizeModel(m, o);
    CHECK(r.check.maxRelativeError <= 1e-10);
    return r;
}
using test::blockSizes;
}  // namespace

TEST_CASE("thesis examples: Morton, TD, ETD, VS", "[realize][decompositions]") {
    auto ex37 = example("hecker_ex3_7");
    CHECK(run(ex37, "morton").lfr.order() == 1);
    CHECK(run(ex37, "td").lfr.order() == 2);
    CHECK(run(ex37, "etd").lfr.order() == 1);
    CHECK(run(example("hecker_ex3_9"), "vs_etd").lfr.order() == 2);
    CHECK(run(example("hecker_ex3_10"), "etd").lfr.order() <= 4);
    CHECK(run(example("hecker_ex3_10"), "vs_etd").lfr.order() == 3);
    CHECK(run(example("hecker_ex3_11"), "vs_etd").lfr.order() == 3);
}

TEST_CASE("a29: Table 5.8 (TD 31, ETD 23, VS+ETD 11)", "[realize][decompositions]") {
    auto m = example("hecker_rcam_a29");
    CHECK(run(m, "td").lfr.order() <= 31);
    CHECK(run(m, "etd").lfr.order() <= 23);
    auto vs = run(m, "vs_etd");
    CHECK(vs.lfr.order() <= 11);
    CHECK(vs.choices.split == "Xcg,Zcg/m,V");
    CHECK(run(m, "vs_etd", "invertible", true).lfr.order() <= 11);
}

TEST_CASE("vehicle models: Tables 6.3, 6.4, 6.5", "[realize][decompositions]") {
    auto standard = example("hecker_single_track_std");
    for (const char* method : {"etd", "vs_etd"}) {
        auto r = run(standard, method);
        CHECK(r.lfr.order() == 6);
        CHECK(blockSizes(standard, r.lfr) == std::vector<Index>{1, 1, 2, 2});
    }
    auto descriptor = example("hecker_single_track_descriptor");
    for (const char* procedure : {"invertible", "general"}) {
        INFO(procedure);
        auto none = run(descriptor, "none", procedure);
        CHECK(none.lfr.order() == 13);  // Table 6.5: 13 {1,2,6,4}
        CHECK(blockSizes(descriptor, none.lfr) == std::vector<Index>{1, 2, 6, 4});
        auto etd = run(descriptor, "etd", procedure);
        CHECK(etd.lfr.order() == 6);
        CHECK(etd.lfr.integratorSize() == 2);
        CHECK(etd.lfr.blocks().front().isIntegrator());
    }
    auto roll = example("hecker_roll_descriptor");
    CHECK(run(roll, "etd").lfr.order() <= 12);
    CHECK(run(roll, "vs_etd").lfr.order() <= 12);
}

TEST_CASE("Belcastro models: generic at most 46, missile at most 9", "[realize][decompositions]") {
    CHECK(run(example("belcastro_generic"), "vs_etd").lfr.order() <= 46);
    CHECK(run(example("belcastro_missile"), "vs_etd").lfr.order() <= 9);
}

TEST_CASE("a descriptor system with singular E needs the general procedure", "[realize][decompositions]") {
    cas::Model m("dae");
    m.addParameter("a", 1, 2);
    // x1' = -a x1 + u, 0 = x1 - x2 (algebraic), y = x2: G = 1/(s + a).
    m.setSystem({{"1", "0"}, {"0", "0"}}, {{"-a", "0"}, {"1", "-1"}}, {{"1"}, {"0"}}, {{"0", "1"}}, {{"0"}});
    RealizeOptions o;
    o.method = "etd";
    o.descriptor = DescriptorProcedure::General;
    auto r = realizeModel(m, o);
    CHECK(r.check.maxRelativeError <= 1e-12);
    CHECK(r.lfr.order() == 1);
    CHECK(r.lfr.constantSize() > 0);
}
