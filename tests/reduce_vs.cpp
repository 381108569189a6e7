// Variable splitting (section 3.5): factorizations, condensation, splits.
#include <catch2/catch.hpp>
#include <set>

#include "tests/support.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/reduce/etd.hpp"
#include "lfrc/reduce/internal/terms.hpp"
#include "lfrc/reduce/morton.hpp"
#include "lfrc/reduce/vs.hpp"

using namespace GiNaC;
using namespace lfrc;
using namespace lfrc::realize;

namespace {
using test::Vars;
reduce::Form split(const matrix& m, const std::string& text, const std::vector<symbol>& p) {
    return reduce::variableSplitting(m, reduce::parseSplit(text, p), p);
}
double at(const reduce::Form& f, const std::vector<symbol>& p, unsigned i, unsigned j) {
    exmap point;
    for (std::size_t k = 0; k < p.size(); ++k) point[p[k]] = numeric(2 + k, 5);
    return ex_to<numeric>(reduce::formMatrix(f)(i, j).subs(point).evalf()).to_double();
}
double at(const matrix& m, const std::vector<symbol>& p, unsigned i, unsigned j) {
    exmap point;
    for (std::size_t k = 0; k < p.size(); ++k) point[p[k]] = numeric(2 + k, 5);
    return ex_to<numeric>(m(i, j).subs(point).evalf()).to_double();
}
}  // namespace

TEST_CASE("Example 3.9: [d1 1] ([1;1] d2 + [1;0]) has order 2", "[reduce][vs]") {
    Vars v;
    matrix g{{v.d1 + v.d1 * v.d2 + v.d2}};
    const std::vector<symbol> two{v.d1, v.d2};
    auto f = split(g, "d1/d2", two);
    CHECK(reduce::totalWrittenOrder(f, two) == 2);
    CHECK(at(f, two, 0, 0) == Approx(at(g, two, 0, 0)));
}

TEST_CASE("Example 3.10: condensation gives the minimal order 3", "[reduce][vs]") {
    Vars v;
    matrix g{{2 * v.d1 * v.d2 + 2 * v.d2, v.d1 * v.d2 + v.d1 * v.d3 + v.d2}};
    auto f = split(g, "d1/d2,d3", v.all);
    CHECK(reduce::totalWrittenOrder(f, v.all) == 3);
    for (unsigned j = 0; j < 2; ++j) CHECK(at(f, v.all, 0, j) == Approx(at(g, v.all, 0, j)));
}

TEST_CASE("matrix case: rows whose U parts are proportional are condensed (Algorithm 4)", "[reduce][vs]") {
    Vars v;
    // Both rows have the same u-factor [d2, d3] up to constants: V = [d1; 3 d1^-1 + 2] in one column.
    matrix g{{v.d1 * v.d2, v.d1 * v.d3}, {3 * v.d2 / v.d1 + 2 * v.d2, 3 * v.d3 / v.d1 + 2 * v.d3}};
    auto f = split(g, "d1/d2,d3", v.all);
    CHECK(reduce::totalWrittenOrder(f, v.all) <= 4);
    for (unsigned i = 0; i < 2; ++i)
        for (unsigned j = 0; j < 2; ++j) CHECK(at(f, v.all, i, j) == Approx(at(g, v.all, i, j)));
}

TEST_CASE("splits: parsing, reciprocals, enumeration without mirror images", "[reduce][vs]") {
    Vars v;
    auto s = reduce::parseSplit("d1,d2^-/d2,d3", v.all);
    CHECK(s.factor == std::vector<unsigned>{0, 0, 1, 0, 1, 1});
    CHECK(reduce::describeSplit(s, v.all) == "d1,d2^-/d2,d3");
    CHECK_THROWS_AS(reduce::parseSplit("d1/d2", v.all), Error);       // d3 on neither side
    CHECK_THROWS_AS(reduce::parseSplit("d1,q/d2,d3", v.all), Error);  // unknown name
    CHECK(reduce::allSplits(3, false).size() == 4);
    CHECK(reduce::allSplits(3, true).size() == 32);
}

