// Method best (realize/driver/best.cpp): multi-start n-D reduction and the deep search.
#include <catch2/catch.hpp>

#include <algorithm>

#include "tests/support.hpp"

#include "lfrc/realize/driver/best.hpp"
#include "lfrc/realize/driver/pipeline.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {
RealizeResult realized(const cas::Model& model, const std::string& method, bool tryHard) {
    RealizeOptions o;
    o.method = method;
    o.tryHard = tryHard;
    o.normalize = true;
    o.minimize = "nd";
    o.search.progress = false;
    return realizeModel(model, o);
}
}  // namespace

TEST_CASE("best: the lowest order after n-D reduction over every method's form", "[realize][best]") {
    // Per model: no method's n-D reduced order is below best's.
    for (const char* name : {"hecker_rcam_a29", "marcos_lht_ex3", "belcastro_missile", "hecker_ex3_4"}) {
        INFO(name);
        const cas::Model model = test::example(name);
        const RealizeResult b = realized(model, "best", false);
        REQUIRE(b.check.passed);
        CHECK_FALSE(b.choices.start.empty());
        for (const auto& method : methods())
            if (method.rewrite && std::string(method.name) != "best")
                CHECK(b.lfr.order() <= realized(model, method.name, false).lfr.order());
    }
    const RealizeResult a29 = realized(test::example("hecker_rcam_a29"), "best", false);
    CHECK(a29.lfr.order() == 11);  // Table 5.8's VS+ETD 11, from vs_etd's split
    CHECK(a29.choices.start == "vs_etd, split Xcg,Zcg/m,V");
    CHECK(a29.choices.startsSearched == 12);
}

TEST_CASE("best --tryhard: the deep search stops at the lower bound, ties to the smaller realization",
          "[realize][best]") {
    const RealizeResult ex3_4 = realized(test::example("hecker_ex3_4"), "best", true);
    REQUIRE(ex3_4.search);
    CHECK(ex3_4.lfr.order() == 4);  // the lower bound {d1 3, d2 1}
    CHECK(ex3_4.search->skipped > 0);
    CHECK(ex3_4.search->evaluated + ex3_4.search->skipped == ex3_4.search->candidates);
    CHECK(ex3_4.search->what == "starting points");
    // A reduction that lost accuracy does not count (the missile's Eq. (11): td's unnormalized reduction
    // once scored below the bound, and best gave 17 where lht gives 12).
    CHECK(realized(test::example("short_period_missile"), "best", true).lfr.order() == 12);
    // LHT example 3: every starting point scored (none reaches the bound 7), the paper's 8 {3,4,1}.
    const RealizeResult ex3 = realized(test::example("marcos_lht_ex3"), "best", true);
    CHECK(ex3.lfr.order() == 8);
    CHECK(ex3.search->evaluated == ex3.search->candidates);
    CHECK(ex3.search->candidates == 96);
}

TEST_CASE("best: starting points and their forms", "[realize][best]") {
    const cas::Model model = test::example("marcos_lht_ex3");
    const RealizeOptions options;
    const reduce::PassOptions pass = passOptions(model, options);
    const GiNaC::matrix m = model.matrix();
    const auto plain = startingPoints(m, pass, false), deep = startingPoints(m, pass, true);
    CHECK(plain.size() == 12);  // the symbolic methods but best
    CHECK(deep.size() > plain.size());
    long blocks = 0, beams = 0, exhaustive = 0;
    for (const auto& start : deep) {
        blocks += start.blocks != StartingPoint::Blocks::Whole;
        beams += start.beam > 0;
        exhaustive += start.exhaustive;
    }
    CHECK(exhaustive == 1);  // etd
    // Rows and columns (2 x 3 matrix) of the 7 methods that are not entry by entry, without and with
    // n-D reduction of every node (the blocks reduced, then stacked and reduced again).
    CHECK(blocks == 2 * 7 * 2);
    CHECK(beams == kDeepBeam - 1);  // etd
    // --exact (rank tolerance 0): no start reduces its nodes numerically.
    reduce::PassOptions exact = pass;
    exact.svdTolerance = 0;
    const auto exactStarts = startingPoints(m, exact, true);
    CHECK(std::none_of(exactStarts.begin(), exactStarts.end(), [](const auto& s) { return s.reduceNodes; }));
    CHECK(exactStarts.size() == deep.size() - 2 * 7);
    for (const auto& start : deep) {
        INFO(start.method << " " << start.choice);
        const reduce::Rewritten r = startingForm(m, pass, start);
        CHECK(reducedOrder(r.form, pass, start.reduceNodes) >= 7);  // the lower bound
        CHECK(reducedOrder(r.form, pass, start.reduceNodes) <= reduce::totalWrittenOrder(r.form, pass.parameters));
    }
}

TEST_CASE("best beside the method rows (compare): no start another row computes", "[realize][best]") {
    const cas::Model model = test::example("marcos_lht_ex3");
    const RealizeOptions options;
    reduce::PassOptions pass = passOptions(model, options);
    const GiNaC::matrix m = model.matrix();
    pass.searchBudget = 16;
    const auto deep = startingPoints(m, pass, true);
    pass.besideMethodRows = true;
    const auto beside = startingPoints(m, pass, true);
    CHECK(beside.size() < deep.size());
    // lht's 24 tie-breaks: its row scores the first 1 + 16, best the rest.
    long lhtStarts = 0;
    for (const auto& start : beside) {
        INFO(start.method << " " << start.choice);
        CHECK_FALSE(start.tryHard);  // each per-entry search is its method's row
        const bool plain =
            start.choice < 0 && start.beam == 0 && !start.exhaustive && start.blocks == StartingPoint::Blocks::Whole;
        CHECK_FALSE(plain);  // each method's own form is its row
        if (start.method == "lht" && start.blocks == StartingPoint::Blocks::Whole) {
            CHECK(start.choice >= 17);
            ++lhtStarts;
        }
    }
    CHECK(lhtStarts == 24 - 17);
    // compare --deep: the rows search whole, best keeps its own kinds of start only.
    pass.searchBudget = 0;
    for (const auto& start : startingPoints(m, pass, true))
        CHECK((start.beam > 0 || start.exhaustive || start.blocks != StartingPoint::Blocks::Whole));
}
