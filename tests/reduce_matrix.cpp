// Morton, tree decomposition and enhanced tree decomposition (sections 3.4.1-3.4.2): the
// thesis examples, exact equality of the form with the matrix, and the edge cases.
#include <catch2/catch.hpp>

#include "tests/support.hpp"

#include "lfrc/cas/model.hpp"
#include "lfrc/reduce/etd.hpp"
#include "lfrc/reduce/internal/terms.hpp"
#include "lfrc/reduce/morton.hpp"
#include "lfrc/reduce/vs.hpp"

using namespace GiNaC;
using namespace lfrc;
using namespace lfrc::realize;

namespace {
using test::Vars;
long order(const reduce::Form& f, const std::vector<symbol>& p) { return reduce::totalWrittenOrder(f, p); }
// The form multiplied out equals the matrix (constants of the SVD agree to rounding).
void represents(const reduce::Form& f, const matrix& m, const std::vector<symbol>& p) {
    matrix back = reduce::formMatrix(f);
    REQUIRE(back.rows() == m.rows());
    REQUIRE(back.cols() == m.cols());
    exmap point;
    for (std::size_t k = 0; k < p.size(); ++k) point[p[k]] = numeric(3 + 2 * k, 7);
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            double a = ex_to<numeric>(back(i, j).subs(point).evalf()).to_double();
            double b = ex_to<numeric>(m(i, j).subs(point).evalf()).to_double();
            CHECK(a == Approx(b).margin(1e-12));
        }
}
reduce::Form etd(const matrix& m, const std::vector<symbol>& p) { return reduce::enhancedTreeDecomposition(m, p); }
reduce::Form td(const matrix& m, const std::vector<symbol>& p) { return reduce::treeDecomposition(m, p); }
}  // namespace

TEST_CASE("Examples 3.7 and 3.8: Morton 1, TD 2, ETD 1", "[reduce][morton][etd]") {
    Vars v;
    matrix g{{v.d1, v.d1}, {2 * v.d1, 2 * v.d1}};
    for (auto [form, expected] :
         {std::pair{reduce::mortonForm(g, v.all), 1L}, {td(g, v.all), 2L}, {etd(g, v.all), 1L}}) {
        CHECK(order(form, v.all) == expected);
        represents(form, g, v.all);
    }
}

TEST_CASE("Example 3.10: ETD of g_vec is 4; Example 3.9: 3 without splitting", "[reduce][etd]") {
    Vars v;
    matrix g{{2 * v.d1 * v.d2 + 2 * v.d2, v.d1 * v.d2 + v.d1 * v.d3 + v.d2}};
    auto f = etd(g, v.all);
    CHECK(order(f, v.all) == 4);
    represents(f, g, v.all);
    matrix h{{v.d1 + v.d1 * v.d2 + v.d2}};
    CHECK(order(etd(h, v.all), v.all) == 3);
}

TEST_CASE("Morton with distinct monomials and rank factorizations", "[reduce][morton]") {
    Vars v;
    // d1 * [1 2; 2 4] (rank 1) + d1*d2 * [0 1; 3 0] (rank 2) + constant.
    matrix g{{v.d1 + 1, 2 * v.d1 + v.d1 * v.d2}, {2 * v.d1 + 3 * v.d1 * v.d2, 4 * v.d1 + 5}};
    auto f = reduce::mortonForm(g, v.all);
    represents(f, g, v.all);
    CHECK(order(f, v.all) == 1 + 2 * 2);
}

TEST_CASE("edge cases: zero, constant, one parameter, only negative powers", "[reduce][etd][morton]") {
    Vars v;
    matrix zero(2, 3), constant{{1, numeric(1, 3)}, {0, -2}};
    for (const auto& m : {zero, constant}) {
        for (const auto& f : {etd(m, v.all), td(m, v.all), reduce::mortonForm(m, v.all)}) {
            CHECK(order(f, v.all) == 0);
            represents(f, m, v.all);
        }
    }
    matrix single{{pow(v.d1, 3) + pow(v.d1, 2) + v.d1, pow(v.d1, 2)}};
    auto s = etd(single, v.all);
    represents(s, single, v.all);
    CHECK(order(s, v.all) <= 3 + 1);
    matrix reciprocal{{1 / v.d1 + 1 / pow(v.d1, 2), 2 / v.d1}, {3 / pow(v.d1, 2), v.d2 / v.d1}};
    auto r = etd(reciprocal, v.all);
    represents(r, reciprocal, v.all);
    CHECK(order(r, v.all) < 2 + 1 + 2 + 1 + 1);  // below the direct 7
    auto rt = td(reciprocal, v.all);             // TD: through a polynomial fraction
    represents(rt, reciprocal, v.all);
}

TEST_CASE("rational matrices go through the smaller polynomial fraction", "[reduce][etd]") {
    Vars v;
    matrix g{{1 / (v.d1 + v.d2), v.d3 / (v.d1 + v.d2)}, {v.d1, 2 / (v.d1 - 1)}};
    auto f = etd(g, v.all);
    represents(f, g, v.all);
    CHECK(order(f, v.all) <= 6);
}

