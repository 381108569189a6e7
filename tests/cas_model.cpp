#include <catch2/catch.hpp>
#include <cmath>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/laurent.hpp"
#include "lfrc/cas/model.hpp"
#include "tests/support.hpp"

using namespace GiNaC;
using namespace lfrc::cas;

namespace {
std::string example(const std::string& name) { return lfrc::test::examplePath(name); }
long total(const std::vector<long>& v) {
    long t = 0;
    for (long x : v) t += x;
    return t;
}
}  // namespace

TEST_CASE("every benchmark model reads", "[cas][model]") {
    for (const char* name : {"belcastro_generic",
                             "belcastro_missile",
                             "hecker_bound_diag",
                             "hecker_ex2_2",
                             "hecker_ex2_3",
                             "hecker_ex3_10",
                             "hecker_ex3_11",
                             "hecker_ex3_4",
                             "hecker_ex3_5",
                             "hecker_ex3_6",
                             "hecker_ex3_7",
                             "hecker_ex3_9",
                             "hecker_rcam_a29",
                             "hecker_roll_descriptor",
                             "hecker_single_track_descriptor",
                             "hecker_single_track_std",
                             "marcos_aoa",
                             "marcos_lht_ex1",
                             "marcos_lht_ex2",
                             "marcos_lht_ex3"}) {
        INFO(name);
        CHECK_NOTHROW(readModelFile(example(name)));
    }
}

TEST_CASE("a29: exact ranges, definitions and the order metric 69 {12,30,18,9}", "[cas][model]") {
    Model m = readModelFile(example("hecker_rcam_a29"));
    REQUIRE(m.parameters().size() == 4);
    CHECK(m.parameters()[2].max == numeric(41, 20));  // 2.05, exactly
    CHECK(m.parameters()[3].nominal == numeric(139, 200));
    CHECK(m.classify(m.matrix()(0, 0)) == EntryKind::Laurent);
    auto order = orderMetric(m.matrix(), m.symbols());
    CHECK(order == std::vector<long>{12, 30, 18, 9});
}

TEST_CASE("entries are classified", "[cas][model]") {
    Model m("t");
    m.addParameter("a");
    m.addParameter("b", 1, 2);
    m.setMatrix({{"3/4", "a*b + 1", "a/b^2 + b", "1/(a + b)"}});
    CHECK(m.classify(m.matrix()(0, 0)) == EntryKind::Constant);
    CHECK(m.classify(m.matrix()(0, 1)) == EntryKind::Polynomial);
    CHECK(m.classify(m.matrix()(0, 2)) == EntryKind::Laurent);
    CHECK(m.classify(m.matrix()(0, 3)) == EntryKind::Rational);
    CHECK(orderMetric(m.matrix()(0, 2), m.symbols()) == std::vector<long>{1, 3});
    CHECK(orderMetric(m.matrix()(0, 3), m.symbols()) == std::vector<long>{1, 1});
}

TEST_CASE("published direct orders of the examples", "[cas][model]") {
    Model ex35 = readModelFile(example("hecker_ex3_5"));
    CHECK(total(orderMetric(ex35.matrix(), ex35.symbols())) == 24);
    Model ex36 = readModelFile(example("hecker_ex3_6"));
    CHECK(total(orderMetric(ex36.matrix(), ex36.symbols())) == 11);
    Model ex34 = readModelFile(example("hecker_ex3_4"));
    CHECK(total(orderMetric(ex34.matrix(), ex34.symbols())) == 10);
}

TEST_CASE("names that collide with built-ins are ordinary parameters", "[cas][model]") {
    Model m("builtins");
    for (const char* name : {"beta", "gamma", "E", "I", "Pi", "S", "Int"}) m.addParameter(name);
    m.setMatrix({{"beta*gamma + E + I^2 + Pi + S*Int"}});
    CHECK(orderMetric(m.matrix(), m.symbols()) == std::vector<long>{1, 1, 1, 2, 1, 1, 1});
}

