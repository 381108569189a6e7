// Nonlinear models [Marcos et al., §3]: the model format's states, inputs, dynamics, outputs,
// substitutions and trim; the matrix of Eq. (11); the exact Jacobian at a general equilibrium.
#include <catch2/catch.hpp>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/nonlinear.hpp"
#include "tests/support.hpp"

using namespace GiNaC;
using namespace lfrc::cas;

namespace {
const Parameter& named(const Model& m, const std::string& name) { return m.parameters().at(m.parameterIndex(name)); }

std::string readError(const std::string& json) {
    try {
        readModelText(json, "m.json");
    } catch (const lfrc::InputError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("CSTR: the matrix of Eq. (11) is the paper's, with cA and cB as signals", "[cas][nonlinear]") {
    const Model m = readModelFile(lfrc::test::examplePath("marcos_cstr"));
    REQUIRE(m.nonlinear());
    const auto& s = *m.nonlinear();
    CHECK(s.states.size() == 2);
    CHECK(s.inputs.size() == 1);
    CHECK(!s.fictitiousInput);  // every term is affine in a state or an input
    CHECK(named(m, "cA").role == Role::State);
    CHECK(named(m, "q").role == Role::Input);
    // [Marcos et al., Fig. 5]: [-k1 0 cAf/V - cA/V; k1 -k2 -cB/V] on [cA; cB; q], k1 = 5/6, k2 = 5/3, cAf = 10, V = 1.
    const ex cA = named(m, "cA").symbol, cB = named(m, "cB").symbol;
    const matrix expected{{numeric(-5, 6), 0, 10 - cA}, {numeric(5, 6), numeric(-5, 3), -cB}};
    REQUIRE(m.matrix().rows() == 2);
    REQUIRE(m.matrix().cols() == 3);
    for (unsigned i = 0; i < 2; ++i)
        for (unsigned j = 0; j < 3; ++j) CHECK((m.matrix()(i, j) - expected(i, j)).normal().is_zero());
}

TEST_CASE("the split prefers f2(x) u, then f1(x) x, then u_f; rational terms keep their denominator",
          "[cas][nonlinear]") {
    Model m("split");
    m.addParameter("p", 1, 2);
    m.addState("x", -1, 1, 0);
    m.addState("z", -1, 1, 0);
    m.addInput("u", -1, 1, 0);
    m.setDynamics({{"x", "x*u + x*z^2 + p + u/(2 + x)"}, {"z", "u^2 + z/(p + x)"}}, {{"y", "x*z"}});
    const auto& N = m.matrix();
    REQUIRE(N.cols() == 4);  // x, z, u, u_f
    CHECK(m.nonlinear()->fictitiousInput);
    const ex x = named(m, "x").symbol, z = named(m, "z").symbol, p = named(m, "p").symbol;
    CHECK((N(0, 0) - z * z).normal().is_zero());                         // x z^2 -> column x
    CHECK((N(0, 2) - (x + 1 / (2 + x))).normal().is_zero());             // x u and u/(2 + x) -> column u
    CHECK((N(0, 3) - p).normal().is_zero());                             // p -> u_f
    CHECK((N(1, 1) - 1 / (p + x)).normal().is_zero());                   // z/(p + x) -> column z
    CHECK((N(1, 3) - pow(named(m, "u").symbol, 2)).normal().is_zero());  // u^2 is not affine in u
    CHECK((N(2, 0) - z).normal().is_zero());                             // the output x z -> column x
}

TEST_CASE("substitutions: the method sees the parameter, the model means its definition", "[cas][nonlinear]") {
    const Model m = readModelFile(lfrc::test::examplePath("marcos_aoa"));
    REQUIRE(m.hasSubstitutions());
    const auto& rho9 = named(m, "rho9");
    CHECK(rho9.role == Role::Substituted);
    // The range of rho1 rho2 rho3 from its corners: [0, 20000 * 1.5 / 100000].
    CHECK(rho9.min == 0);
    CHECK(rho9.max == numeric(3, 10));
    CHECK(m.structuredMatrix()(0, 2).has(rho9.symbol));
    CHECK(!m.matrix()(0, 2).has(rho9.symbol));
    CHECK(m.matrix()(0, 2).has(named(m, "rho1").symbol));
    // --expand all reads the substitutions as definitions.
    const Model expanded = readModelFile(lfrc::test::examplePath("marcos_aoa"), {{}, {"all"}});
    CHECK(!expanded.hasSubstitutions());
    CHECK(expanded.parameterIndex("rho9") < 0);
    CHECK(expanded.matrix()(0, 2).has(named(expanded, "rho1").symbol));
    // --substitute turns a definition into a substitution.
    const Model a29 = readModelFile(lfrc::test::examplePath("hecker_rcam_a29"), {{"Cw"}, {}});
    CHECK(named(a29, "Cw").role == Role::Substituted);
    CHECK_THROWS_WITH(readModelFile(lfrc::test::examplePath("hecker_rcam_a29"), {{"Cx"}, {}}),
                      Catch::Contains("substitute: 'Cx' is not a definition") && Catch::Contains("Cw, at29"));
}

TEST_CASE("nonlinear model files with errors say where and why", "[cas][nonlinear]") {
    const std::string head = R"({"parameters": ["p"], "states": [{"name": "x", "min": -1, "max": 1}], )";
    CHECK_THAT(readError(head + R"("dynamics": {"y": "x"}})"), Catch::Contains("'y' is not a state"));
    CHECK_THAT(readError(R"({"parameters": ["p"], "states": ["x", "z"], "dynamics": {"x": "z"}})"),
               Catch::Contains("the state 'z' has no equation"));
    CHECK_THAT(readError(head + R"j("dynamics": {"x": "sin(x)"}})j"),
               Catch::Contains("dynamics of 'x'") && Catch::Contains("sin"));
    CHECK_THAT(readError(head + R"("substitutions": [{"name": "r", "value": "p*x"}], "dynamics": {"x": "r"}})"),
               Catch::Contains("substitution 'r'") && Catch::Contains("depends on the state 'x'"));
    CHECK_THAT(readError(head + R"("dynamics": {"x": "-x"}, "trim": {"p": "1"}})"),
               Catch::Contains("trim: 'p' is not a state or an input"));
    CHECK_THAT(readError(R"({"parameters": ["p"], "states": ["x"], "matrix": [["p"]]})"),
               Catch::Contains("'states' belongs to a nonlinear model"));
    CHECK_THAT(readError(head + R"("dynamics": {"x": "-x"}, "matrix": [["p"]]})"),
               Catch::Contains("exactly one of 'matrix', 'system' and 'dynamics'"));
    CHECK_THAT(readError(head + R"("dynamics": {"x": "-x"}, "outputs": {"y": "x", "y ": "p"}})"),
               Catch::Contains("output name 'y ' is not an identifier"));
}

TEST_CASE("a pole of an equation in the box names the equation", "[cas][nonlinear]") {
    Model m("pole");
    m.addState("x", 0, 2, 0);
    m.setDynamics({{"x", "1/(x - 1)"}});  // x in [0, 2]
    CHECK_THROWS_WITH(m.checkPolesInBox(), Catch::Contains("dynamics of 'x'") && Catch::Contains("x = 1"));
}

TEST_CASE("CSTR linearized: the exact Jacobian, and at the equilibrium the paper's linear equations",
          "[cas][nonlinear]") {
    const Model m = readModelFile(lfrc::test::examplePath("marcos_cstr"));
    const Linearization general = linearization(m);
    const Model& J = general.model;
    REQUIRE(J.parameters().size() == 3);
    CHECK(J.parameters()[0].name == "cA_eq");
    CHECK(J.parameters()[2].role == Role::Equilibrium);
    const ex cA = named(J, "cA_eq").symbol, cB = named(J, "cB_eq").symbol, q = named(J, "q_eq").symbol;
    // [Marcos et al., Example 4] (V = 1): d/d[cA cB q] of the balances.
    const matrix expected{{-(numeric(5, 6) + q), 0, 10 - cA}, {numeric(5, 6), -(numeric(5, 3) + q), -cB}};
    for (unsigned i = 0; i < 2; ++i)
        for (unsigned j = 0; j < 3; ++j) CHECK((J.matrix()(i, j) - expected(i, j)).normal().is_zero());
    // At the equilibrium of q = 4/7: cA = cAf q / (q + k1) = 240/59, cB = k1 cA / (q + k2) = 4200/2773.
    const Linearization at =
        linearization(m, {{"cA", numeric(240, 59)}, {"cB_eq", numeric(4200, 2773)}, {"q", numeric(4, 7)}});
    CHECK(at.model.parameters().empty());
    const matrix numericJ{{-(numeric(5, 6) + numeric(4, 7)), 0, 10 - numeric(240, 59)},
                          {numeric(5, 6), -(numeric(5, 3) + numeric(4, 7)), -numeric(4200, 2773)}};
    for (unsigned i = 0; i < 2; ++i)
        for (unsigned j = 0; j < 3; ++j) CHECK((at.model.matrix()(i, j) - numericJ(i, j)).is_zero());
    CHECK_THROWS_WITH(linearization(m, {{"k1", 1}}), Catch::Contains("'k1' is not a state or an input"));
    CHECK_THROWS_WITH(linearization(m, {{"q", 5}}), Catch::Contains("outside its range"));
    Model matrixModel("plain");
    matrixModel.addParameter("p");
    matrixModel.setMatrix({{"p"}});
    CHECK_THROWS_WITH(linearization(matrixModel), Catch::Contains("has no 'dynamics'"));
}

TEST_CASE("trim: the missile's deflection and pitch rate at the equilibrium, through each other", "[cas][nonlinear]") {
    const Model m = readModelFile(lfrc::test::examplePath("short_period_missile"));
    REQUIRE(m.nonlinear()->trim.size() == 2);
    const Linearization lin = linearization(m);
    // Only alpha_eq is left of the signals; q and delta are their trim expressions.
    std::vector<std::string> names;
    for (const auto& p : lin.model.parameters()) names.push_back(p.name);
    CHECK(names == std::vector<std::string>{"Mach", "m", "alpha_eq"});
    CHECK(lin.model.matrix().rows() == 4);  // alpha_dot, q_dot, nz, q_out
    CHECK(lin.model.matrix().cols() == 3);  // alpha, q, delta
    // At the trim, q_dot = 0 holds: Cm(alpha, delta_trim) = 0 whatever alpha and Mach.
    const ex qdot = m.nonlinear()->dynamics[1];
    CHECK(lin.atEquilibrium(qdot).is_zero());
    CHECK_THROWS_WITH(linearization(m, {{"delta", 0}}), Catch::Contains("is trimmed"));

    Model cycle("cycle");
    cycle.addState("x", -1, 1, 0);
    cycle.addInput("u", -1, 1, 0);
    cycle.addInput("v", -1, 1, 0);
    cycle.setDynamics({{"x", "x*u*v"}});
    cycle.addTrim("u", "v");
    cycle.addTrim("v", "u");
    CHECK_THROWS_WITH(linearization(cycle), Catch::Contains("refer to each other in a cycle"));
}

TEST_CASE("a model is one kind: dynamics, a matrix and a descriptor system do not mix", "[cas][nonlinear]") {
    // Found by lfrc-fuzz-model: a matrix set after the dynamics kept the nonlinear system, whose
    // labels then read past its outputs (a crash in checkNominalPoint).
    Model m("mixed");
    m.addParameter("p", 1, 2);
    m.addState("x", -1, 1, 0);
    m.addInput("u", -1, 1, 0);
    m.setDynamics({{"x", "p*x + u"}}, {{"y", "x"}});
    CHECK_THROWS_WITH(m.setMatrix(std::vector<std::vector<std::string>>{{"p"}, {"p"}, {"p"}}),
                      Catch::Contains("has dynamics (a nonlinear model), so it cannot take a matrix"));
    CHECK_THROWS_WITH(m.setSystem({{"1"}}, {{"p"}}, {{"1"}}, {{"1"}}, {{"0"}}),
                      Catch::Contains("cannot take a descriptor system"));
    CHECK_THROWS_WITH(m.addState("z", -1, 1, 0), Catch::Contains("declared before the dynamics"));
    m.setDynamics({{"x", "p*x^2 + u"}});  // new dynamics replace the old
    CHECK(m.nonlinear()->outputs.empty());
    m.checkNominalPoint();
    Model matrix("matrix");
    matrix.addParameter("p", 1, 2);
    matrix.addState("x", -1, 1, 0);
    matrix.setMatrix(std::vector<std::vector<std::string>>{{"p"}});
    matrix.setMatrix(std::vector<std::vector<std::string>>{{"p^2"}});  // a matrix replaces a matrix
    CHECK_THROWS_WITH(matrix.setDynamics({{"x", "x"}}), Catch::Contains("has a matrix, so it cannot take dynamics"));
}
