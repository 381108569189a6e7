// The program on nonlinear models: realize (the LFT of Eq. (11)), linearize by both routes,
// compare --linearize, --substitute/--expand, and the errors of each.
#include <catch2/catch.hpp>

#include "tests/support.hpp"

namespace {
using lfrc::test::runProgram;
std::string example(const std::string& name) { return lfrc::test::examplePath(name); }
}  // namespace

TEST_CASE("realize on a nonlinear model: the LFT of Eq. (11), signals marked", "[cli][linearize]") {
    const auto run = runProgram("realize " + example("marcos_cstr") + " -m lht --no-timing");
    REQUIRE(run.status == 0);
    CHECK_THAT(run.output, Catch::Contains("order     2  {cA 1 (state), cB 1 (state)}"));
    const auto json = runProgram("realize " + example("marcos_cstr") + " -m lht --json --no-timing");
    CHECK_THAT(json.output, Catch::Contains("\"role\": \"state\""));
}

TEST_CASE("linearize: both routes on the CSTR, order 4, the Jacobian printed", "[cli][linearize]") {
    const auto run = runProgram("linearize " + example("marcos_cstr") +
                                " -m lht --route both --show-jacobian --normalize --no-timing");
    REQUIRE(run.status == 0);
    CHECK_THAT(run.output, Catch::Contains("route     symbolic: the exact Jacobian, realized by lht"));
    CHECK_THAT(run.output,
               Catch::Contains("route     lft [Marcos et al., Lemma 1]: the nonlinear LFT of Eq. (11), order 2"));
    CHECK_THAT(run.output, Catch::Contains("jacobian  row 1:  -((5/6) + q_eq),  0,  10 - cA_eq"));
    CHECK_THAT(run.output, Catch::Contains("order     4  {cA_eq 1, cB_eq 1, q_eq 2}"));
    CHECK_THAT(run.output, Catch::Contains("equilibrium parameters cA_eq, cB_eq, q_eq"));
    // At a numeric equilibrium the LFR is the constant linear model.
    const auto at = runProgram("linearize " + example("marcos_cstr") +
                               " --route lft -m lht --at cA=240/59,cB=4200/2773,q=4/7 --json --no-timing");
    REQUIRE(at.status == 0);
    CHECK_THAT(at.output, Catch::Contains("\"order\": 0"));
    CHECK_THAT(at.output, Catch::Contains("\"route\": \"lft\""));
    // The same route twice prints the same bytes.
    CHECK(
        runProgram("linearize " + example("short_period_missile") + " -m etd --route lft --json --no-timing").output ==
        runProgram("linearize " + example("short_period_missile") + " -m etd --route lft --json --no-timing").output);
}

