// The single-element conversions of section 3.3: known rewritten forms, exact equality with the
// original (GiNaC, not sampling), and the published orders.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <set>
#include "tests/support.hpp"

#include "lfrc/cas/model.hpp"
#include "lfrc/reduce/confrac.hpp"
#include "lfrc/reduce/horner.hpp"
#include "lfrc/reduce/parfrac.hpp"
#include "lfrc/reduce/scalar.hpp"

using namespace GiNaC;
using namespace lfrc;
using namespace lfrc::realize;

namespace {
using test::Vars;
long order(const ex& e, const std::vector<symbol>& p) { return reduce::totalWrittenOrder(e, p); }
bool equal(const ex& a, const ex& b) { return (a - b).normal().is_zero(); }
}  // namespace

namespace {
// The entry rewrites of the three scalar passes [Hecker, §3.3].
std::vector<std::pair<std::string, reduce::EntryRewrite>> entryRewrites() {
    return {{"horner", reduce::hornerEntry},
            {"parfrac", reduce::partialFractionEntry},
            {"confrac", [](const ex& e, const reduce::Ordering& o) { return reduce::continuedFractionEntry(e, o); }}};
}
}  // namespace

TEST_CASE("Horner: Example 3.4, the two orderings give 5 and 6", "[reduce][horner]") {
    Vars v;
    ex g = pow(v.d1, 3) + pow(v.d1, 2) + pow(v.d1, 2) * v.d2 + v.d1 + v.d2;
    ex first = reduce::hornerEntry(g, {v.d1, v.d2});
    ex second = reduce::hornerEntry(g, {v.d2, v.d1});
    CHECK(equal(first, g));
    CHECK(equal(second, g));
    CHECK(order(first, v.all) == 5);   // (3.7): d2 + (1 + (d2 + 1 + d1) d1) d1
    CHECK(order(second, v.all) == 6);  // (3.6): (1 + (1 + d1) d1) d1 + (d1^2 + 1) d2
    // Univariate: n(n+1)/2 becomes n.
    CHECK(order(reduce::hornerEntry(1 + v.d1 + pow(v.d1, 2) + pow(v.d1, 5), {v.d1}), v.all) == 5);
}

TEST_CASE("Horner: negative powers like positive ones; factored numerator and denominator", "[reduce][horner]") {
    Vars v;
    ex laurent = 3 / pow(v.d1, 3) + 2 / v.d1 + v.d2 / pow(v.d1, 2) + v.d1;
    ex h = reduce::hornerEntry(laurent, {v.d1, v.d2});
    CHECK(equal(h, laurent));
    CHECK(order(h, v.all) == 3 + 1 + 1);
    // Example 3.5: nested Horner forms of numerator and denominator, 11.
    ex n = 2 * pow(v.d1, 2) - 7 * v.d1 - 3 * v.d2 + v.d2 * pow(v.d1, 2) + pow(v.d2, 2) * v.d1 - pow(v.d2, 2) + 3;
    ex d = pow(v.d1, 3) + v.d2 * pow(v.d1, 2) - 4 * pow(v.d1, 2) - 4 * v.d1 * v.d2 + 3 * v.d1 + 3 * v.d2;
    for (const auto& ordering : {reduce::Ordering{v.d1, v.d2}, reduce::Ordering{v.d2, v.d1}}) {
        ex h35 = reduce::hornerEntry(n / d, ordering);
        CHECK(equal(h35, n / d));
        CHECK(order(h35, v.all) == 11);
    }
}

TEST_CASE("partial fractions: Example 3.5 gives 5 for both orderings", "[reduce][parfrac]") {
    Vars v;
    ex g = 1 / (v.d1 - 1) + v.d2 / (v.d1 - 3) + 1 / (v.d1 + v.d2);
    ex written = g.normal();
    for (const auto& ordering : {reduce::Ordering{v.d1, v.d2}, reduce::Ordering{v.d2, v.d1}}) {
        ex p = reduce::partialFractionEntry(written, ordering);
        CHECK(equal(p, g));
        CHECK(order(p, v.all) == 5);
    }
    // Repeated factors are nested: 1/(d1-1)^3 + 1/(d1-1) counts (d1-1) three times.
    ex repeated = (1 / pow(v.d1 - 1, 3) + 1 / (v.d1 - 1)).normal();
    ex r = reduce::partialFractionEntry(repeated, {v.d1});
    CHECK(equal(r, repeated));
    CHECK(order(r, v.all) == 3);
    // An irreducible quadratic stays whole.
    ex quadratic = ((v.d1 + 2) / ((pow(v.d1, 2) + 1) * (v.d1 - 2))).normal();
    ex q = reduce::partialFractionEntry(quadratic, {v.d1});
    CHECK(equal(q, quadratic));
    CHECK(order(q, v.all) == 2 + 1 + 1);  // (a d1 + b)/(d1^2 + 1) + c/(d1 - 2)
}

