#include <catch2/catch.hpp>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/parser.hpp"
#include "lfrc/cas/suggest.hpp"

using namespace GiNaC;
using lfrc::cas::parseExpression;
namespace cas = lfrc::cas;

namespace {
struct Names {
    symbol x{"x"}, y{"y"}, I{"I"}, Pi{"Pi"}, beta{"beta"}, E{"E"};
    lfrc::cas::NameTable table{{"x", x}, {"y", y}, {"I", I}, {"Pi", Pi}, {"beta", beta}, {"E", E}};
    ex operator()(const std::string& s) const { return parseExpression(s, table); }
};

std::size_t errorColumn(const Names& p, const std::string& s) {
    try {
        p(s);
    } catch (const lfrc::ParseError& e) {
        return e.column();
    }
    return 0;
}
}  // namespace

TEST_CASE("decimal literals are the exact rationals they spell", "[cas][parser]") {
    Names p;
    CHECK(p("0.061601") == numeric(61601, 1000000));
    CHECK(p("1.5e-3") == numeric(3, 2000));
    CHECK(p("2.05") == numeric(41, 20));
    CHECK(p(".5") == numeric(1, 2));
    CHECK(p("12E2") == numeric(1200));
    CHECK(is_a<numeric>(p("9.81")));
    CHECK(ex_to<numeric>(p("9.81")).is_rational());
}

TEST_CASE("the reader avoids GiNaC's parser traps", "[cas][parser]") {
    Names p;
    CHECK((p("x^-2*y") - pow(p.x, -2) * p.y).is_zero());
    CHECK((p("x^-1+y") - (1 / p.x + p.y)).is_zero());
    CHECK((p("-x^2") + pow(p.x, 2)).is_zero());
    CHECK((p("I^2") - pow(p.I, 2)).is_zero());  // a parameter named I, not the imaginary unit
    CHECK((p("Pi*E*beta") - p.Pi * p.E * p.beta).is_zero());
    CHECK((p("(x^2)^3") - pow(p.x, 6)).is_zero());
    CHECK((p("x^(2*3)") - pow(p.x, 6)).is_zero());
    CHECK((p("2^-1") - numeric(1, 2)).is_zero());
    CHECK_THROWS_AS(p("x^2^3"), lfrc::ParseError);
    CHECK_THROWS_WITH(p("beta(x,2)"), Catch::Contains("function call 'beta(x,2)'"));
    CHECK_THROWS_WITH(p("sin(x)"), Catch::Contains("not rational"));
}

TEST_CASE("bad expressions are refused with the column of the fault", "[cas][parser]") {
    Names p;
    CHECK(errorColumn(p, "x + foo") == 5);
    CHECK(errorColumn(p, "x^(1/2)") == 3);
    CHECK(errorColumn(p, "2^x") == 3);
    CHECK(errorColumn(p, "x^100000000") == 3);
    CHECK(errorColumn(p, "x*(y+") == 6);
    CHECK(errorColumn(p, "") == 1);
    CHECK(errorColumn(p, "x y") == 3);
    CHECK(errorColumn(p, "1/(x-x)") == 3);
    CHECK(errorColumn(p, "0^-1") == 2);
    CHECK(errorColumn(p, "3..4") == 1);
    CHECK(errorColumn(p, "((x+1)^1000)^1000") == 1);
    CHECK(errorColumn(p, "1e99999999") == 1);
    CHECK_THROWS_WITH(p("x + foo"), Catch::Contains("unknown name 'foo'"));
    CHECK_THROWS_WITH(p("x^(1/2)"), Catch::Contains("not an integer"));
}

TEST_CASE("structure is kept as written", "[cas][parser]") {
    Names p;
    ex e = p("(x+y)^5*(x-y)^5");
    CHECK(is_a<mul>(e));  // not expanded
    for (const auto& factor : e) CHECK_FALSE(is_a<add>(factor));
}

TEST_CASE("suggestions: the closest known name, a prefix first, none when far", "[cas][parser]") {
    CHECK(cas::editDistance("kitten", "sitting") == 3);
    CHECK(cas::editDistance("", "abc") == 3);
    CHECK(cas::closestName("nom", {"name", "nominal", "min"}) == std::string("nominal"));  // a prefix
    CHECK(cas::closestName("mni", {"name", "nominal", "min"}) == std::string("min"));
    CHECK_FALSE(cas::closestName("zzzzzz", {"name", "min"}, 2).has_value());
    CHECK(cas::didYouMean("--metod", {"--method", "--order"}) == " (did you mean '--method'?)");
    CHECK(cas::didYouMean("q", {"d", "x"}).empty());  // one letter: any other is one edit away
    CHECK(cas::didYouMean("xyz", {"x"}).empty());
    CHECK(cas::didYouMean("xx", {"x", "y"}) == " (did you mean 'x'?)");
}