TEST_CASE("model files with errors say where and why", "[cas][model]") {
    auto fails = [](const std::string& json, const std::string& expected) {
        INFO(json);
        CHECK_THROWS_WITH(readModelText(json, "m.json"), Catch::Contains(expected) && Catch::StartsWith("m.json"));
    };
    fails("{\"parameters\": [\"d\"], \"matrix\": [[\"d\"]", "invalid JSON");
    fails("{\"parameters\": [{\"name\": \"d\", \"max\": 1}], \"matrix\": [[\"d\"]]}", "'min' is missing");
    fails("{\"parameters\": [{\"name\": \"d\", \"min\": \"low\", \"max\": 1}], \"matrix\": [[\"d\"]]}",
          "unknown name 'low'");
    fails("{\"parameters\": [{\"name\": \"d\", \"min\": [1], \"max\": 1}], \"matrix\": [[\"d\"]]}", "must be a number");
    fails("{\"parameters\": [{\"name\": \"d\", \"min\": 2, \"max\": 1}], \"matrix\": [[\"d\"]]}",
          "min must be less than max");
    fails("{\"parameters\": [\"d\"], \"matrix\": [[\"d\", \"sin(d)\"]]}", "matrix entry (1,2)");
    fails("{\"parameters\": [\"d\"], \"matrix\": [[\"d\"], [\"d\", \"1\"]]}", "row 2 has 2 entries");
    fails("{\"parameters\": [\"d\", \"d\"], \"matrix\": [[\"d\"]]}", "declared twice");
    fails("{\"parameters\": [\"d\"], \"constants\": {\"c\": \"d\"}, \"matrix\": [[\"d\"]]}", "is not a number");
    fails("{\"parameters\": [\"d\"]}", "exactly one of 'matrix', 'system' and 'dynamics'");
    fails("{\"parameters\": [\"1d\"], \"matrix\": [[\"1\"]]}", "not an identifier");
    CHECK_THROWS_WITH(readModelFile("/nonexistent/model.json"), Catch::Contains("cannot open"));
}

TEST_CASE("descriptor systems are read and checked", "[cas][model]") {
    Model m = readModelFile(example("hecker_single_track_descriptor"));
    CHECK_FALSE(m.hasMatrix());
    REQUIRE(m.system().has_value());
    CHECK(m.system()->A.rows() == 2);
    CHECK_THROWS_WITH(
        readModelText("{\"parameters\": [\"d\"], \"system\": {\"E\": [[\"1\"]], \"A\": [[\"d\"]], \"B\": [[\"1\"]], "
                      "\"C\": [[\"1\", \"1\"]], \"D\": [[\"0\"]]}}",
                      "s.json"),
        Catch::Contains("C must have as many columns as A"));
}

TEST_CASE("errors are typed, each with its exit status", "[cas][error]") {
    CHECK(lfrc::InputError("x").exitStatus() == lfrc::kExitInputError);
    CHECK(lfrc::NumericalError("x").exitStatus() == lfrc::kExitNumericalFailure);
    CHECK(lfrc::InternalError("x").exitStatus() == lfrc::kExitInternalError);
    CHECK(lfrc::ParseError("x", 3).kind() == lfrc::Error::Kind::Input);
    CHECK_THROWS_AS([] { LFRC_ASSERT(1 + 1 == 3, "arithmetic"); }(), lfrc::InternalError);
    Model m("t");
    m.addConstant("g", "9.81");  // a string literal: the exact text, not an ambiguous overload
    m.addParameter("d");
    m.setMatrix({{"g*d"}});
    CHECK(m.matrix()(0, 0) == GiNaC::numeric(981, 100) * m.parameters()[0].symbol);
}

TEST_CASE("numbers from C++ are exact: text by the model files' reader, a double by its shortest decimal",
          "[cas][model]") {
    Model m("t");
    m.addParameter("c", "0.1", "0.3");  // was GiNaC's float 0.1 (not rational)
    m.addParameter("d", 0.1, 0.3);      // was 0.1000000000000000055511151231257827...
    m.addParameter("e", 1, 2, "3/2");
    m.addConstant("k", 0.061601);
    m.addConstant("g", "9.81");
    m.addParameter("f", "-g", "g");  // text may name the constants declared so far
    for (int p : {0, 1}) {
        CHECK(m.parameters()[p].min == GiNaC::numeric(1, 10));
        CHECK(m.parameters()[p].max == GiNaC::numeric(3, 10));
        CHECK(m.parameters()[p].nominal == GiNaC::numeric(1, 5));
    }
    CHECK(m.parameters()[2].nominal == GiNaC::numeric(3, 2));
    CHECK(m.parameters()[3].max == GiNaC::numeric(981, 100));
    m.setMatrix({{"k*c"}});
    CHECK(m.matrix()(0, 0) == GiNaC::numeric(61601, 1000000) * m.parameters()[0].symbol);
    CHECK_THROWS_WITH(m.addParameter("h", std::nan(""), 1.0),
                      Catch::Contains("parameter 'h' min") && Catch::Contains("is not a number"));
    CHECK_THROWS_AS(m.addConstant("q", "0.1x"), lfrc::InputError);
}
