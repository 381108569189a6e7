// compare (realize/driver/compare.cpp): the rows, the best row beside them, the ranking.
#include <catch2/catch.hpp>

#include "tests/support.hpp"

#include "lfrc/realize/driver/compare.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {
// The lowest minimized order of the verified rows of symbolic methods other than best.
long lowestSymbolicRow(const Comparison& table) {
    long lowest = -1;
    for (const auto& row : table.rows) {
        const Method& method = findMethod(row.method);
        if (!method.rewrite || method.multiStart || !row.verified()) continue;
        if (lowest < 0 || row.result->lfr.order() < lowest) lowest = row.result->lfr.order();
    }
    return lowest;
}

const ComparisonRow& bestRow(const Comparison& table) {
    for (const auto& row : table.rows)
        if (findMethod(row.method).multiStart) return row;
    FAIL("no best row");
    return table.rows.front();
}
}  // namespace

TEST_CASE("compare: the best row is the lowest of its own starts and the other symbolic rows", "[realize][compare]") {
    RealizeOptions quick = compareDefaults();
    quick.compare.quick = true;
    quick.search.progress = false;
    const Comparison a29 = compareMethods(test::example("hecker_rcam_a29"), quick);
    const ComparisonRow& plain = bestRow(a29);
    // Without --tryhard best's starts are the other methods' forms, which are the rows: it runs none.
    REQUIRE(plain.verified());
    CHECK(plain.result->lfr.order() == lowestSymbolicRow(a29));
    CHECK(plain.result->lfr.order() == 11);  // Table 5.8's VS+ETD
    CHECK(plain.result->choices.start == "the vs_etd row");
    CHECK(plain.result->seconds == 0);
    // --tryhard: its own starts are those no row computes; the table takes the lowest of both.
    RealizeOptions deep = compareDefaults();
    deep.search.progress = false;
    const Comparison ex3 = compareMethods(test::example("marcos_lht_ex3"), deep);
    const ComparisonRow& searched = bestRow(ex3);
    REQUIRE(searched.verified());
    REQUIRE(searched.result->search);
    CHECK(searched.result->search->what == "starting points");
    CHECK(searched.result->lfr.order() <= lowestSymbolicRow(ex3));
    CHECK(searched.result->lfr.order() == 8);  // the paper's 8 {3, 4, 1}
    CHECK(ex3.rows[ex3.best].result->lfr.order() == 8);
}

TEST_CASE("compare: rows whose forms are equal (none and written of expanded entries) realize one LFR",
          "[realize][compare]") {
    RealizeOptions quick = compareDefaults();
    quick.compare.quick = true;
    quick.search.progress = false;
    auto row = [](const Comparison& table, const char* method) -> const ComparisonRow& {
        for (const auto& r : table.rows)
            if (r.method == method) return r;
        FAIL("no row " << method);
        return table.rows.front();
    };
    auto formOf = [](const cas::Model& model, const char* method) {
        reduce::PassOptions pass;
        pass.parameters = model.symbols();
        return findMethod(method).rewrite(model.structuredMatrix(), pass).form;
    };
    const cas::Model expanded = test::example("marcos_lht_ex1");  // written as expanded polynomials
    REQUIRE(formOf(expanded, "none") == formOf(expanded, "written"));
    REQUIRE(formOf(test::example("hecker_rcam_a29"), "none") != formOf(test::example("hecker_rcam_a29"), "written"));
    for (unsigned workers : {1u, 2u}) {
        INFO(workers << " workers");
        quick.search.workers = workers;
        const Comparison table = compareMethods(expanded, quick);
        const auto &none = row(table, "none"), &written = row(table, "written");
        REQUIRE(none.verified());
        REQUIRE(written.verified());
        CHECK(written.result->method == "written");
        CHECK(written.result->methodNote == "the form of the none row: its LFR, realized once");
        CHECK(written.result->lfr.M() == none.result->lfr.M());
        CHECK(written.result->unminimized.order() == 15);
        CHECK(none.result->methodNote.empty());
    }
    // a29 is written with factors: its written form is not the expanded one, and each row is its own.
    const Comparison a29 = compareMethods(test::example("hecker_rcam_a29"), quick);
    CHECK(row(a29, "written").result->methodNote.empty());
    CHECK(row(a29, "written").result->unminimized.order() == 83);
    CHECK(row(a29, "none").result->unminimized.order() == 69);
}