TEST_CASE("continued fraction: Example 3.6 gives 4", "[reduce][confrac]") {
    Vars v;
    ex g = (8 * pow(v.d1, 2) - 8 * v.d1 + 2 * v.d3 + 2 * v.d1 * v.d2 - v.d2 + 2) /
           (4 * pow(v.d1, 2) - 4 * v.d1 + v.d3 + 1);
    ex c = reduce::continuedFractionEntry(g, {v.d1, v.d2, v.d3});
    CHECK(equal(c, g));
    CHECK(order(c, v.all) == 4);
    CHECK(order(reduce::partialFractionEntry(g, {v.d1, v.d2, v.d3}), v.all) == 6);
    // Univariate rational: the continued fraction is minimal (degree of the denominator).
    ex u = (pow(v.d1, 3) + 2 * v.d1 + 1) / (pow(v.d1, 2) + 3);
    ex cu = reduce::continuedFractionEntry(u, {v.d1});
    CHECK(equal(cu, u));
    CHECK(order(cu, v.all) == 3);
}

TEST_CASE("a pass never makes an entry worse, and keeps constants and zeros", "[reduce][scalar]") {
    Vars v;
    matrix m(1, 4);
    m(0, 0) = 0;
    m(0, 1) = numeric(3, 7);
    m(0, 2) = pow(v.d1 + v.d2, 5);  // as written (5 + 5) beats any expanded form
    m(0, 3) = v.d1 * v.d2;
    reduce::PassOptions options;
    options.parameters = v.all;
    options.ordering = {v.d1, v.d2};
    for (const auto& [method, rewrite] : entryRewrites()) {
        INFO(method);
        matrix out = reduce::formMatrix(reduce::scalarPass(m, rewrite, options).form);
        for (unsigned j = 0; j < 4; ++j) CHECK(equal(out(0, j), m(0, j)));
        CHECK(order(out(0, 2), v.all) == 10);
        CHECK(order(out(0, 3), v.all) == 2);
    }
}

TEST_CASE("a parameter that appears only with negative powers", "[reduce][scalar]") {
    Vars v;
    ex g = 1 / pow(v.d1, 2) + v.d2 / v.d1;
    for (const auto& [method, rewrite] : entryRewrites()) {
        INFO(method);
        ex r = rewrite(g, {v.d1, v.d2});
        CHECK(equal(r, g));
        CHECK(order(r, v.all) == 3);  // d1^-1 (d2 + d1^-1)
    }
}

TEST_CASE("confrac: a Euclid step whose remainder vanishes in the box is not taken", "[reduce][confrac]") {
    const symbol x("x");
    // (x^3 + 2)/(x^2 + 1) = x + 1/((x^2 + 1)/(2 - x)): the nested denominator 2 - x vanishes at 2.
    const ex g = (pow(x, 3) + 2) / (pow(x, 2) + 1);
    const ex unchecked = reduce::continuedFractionEntry(g, {x});
    CHECK(equal(unchecked, g));
    CHECK_THROWS(unchecked.subs(x == 2));  // the form (and its LFR) is singular where g is 2
    const cas::Box box{{x}, {0}, {3}};
    const ex checked = reduce::continuedFractionEntry(g, {x}, box);
    CHECK(equal(checked, g));
    CHECK(checked.subs(x == 2) == 2);
    // In a box without the zero the continued fraction stays.
    CHECK(reduce::continuedFractionEntry(g, {x}, cas::Box{{x}, {-1}, {1}}) == unchecked);
}

TEST_CASE("permutations that lead with every item first: each once, rank 0 the items themselves",
          "[reduce][scalar][search]") {
    const symbol a("a"), b("b"), c("c"), d("d");
    const reduce::Ordering items{a, b, c, d};
    std::set<std::string> seen;
    for (long rank = 0; rank < reduce::factorial(items.size()); ++rank) {
        const reduce::Ordering p = reduce::nthPermutationLeadingFirst(items, rank);
        std::string word;
        for (const auto& s : p) word += s.get_name();
        seen.insert(word);
        if (rank < 4) CHECK(p.front() == items[rank]);  // the first k ranks lead with each item
    }
    CHECK(seen.size() == 24);
    CHECK(reduce::nthPermutationLeadingFirst(items, 0) == items);
}