TEST_CASE("splits: variables that do not occur are not searched", "[reduce][vs]") {
    Vars v;
    // d1 and d2 occur, d3 and every reciprocal but d2's do not.
    const GiNaC::matrix m{{v.d1 + 1 / v.d2, v.d2 * v.d1}};
    const std::vector<bool> occurring = reduce::occurringVariables(m, v.all);
    CHECK(occurring == std::vector<bool>{true, false, true, true, false, false});
    const reduce::SplitSet pruned(3, true, occurring);
    CHECK(pruned.size() == 4);  // 2^(3 - 1): the three occurring variables, up to mirror images
    CHECK(pruned.unprunedSize() == 32);
    std::set<std::vector<unsigned>> seen;
    for (unsigned long long k = 0; k < pruned.size(); ++k) {
        const reduce::Split s = pruned[k];
        CHECK(s.factor[1] == 0);  // d1^-1, d3 and d3^-1 stay on the v side
        CHECK(s.factor[4] == 0);
        CHECK(s.factor[5] == 0);
        CHECK(s.factor[3] == 0);  // the last occurring variable (d2^-1) too: no mirror images
        seen.insert(s.factor);
    }
    CHECK(seen.size() == 4);
    // The rational entry's parameters occur through its fraction, with positive powers only.
    CHECK(reduce::occurringVariables(GiNaC::matrix{{1 / (1 + v.d1 * v.d3)}}, v.all) ==
          std::vector<bool>{true, false, false, false, true, false});
}

TEST_CASE("chains: G = F0(d1) F1(d2) F2(d3), parsed, described, multiplied back", "[reduce][vs]") {
    Vars v;
    auto s = reduce::parseSplit("d3/d1,d2^-/d2", v.all);
    CHECK(s.factor == std::vector<unsigned>{1, 1, 2, 1, 0, 0});
    CHECK(s.factors() == 3);
    CHECK(reduce::describeSplit(s, v.all) == "d3/d1,d2^-/d2");
    CHECK_THROWS_AS(reduce::parseSplit("d1/d2/", v.all), Error);
    // d1 (d2 + d3) + d2 d3 + 1: every chain multiplies back to the entry, and one of them reaches the
    // 3 occurrences a product of affine factors needs.
    const matrix g{{v.d1 * v.d2 + v.d1 * v.d3 + v.d2 * v.d3 + 1}};
    const reduce::SplitSet set(3, false, {}, false, true);
    CHECK(set.chainCount() == 6);  // the ordered partitions of three parameters into three factors
    long lowest = 100;
    for (unsigned long long k = set.size() - set.chainCount(); k < set.size(); ++k) {
        const reduce::Split chain = set[k];
        CHECK(chain.factors() == 3);
        const reduce::Form f = reduce::variableSplitting(g, chain, v.all);
        CHECK(at(f, v.all, 0, 0) == Approx(at(g, v.all, 0, 0)));
        lowest = std::min(lowest, reduce::totalWrittenOrder(f, v.all));
    }
    CHECK(lowest <= 4);
    // More than kMaxChainParameters parameters: no chains (their number grows like n! / 2 ln(2)^(n+1)).
    const reduce::SplitSet wide(reduce::kMaxChainParameters + 1, false, {}, false, true);
    CHECK(wide.chainCount() == 0);
}

TEST_CASE("element-wise splitting: each entry its own split, the matrix multiplied back", "[reduce][vs]") {
    Vars v;
    // Entry (1,1) splits d1 / d2, entry (1,2) d3 / d1: no one split suits both.
    const matrix g{{v.d1 * v.d2 + v.d1 + v.d2, v.d3 * v.d1 + 2 * v.d3 + v.d1}};
    reduce::PassOptions options;
    options.parameters = v.all;
    const reduce::Rewritten r = reduce::vsElementwise(g, options);
    CHECK(r.choices.split == "each entry its own");
    CHECK(reduce::totalWrittenOrder(r.form, v.all) == 4);  // Example 3.9 twice: order 2 each
    for (unsigned j = 0; j < 2; ++j) CHECK(at(r.form, v.all, 0, j) == Approx(at(g, v.all, 0, j)));
    const reduce::SearchSpace space = reduce::vsElementwiseSearch(g, options);
    CHECK(space.groups == 2);
    CHECK_FALSE(space.scoresAreOrders);
}

