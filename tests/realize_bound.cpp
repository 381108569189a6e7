#include <catch2/catch.hpp>

#include "realize/check/bound.hpp"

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