TEST_CASE("ETD factorizes whole expressions first: (d1+d2)^5 (d3+d4)^5 stays 20, TD expands", "[reduce][etd]") {
    symbol d1("d1"), d2("d2"), d3("d3"), d4("d4");
    std::vector<symbol> p{d1, d2, d3, d4};
    matrix g{{pow(d1 + d2, 5) * pow(d3 + d4, 5)}};
    auto e = etd(g, p);
    CHECK(order(e, p) == 20);
    represents(e, g, p);
    CHECK(order(td(g, p), p) > 20);
    // A whole factor common to a row: [(d1+d2)^3 d3, (d1+d2)^3 d4] = (d1+d2)^3 [d3, d4].
    matrix row{{pow(d1 + d2, 3) * d3, pow(d1 + d2, 3) * d4}};
    auto r = etd(row, p);
    CHECK(order(r, p) == 6 + 2);
    represents(r, row, p);
}

TEST_CASE("ETD with a beam: several steps tried at the first decisions, never larger than the greedy one",
          "[reduce][etd]") {
    const cas::Model a29 = test::example("hecker_rcam_a29");
    const GiNaC::matrix m = a29.matrix();
    const auto& p = a29.symbols();
    const reduce::Form greedy = reduce::enhancedTreeDecomposition(m, p);
    CHECK(reduce::totalWrittenOrder(greedy, p) == 23);  // Table 5.8: ETD 23
    CHECK(reduce::totalWrittenOrder(reduce::enhancedTreeDecomposition(m, p, cas::kSvdTolerance, 1), p) == 23);
    const reduce::Form beam = reduce::enhancedTreeDecomposition(m, p, cas::kSvdTolerance, 2);
    CHECK(reduce::totalWrittenOrder(beam, p) == 21);
    // The same matrix: the form multiplies back (to the doubles of its SVD factors).
    exmap point;
    for (const auto& q : a29.parameters()) point[q.symbol] = q.nominal;
    const double expected = ex_to<numeric>(m(0, 0).subs(point).evalf()).to_double();
    CHECK(ex_to<numeric>(reduce::formMatrix(beam)(0, 0).subs(point).evalf()).to_double() ==
          Approx(expected).epsilon(1e-12));
    for (int width = 2; width <= 4; ++width)
        CHECK(reduce::totalWrittenOrder(reduce::enhancedTreeDecomposition(m, p, cas::kSvdTolerance, width), p) <= 23);
}

namespace {
reduce::Rewritten exhaustiveEtd(const cas::Model& model) {
    reduce::PassOptions options;
    options.parameters = model.symbols();
    options.exhaustive = true;
    return reduce::etd(model.matrix(), options);
}
}  // namespace

TEST_CASE("ETD --exhaustive: every step at every node, cut by the lower bound, never above greedy or beam",
          "[reduce][etd]") {
    struct Case {
        const char* example;
        long greedy, exhaustive;
    };
    // Written orders: a29 23 -> 21 (the beam's 21 too), the missile 10 -> 9, the generic model 96 -> 94.
    for (const Case& c : {Case{"hecker_rcam_a29", 23, 21}, Case{"belcastro_missile", 10, 9},
                          Case{"belcastro_generic", 96, 94}, Case{"marcos_lht_ex3", 8, 8}}) {
        INFO(c.example);
        const cas::Model model = test::example(c.example);
        const auto& p = model.symbols();
        const reduce::Rewritten r = exhaustiveEtd(model);
        CHECK(reduce::totalWrittenOrder(reduce::enhancedTreeDecomposition(model.matrix(), p), p) == c.greedy);
        CHECK(reduce::totalWrittenOrder(r.form, p) == c.exhaustive);
        CHECK(r.choices.exhaustive.ran);
        CHECK(r.choices.exhaustive.complete);  // within the node limit
        CHECK(r.choices.exhaustive.nodes > 0);
        CHECK(r.choices.exhaustive.cut > 0);
        for (int width = 2; width <= 3; ++width)
            CHECK(reduce::totalWrittenOrder(r.form, p) <=
                  reduce::totalWrittenOrder(
                      reduce::enhancedTreeDecomposition(model.matrix(), p, cas::kSvdTolerance, width), p));
        represents(r.form, model.matrix(), p);
    }
}

TEST_CASE("ETD --exhaustive: a small matrix, and the node limit", "[reduce][etd]") {
    // The exhaustive order is at most the greedy one, and the node limit makes the search say it is
    // incomplete (the greedy step beyond it still gives the matrix).
    Vars v;
    const matrix g{{v.d1 * v.d2 + v.d1 * v.d3, v.d1 * v.d2}, {v.d2 * v.d3, v.d1 * v.d2 * v.d3}};
    reduce::DecompositionOptions options;
    options.exhaustive = true;
    reduce::ExhaustiveSummary summary;
    options.statistics = &summary;
    const reduce::Form f = reduce::decomposeMatrix(g, v.all, options);
    represents(f, g, v.all);
    CHECK(summary.complete);
    CHECK(reduce::totalWrittenOrder(f, v.all) <=
          reduce::totalWrittenOrder(reduce::enhancedTreeDecomposition(g, v.all), v.all));
    reduce::ExhaustiveSummary limited;
    options.statistics = &limited;
    options.nodeLimit = 1;
    const reduce::Form g1 = reduce::decomposeMatrix(g, v.all, options);
    represents(g1, g, v.all);
    CHECK_FALSE(limited.complete);
    CHECK(limited.nodes == 1);
}