TEST_CASE("many parameters: the co-occurrence's maximum cut is the split of a product", "[reduce][vs]") {
    // (d1 + d2 + ... + d6)(d7 + ... + d12): every term meets a left and a right parameter.
    std::vector<symbol> p;
    for (int i = 1; i <= 12; ++i) p.emplace_back("d" + std::to_string(i));
    ex left = 0, right = 0;
    for (int i = 0; i < 6; ++i) left += p[i], right += p[6 + i];
    const matrix g{{(left * right).expand()}};
    const reduce::SplitSet set(12, false, reduce::occurringVariables(g, p));
    CHECK_FALSE(set.enumerated());  // 2^11 splits
    const Eigen::MatrixXd w = reduce::coOccurrence(g, p, set);
    CHECK(w(0, 6) == 1);
    CHECK(w(0, 1) == 0);
    const std::vector<bool> cut = reduce::maximumCut(w);
    for (int i = 0; i < 12; ++i) CHECK(cut[i] == (i >= 6));
    // vs_etd finds it without enumerating: order 12 (expanded, 36 products: order 72).
    reduce::PassOptions options;
    options.parameters = p;
    const reduce::Rewritten r = reduce::vsEtd(g, options);
    CHECK(reduce::totalWrittenOrder(r.form, p) == 12);
    CHECK(r.choices.split == "d1,d2,d3,d4,d5,d6/d7,d8,d9,d10,d11,d12");
    CHECK_THAT(r.choices.splitSearch, Catch::Contains("guided"));
    CHECK(r.choices.splitsSearched <= 2 + 2 * 12);
    CHECK(at(r.form, p, 0, 0) == Approx(at(g, p, 0, 0)));
    // The lower bound given, the search stops at the first split that reaches it.
    options.lowerBound = [] { return 12L; };
    const reduce::Rewritten floored = reduce::vsEtd(g, options);
    CHECK(floored.choices.splitsSearched == 2);  // everything on one side, then the maximum cut
    CHECK_THAT(floored.choices.splitSearch, Catch::Contains("stopped at the lower bound 12"));
}

TEST_CASE("many parameters: the guided split search is a local search of single moves", "[reduce][vs]") {
    // A score with one best split: the number of groups off the pattern 0 1 1 0 1 ..., plus 1.
    const reduce::SplitSet set(20, false);
    std::vector<bool> target(20);
    for (int g = 0; g < 20; ++g) target[g] = (g * 7) % 3 == 1;
    long calls = 0;
    auto score = [&](const std::vector<bool>& sides) {
        ++calls;
        long off = 1;
        for (int g = 0; g < 20; ++g) off += sides[g] != target[g];
        return off;
    };
    Eigen::MatrixXd w = Eigen::MatrixXd::Ones(20, 20) - Eigen::MatrixXd::Identity(20, 20);
    const auto far = std::chrono::steady_clock::time_point::max();
    const reduce::GuidedSplit found = reduce::guidedSplit(set, w, score, -1, far);
    CHECK(found.sides == target);
    CHECK(found.score == 1);
    CHECK(found.scored == calls);
    CHECK(calls <= 2 + 3 * 20);  // polynomial: seeds and passes of single moves, not 2^19
    CHECK_FALSE(found.cut);
    // At the floor it stops there.
    const reduce::GuidedSplit floored = reduce::guidedSplit(set, w, score, 5, far);
    CHECK(floored.atFloor);
    CHECK(floored.score == 5);
    // A deadline passed: the first split only.
    const reduce::GuidedSplit late = reduce::guidedSplit(set, w, score, -1, std::chrono::steady_clock::now());
    CHECK(late.scored == 1);
    CHECK(late.cut);
}