TEST_CASE("a search space cut to a budget: per group its mandatory candidates and the next N, winners mapped back",
          "[reduce][search]") {
    // Three groups of 5, 1 and 4 candidates; the score of candidate t is 100 - t (the last one wins).
    const std::vector<long> start{0, 5, 6, 10};
    reduce::SearchSpace space;
    space.candidates = 10;
    space.groups = 3;
    space.mandatory = 0;
    space.groupOf = [start](long t) {
        return static_cast<std::size_t>(std::upper_bound(start.begin(), start.end(), t) - start.begin() - 1);
    };
    space.score = [](long t) { return 100 - t; };
    std::vector<long> assembled;
    space.assemble = [&assembled](const reduce::Winners& won) {
        assembled = won.best;
        return reduce::Rewritten{};
    };
    const reduce::SearchSpace cut = reduce::budgeted(space, 2);
    CHECK(cut.candidates == 5);  // 0, 1 | 5 | 6, 7
    std::vector<long> scores;
    for (long k = 0; k < cut.candidates; ++k) scores.push_back(cut.score(k));
    CHECK(scores == std::vector<long>{100, 99, 95, 94, 93});
    CHECK(cut.groupOf(2) == 1);
    CHECK(cut.groupOf(4) == 2);
    reduce::searchInProcess(space, std::chrono::steady_clock::time_point::max(), 2);
    CHECK(assembled == std::vector<long>{1, 5, 7});  // the budget's winners, as whole-space candidates
    // One group: its mandatory candidates, then N more; no budget: the space itself.
    space.groups = 1;
    space.groupOf = [](long) { return std::size_t{0}; };
    space.mandatory = 3;
    CHECK(reduce::budgeted(space, 2).candidates == 5);
    CHECK(reduce::budgeted(space, 0).candidates == 10);
    CHECK(reduce::budgeted(space, 7).candidates == 10);
}

TEST_CASE("the order floor of an entry and of a matrix: no LFR is smaller, and an entry at it is kept as written",
          "[reduce][scalar]") {
    Vars v;
    // Per parameter: the degree of a polynomial, the highest plus the lowest reciprocal power of a
    // Laurent polynomial, the larger of numerator and denominator degree of a fraction.
    CHECK(reduce::entryOrderFloors(pow(v.d1, 3) * v.d2 + v.d2, v.all) == std::vector<long>{3, 1, 0});
    CHECK(reduce::entryOrderFloors(v.d1 + 1 / pow(v.d1, 2), v.all) == std::vector<long>{3, 0, 0});
    CHECK(reduce::entryOrderFloors(v.d1 / (pow(v.d1, 2) + v.d2 + 1), v.all) == std::vector<long>{2, 1, 0});
    // A fraction is judged in lowest terms: (d1^2 - 1)/(d1 - 1) is d1 + 1.
    CHECK(reduce::entryOrderFloor((pow(v.d1, 2) - 1) / (v.d1 - 1), v.all) == 1);
    matrix m{{pow(v.d1, 2), v.d2}, {v.d1 * v.d2, pow(v.d2, 3)}};
    CHECK(reduce::matrixOrderFloor(m, v.all) == 2 + 3);
    // (d1 + d2)^30 + 1 is at its floor as written (60): every pass keeps it (GiNaC's factor() of its
    // expansion took 41 s), and so does a try-hard search, with one candidate for it.
    const ex written = pow(v.d1 + v.d2, 30) + 1;
    for (const auto& [name, rewrite] : entryRewrites()) {
        INFO(name);
        reduce::PassOptions options;
        options.parameters = v.all;
        const reduce::Rewritten out = reduce::scalarPass(matrix{{written}}, rewrite, options);
        CHECK(out.form.entries.op(0).is_equal(written));
        CHECK(reduce::orderingSearch(matrix{{written}}, rewrite, options).candidates == 1);
    }
    // Below the floor's reach the rewrite still runs: x^3 + x^2 + x (written 6) becomes 3.
    reduce::PassOptions options;
    options.parameters = v.all;
    const ex cubic = pow(v.d1, 3) + pow(v.d1, 2) + v.d1;
    CHECK(order(reduce::scalarPass(matrix{{cubic}}, reduce::hornerEntry, options).form.entries.op(0), v.all) == 3);
}