TEST_CASE("linearize refuses what it cannot do, saying why", "[cli][linearize]") {
    const auto matrix = runProgram("linearize " + example("hecker_rcam_a29"));
    CHECK(matrix.status == 1);
    CHECK_THAT(matrix.output, Catch::Contains("has no 'dynamics'"));
    const auto unknown = runProgram("linearize " + example("marcos_cstr") + " --at k1=1");
    CHECK(unknown.status == 1);
    CHECK_THAT(unknown.output, Catch::Contains("'k1' is not a state or an input"));
    const auto numerical = runProgram("linearize " + example("marcos_cstr") + " --route lft -m nasa");
    CHECK(numerical.status == 1);
    CHECK_THAT(numerical.output, Catch::Contains("nasa is numerical"));
    const auto both = runProgram("linearize " + example("marcos_cstr") + " --route both -o /tmp/lfrc_test_lin.m");
    CHECK(both.status == 1);
    CHECK_THAT(both.output, Catch::Contains("take one route"));
    const auto pole =
        runProgram("linearize " + lfrc::test::writeTestFile(
                                      "pole.json", R"({"states": ["x"], "inputs": ["u"], "dynamics": {"x": "u/x"}})"));
    CHECK(pole.status == 1);
    CHECK_THAT(pole.output, Catch::Contains("the Jacobian [df/dx df/du; dg/dx dg/du] entry (1,1) has a pole"));
    const auto route = runProgram("linearize " + example("marcos_cstr") + " --route numeric");
    CHECK(route.status == 2);
    // The lft route realizes before the equilibrium is put in: no symbolic normalization first
    // (it gave the CSTR a relative error of 4 against its Jacobian).
    const auto first = runProgram("linearize " + example("marcos_cstr") + " --route lft --normalize-first");
    CHECK(first.status == 1);
    CHECK_THAT(first.output, Catch::Contains("--normalize-first does not go with --route lft"));
    CHECK(runProgram("linearize " + example("marcos_cstr") + " --route symbolic --normalize-first").status == 0);
    // A trim that puts the equilibrium on a pole: bad input naming the trim and the equation.
    const std::string trimmed = lfrc::test::writeTestFile(
        "trim-pole.json", R"({"states": [{"name": "x", "min": 2, "max": 4, "nominal": 3}], "inputs": ["u"],
                              "dynamics": {"x": "1/(x-3) + x*u"}, "trim": {"x": "3"}})");
    for (const std::string r : {"symbolic", "lft"}) {
        const auto trim = runProgram("linearize " + trimmed + " --route " + r);
        INFO(r);
        CHECK(trim.status == 1);
        CHECK_THAT(trim.output, Catch::Contains("the dynamics of x by x has a pole at the equilibrium (trim and "
                                                "--at: x = 3)"));
    }
}

TEST_CASE("compare --linearize: every method by both routes, the bound of the Jacobian", "[cli][linearize]") {
    const auto run = runProgram("compare " + example("marcos_cstr") + " --linearize --quick --no-timing --workers 2");
    REQUIRE(run.status == 0);
    CHECK_THAT(run.output, Catch::Contains("model marcos_cstr_linearized"));
    CHECK_THAT(run.output, Catch::Contains("lht / lft"));
    CHECK_THAT(run.output, Catch::Contains("nasa / lft: failed: --route lft: nasa is numerical"));
    CHECK_THAT(run.output, Catch::Contains("lower bound 4 {cA_eq 1, cB_eq 1, q_eq 2}"));
    CHECK_THAT(run.output, Catch::Contains("gap of the best row to the lower bound: 0"));
}

TEST_CASE("substitutions from the command line: --substitute and --expand, Lemma 2 against the expanded form",
          "[cli][linearize]") {
    const auto substituted = runProgram("realize " + example("marcos_aoa") + " -m none --no-timing");
    REQUIRE(substituted.status == 0);
    CHECK_THAT(substituted.output,
               Catch::Contains("substituted from order 4  {rho8 2, rho9 1, rho10 1} [Marcos et al., Lemma 2]"));
    CHECK_THAT(substituted.output, Catch::Contains("rho9 = rho1*rho2*rho3: order 3 {rho1 1, rho2 1, rho3 1} x 1"));
    CHECK_THAT(substituted.output, Catch::Contains("order     9"));
    const auto expanded = runProgram("realize " + example("marcos_aoa") + " -m none --expand all --no-timing");
    CHECK_THAT(expanded.output, Catch::Contains("order     10"));
    const auto a29 = runProgram("realize " + example("hecker_rcam_a29") +
                                " -m lht --substitute Cw --normalize --minimize nd --json --no-timing");
    REQUIRE(a29.status == 0);
    CHECK_THAT(a29.output, Catch::Contains("\"order_before\": 18"));
    CHECK_THAT(a29.output, Catch::Contains("\"occurrences\": 12"));
    const auto bad = runProgram("realize " + example("marcos_aoa") + " --expand rho11");
    CHECK(bad.status == 1);
    CHECK_THAT(bad.output, Catch::Contains("'rho11' is not a substitution of the model (substitutions: rho9, rho10)"));
    const auto first = runProgram("realize " + example("marcos_aoa") + " --normalize-first");
    CHECK(first.status == 1);
    CHECK_THAT(first.output, Catch::Contains("--normalize-first: the model has substitutions"));
}
