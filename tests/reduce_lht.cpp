// The Logic-Horner-Tree [Marcos et al., §2.1]: the metrics and decomposition list of the paper's
// examples, its final orders, and the benchmark models.
#include <catch2/catch.hpp>

#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/reduce/internal/terms.hpp"
#include "lfrc/reduce/lht.hpp"
#include "tests/support.hpp"

using namespace lfrc;

namespace {

struct Example {
    cas::Model model;
    reduce::TermMatrix terms;
    std::vector<GiNaC::symbol> symbols;
};
Example load(const std::string& name) {
    Example e{test::example(name), {}, {}};
    e.symbols = e.model.symbols();
    e.terms = reduce::termMatrix(e.model.matrix(), e.symbols);
    return e;
}

long lhtOrder(const std::string& name, const std::string& method = "lht", bool reduced = false) {
    realize::RealizeOptions o;
    o.method = method;
    o.normalize = reduced;
    o.minimize = reduced ? "nd" : "none";
    const auto r = realize::realizeModel(test::example(name), o);
    REQUIRE(r.check.passed);
    return r.lfr.order();
}

long total(const std::vector<reduce::LineMetrics>& lines, unsigned variable, bool row,
           long reduce::LineMetrics::*what) {
    long sum = 0;
    for (const auto& l : lines)
        if (l.variable == variable && l.row == row) sum += l.*what;
    return sum;
}

}  // namespace

TEST_CASE("Example 1: sigma 15, red(d3) 4 along the rows, red_pos 6 along the columns; final order 8",
          "[reduce][lht]") {
    const auto e = load("marcos_lht_ex1");
    CHECK(reduce::presenceDegree(e.terms) == 15);
    const auto lines = reduce::lineMetrics(e.terms);
    const unsigned d3 = 2 * 2;
    CHECK(total(lines, d3, true, &reduce::LineMetrics::red) == 4);  // rows 2 and 3: 1*2 + 2*1
    CHECK(total(lines, d3, false, &reduce::LineMetrics::redPossible) == 6);
    CHECK(total(lines, d3, false, &reduce::LineMetrics::red) == 3);
    // Factorizing d3 along the rows first gives sigma 11 (M_dec1); the IM postpones it: columns.
    CHECK(reduce::affineDirection(e.terms, d3) == reduce::Direction::Columns);
    CHECK(lhtOrder("marcos_lht_ex1") == 8);
}

TEST_CASE("Example 2: the matrix-level choice gives 10, not the 11 of entry-level Horner", "[reduce][lht]") {
    CHECK(lhtOrder("marcos_lht_ex2") == 10);
}

TEST_CASE("Example 3: the decomposition list as printed, the conflict analysis, final order 8", "[reduce][lht]") {
    const auto e = load("marcos_lht_ex3");
    const auto list = reduce::decompositionList(e.terms);
    REQUIRE(list.size() == 4);
    struct Row {
        unsigned variable;
        bool row;
        unsigned index;
        long redPossible;
        std::size_t factorizable, nonFactorizable;
    };
    // d1 1st row 2 [1,2] [3]; d2 1st row 2 [2,3] [1]; d1 2nd col 1 [1,2(1)] [2(2)]; d2 2nd col 1.
    const std::vector<Row> printed{
        {0, true, 0, 2, 2, 1}, {2, true, 0, 2, 2, 1}, {0, false, 1, 1, 2, 1}, {2, false, 1, 1, 2, 1}};
    for (std::size_t k = 0; k < printed.size(); ++k) {
        INFO("list row " << k + 1);
        CHECK(list[k].variable == printed[k].variable);
        CHECK(list[k].row == printed[k].row);
        CHECK(list[k].index == printed[k].index);
        CHECK(list[k].redPossible == printed[k].redPossible);
        CHECK(list[k].factorizable.size() == printed[k].factorizable);
        CHECK(list[k].nonFactorizable.size() == printed[k].nonFactorizable);
    }
    // The second row conflicts (d2^2 of (1,3) is already in M_B) and is skipped; the result is
    // M_A = [d1^2, d1^3 d2^2, 0; 0, d1 d2, 0], M_B = [0, 0, d2^2; 0, d3, 0].
    const auto primary = reduce::sumDecomposition(e.terms, list);
    long inPrimary = 0, secondarySigma = 0;
    for (unsigned entry = 0; entry < e.terms.entries.size(); ++entry)
        for (unsigned t = 0; t < e.terms.entries[entry].size(); ++t) {
            if (primary[entry][t]) ++inPrimary;
            else
                for (int x : e.terms.entries[entry][t].exponents) secondarySigma += x;
        }
    CHECK(inPrimary == 3);
    CHECK(secondarySigma == 3);
    CHECK(lhtOrder("marcos_lht_ex3") == 8);
}

