// The expression memo (cas/memo.hpp) and the cached functions that use it.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/laurent.hpp"
#include "lfrc/cas/memo.hpp"

using namespace lfrc;

TEST_CASE("memo: computed once per expression, equal expressions share it, a throw caches nothing", "[cas][memo]") {
    const GiNaC::symbol x("x"), y("y");
    cas::ExpressionMemo<int> memo(2);
    int computed = 0;
    auto count = [&] { return ++computed; };
    CHECK(memo.get(x + y, count) == 1);
    CHECK(memo.get(y + x, count) == 1);  // the same expression
    CHECK(memo.get(x * y, count) == 2);
    CHECK(computed == 2);
    CHECK_THROWS_AS(memo.get(x - y, [&]() -> int { throw std::runtime_error("no value"); }), std::runtime_error);
    CHECK(memo.get(x - y, count) == 3);  // full (capacity 2): computed, not kept
    CHECK(memo.get(x - y, count) == 4);
    CHECK(memo.get(x + y, count) == 1);
}

TEST_CASE("memo: the cached factor() and fractions are GiNaC's", "[cas][memo]") {
    const GiNaC::symbol x("x"), y("y");
    const GiNaC::ex p = GiNaC::expand((x + 1) * (x - y) * (x - y));
    for (int k = 0; k < 2; ++k) CHECK((cas::factored(p) - GiNaC::factor(p)).expand().is_zero());
    // The fraction depends on the parameters: in {x} alone 1/y is a coefficient.
    const GiNaC::ex e = x / y + 1 / (x + 1);
    const cas::Fraction both = cas::laurentOrFraction(e, {x, y}), xOnly = cas::laurentOrFraction(e, {x});
    CHECK((both.numerator / both.denominator - e).normal().is_zero());
    CHECK((xOnly.numerator / xOnly.denominator - e).normal().is_zero());
    CHECK(cas::laurentOrFraction(x + 1 / y, {x, y}).denominator == 1);  // Laurent in x and y
    CHECK(cas::laurentOrFraction(x + 1 / y, {x, y}).denominator == 1);  // the cached value
}
