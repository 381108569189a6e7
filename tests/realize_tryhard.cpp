#include <catch2/catch.hpp>

#include "tests/support.hpp"

#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/reduce/vs.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {
using test::example;
RealizeResult tryHard(const cas::Model& m, const std::string& method, int workers = 0) {
    RealizeOptions o;
    o.method = method;
    o.tryHard = true;
    o.search.workers = workers;
    o.search.progress = false;
    return realizeModel(m, o);
}
}  // namespace

TEST_CASE("try-hard on the thesis examples", "[realize][tryhard]") {
    CHECK(tryHard(example("hecker_ex3_4"), "horner").lfr.order() == 5);
    CHECK(tryHard(example("hecker_ex3_5"), "parfrac").lfr.order() == 5);
    CHECK(tryHard(example("hecker_ex3_5"), "horner").lfr.order() <= 11);
    CHECK(tryHard(example("hecker_ex3_6"), "confrac").lfr.order() == 4);
    CHECK(tryHard(example("hecker_ex3_6"), "parfrac").lfr.order() <= 6);
    CHECK(tryHard(example("hecker_ex3_6"), "horner").lfr.order() <= 8);
}

TEST_CASE("try-hard on a29 meets Table 5.8 (Horner 26, confrac 34, parfrac 48)", "[realize][tryhard]") {
    auto m = example("hecker_rcam_a29");
    for (auto [method, bar] : {std::pair{"horner", 26}, {"confrac", 34}, {"parfrac", 48}}) {
        INFO(method);
        auto r = tryHard(m, method);
        CHECK(r.lfr.order() <= bar);
        CHECK(r.check.maxRelativeError <= 1e-10);
        REQUIRE(r.search);
        CHECK(r.search->candidates == 24);
        CHECK(r.search->evaluated == 24);
    }
}

TEST_CASE("the try-hard result does not depend on the number of workers", "[realize][tryhard]") {
    auto m = example("hecker_single_track_std");
    auto one = tryHard(m, "horner", 1), three = tryHard(m, "horner", 3);
    CHECK(one.lfr.order() == three.lfr.order());
    CHECK(one.lfr.M() == three.lfr.M());
    REQUIRE(one.choices.orderings.size() == three.choices.orderings.size());
    for (std::size_t k = 0; k < one.choices.orderings.size(); ++k)
        CHECK(one.choices.orderings[k].ordering == three.choices.orderings[k].ordering);
}

TEST_CASE("a split search stops at the lower bound with the split the whole search finds", "[realize][tryhard]") {
    const cas::Model model = test::example("hecker_roll_descriptor");
    RealizeOptions options;
    const GiNaC::matrix m = methodMatrix(model, options);
    const reduce::PassOptions pass = passOptions(model, options);
    reduce::SearchSpace whole = reduce::vsEtdSearch(m, pass), stopped = whole;
    stopped.floor = orderBound(model).lowerBound;  // 11, reached by vs_etd
    SearchOptions one;
    one.workers = 1;
    one.progress = false;
    const SearchOutcome full = runSearch(whole, one);
    CHECK(full.summary.evaluated == whole.candidates);
    for (int workers : {1, 2}) {
        SearchOptions o = one;
        o.workers = workers;
        const SearchOutcome early = runSearch(stopped, o);
        CHECK(early.rewritten.choices.split == full.rewritten.choices.split);
        CHECK(early.summary.evaluated + early.summary.skipped == whole.candidates);
        CHECK(early.summary.skipped > 0);
        CHECK(early.summary.stopped.empty());
    }
}

TEST_CASE("a budget in candidates: the first of each group scored, counted, the same result on every run",
          "[realize][tryhard]") {
    const cas::Model a29 = example("hecker_rcam_a29");
    RealizeOptions o;
    o.tryHard = true;
    o.search.progress = false;
    o.search.budget = 3;
    o.method = "vs_etd";  // one group of splits: its first and 3 more
    const RealizeResult splits = realizeModel(a29, o);
    REQUIRE(splits.search);
    CHECK(splits.search->evaluated == 4);
    CHECK(splits.search->beyondBudget == splits.search->candidates - 4);
    CHECK(splits.search->stopped == "budget");
    CHECK(splits.lfr.order() <= realizeModel(a29,
                                             [&] {
                                                 RealizeOptions plain = o;
                                                 plain.tryHard = false;
                                                 return plain;
                                             }())
                                    .lfr.order());  // never worse than the method's own result
    o.method = "horner";  // per entry: at most 1 + 3 orderings of each of its 4! (a29 has one entry)
    o.search.workers = 2;
    const RealizeResult orderings = realizeModel(a29, o);
    REQUIRE(orderings.search);
    CHECK(orderings.search->candidates == 24);
    CHECK(orderings.search->evaluated == 3);
    o.search.workers = 1;
    CHECK(realizeModel(a29, o).lfr.M() == orderings.lfr.M());
}

TEST_CASE("a search that scores after n-D reduction stops when the reduced order reaches the lower bound",
          "[realize][tryhard]") {
    // Roll dynamics: the LHT's tie-breaks write 14 or more, the n-D reduction gives 11 = the bound;
    // without the reduction in the score all 20160 tie-breaks were scored (88 s).
    RealizeOptions o;
    o.method = "lht";
    o.tryHard = true;
    o.normalize = true;
    o.minimize = "nd";
    o.search.progress = false;
    const RealizeResult r = realizeModel(example("hecker_roll_descriptor"), o);
    REQUIRE(r.search);
    CHECK(r.lfr.order() == 11);
    CHECK(r.search->candidates == 20160);
    CHECK(r.search->evaluated == 1);
    CHECK(r.search->skipped == 20159);
    CHECK(r.check.passed);
}