TEST_CASE("LHT on the benchmark models of Marcos et al., Tables 1 and 2", "[reduce][lht]") {
    // Missile: vs_lht 9 {4,5} before the reduction, lht 8 {4,4} after it, both as published.
    CHECK(lhtOrder("belcastro_missile", "vs_lht") == 9);
    CHECK(lhtOrder("belcastro_missile", "lht", true) == 8);
    // Generic (our file lacks two monomials): vs_lht 42 {18,9,15} before and after the reduction
    // (published 46 {18,15,13} and 45 {18,15,12}); the factors' case 7 is previewed to the end.
    CHECK(lhtOrder("belcastro_generic", "vs_lht") == 42);
    CHECK(lhtOrder("belcastro_generic", "vs_lht", true) == 42);
    // F-16: 56 (published 57 before, 56 after).
    CHECK(lhtOrder("belcastro_f16", "vs_lht") == 56);
    CHECK(lhtOrder("hecker_rcam_a29", "vs_lht") == 11);
}

TEST_CASE("lht --tryhard searches the tie-breaks and reports the precedence that won", "[reduce][lht]") {
    realize::RealizeOptions o;
    o.method = "lht";
    o.tryHard = true;
    o.search.workers = 1;
    o.search.progress = false;
    const auto r = realize::realizeModel(test::example("marcos_lht_ex3"), o);
    REQUIRE(r.search);
    CHECK(r.search->candidates == 24);  // 3! precedences, both case-7 defaults, both previews
    CHECK(r.lfr.order() == 8);
    CHECK(r.choices.parameterOrder.size() == 3);
}

TEST_CASE("lfrc metrics prints the decomposition list and refuses rational entries", "[cli][lht]") {
    const auto run = test::runProgram("metrics " + test::examplePath("marcos_lht_ex3") + " --json");
    REQUIRE(run.status == 0);
    CHECK_THAT(run.output, Catch::Contains("\"decomposition_list\""));
    CHECK_THAT(run.output, Catch::Contains("\"(2,2)[d1*d2]\""));
    const auto entries = test::runProgram("metrics " + test::examplePath("marcos_lht_ex2") + " --by entry");
    REQUIRE(entries.status == 0);
    CHECK_THAT(entries.output, Catch::Contains("d2       entry  (1,2)  sigma  2  fac  2"));
    const auto rational = test::runProgram("metrics " + test::examplePath("hecker_ex3_5"));
    CHECK(rational.status == 1);
    CHECK_THAT(rational.output, Catch::Contains("is rational"));
}

TEST_CASE("compare ranks rows by --objective: the order, the largest block or weights", "[cli][compare]") {
    const auto weighted = test::runProgram("compare " + test::examplePath("hecker_rcam_a29") +
                                           " --quick --no-timing --objective weights:Zcg=3");
    REQUIRE(weighted.status == 0);
    // nasa 12 {m 2, V 5, Xcg 4, Zcg 1} weighs 14, vs_etd 11 {m 2, V 4, Xcg 2, Zcg 3} 17.
    CHECK_THAT(weighted.output, Catch::Contains("* nasa"));
    CHECK_THAT(weighted.output, Catch::Contains("best by --objective weights:Zcg=3"));
    const auto bad = test::runProgram("compare " + test::examplePath("hecker_rcam_a29") + " --objective weights:q=1");
    CHECK(bad.status == 1);
    CHECK_THAT(bad.output, Catch::Contains("'q=1' is not PARAMETER=WEIGHT"));
}

TEST_CASE("lht: the memo of decompositions changes no result", "[reduce][lht]") {
    // vs_lht's splits share it; the full previews meet the same sub-matrices within one decomposition.
    for (const char* name : {"marcos_lht_ex3", "hecker_rcam_a29", "belcastro_missile"}) {
        INFO(name);
        const Example e = load(name);
        reduce::LhtTies ties;
        ties.fullPreviews = reduce::kLhtFullPreviews;
        const reduce::Form plain = reduce::lhtTerms(e.terms, e.symbols, ties);
        reduce::LhtMemo memo;
        CHECK(memo.find(e.terms, ties) == nullptr);
        const reduce::Form first = reduce::lhtTerms(e.terms, e.symbols, ties, &memo);
        REQUIRE(memo.find(e.terms, ties) != nullptr);
        const reduce::Form again = reduce::lhtTerms(e.terms, e.symbols, ties, &memo);
        for (const reduce::Form* f : {&first, &again}) {
            CHECK(reduce::describe(*f) == reduce::describe(plain));
            CHECK(reduce::writtenOrder(*f, e.symbols) == reduce::writtenOrder(plain, e.symbols));
            CHECK((reduce::formMatrix(*f).sub(reduce::formMatrix(plain))).expand().is_zero_matrix());
        }
        // Other ties are another decomposition.
        reduce::LhtTies columns = ties;
        columns.previewColumnsFirst = true;
        CHECK(memo.find(e.terms, columns) == nullptr);
    }
}
