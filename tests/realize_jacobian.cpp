// LFR differentiation and the two routes of `linearize` [Marcos et al., §2.2, Lemma 1; Lemma 2].
#include <catch2/catch.hpp>

#include <random>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/nonlinear.hpp"
#include "lfrc/realize/driver/linearize.hpp"
#include "lfrc/realize/lfr/jacobian.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/normalize.hpp"
#include "tests/support.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {

RealizeOptions withMethod(const std::string& method) {
    RealizeOptions o;
    o.method = method;
    return o;
}

// Fu at the physical values of the model's parameters.
MatrixXd at(const Lfr& lfr, const std::vector<double>& values) {
    return evaluate(
        lfr, [&](int p) { return values.at(p); }, Conditioning::Unchecked);
}

}  // namespace

TEST_CASE("exact coefficients: short fractions where the double is one, else its binary value", "[realize][jacobian]") {
    CHECK(exactCoefficient(0.061601) == GiNaC::numeric(61601, 1000000));
    CHECK(exactCoefficient(-5.0 / 6) == GiNaC::numeric(-5, 6));
    CHECK(exactCoefficient(1.0 / 3) == GiNaC::numeric(1, 3));
    CHECK(exactCoefficient(0) == 0);
    CHECK(exactCoefficient(std::ldexp(1.0, -70)) == GiNaC::numeric(1) / GiNaC::numeric(2).power(70));
    const double pi = 3.141592653589793;
    CHECK(exactCoefficient(pi).to_double() == pi);
}

TEST_CASE("derivative(lfr, p) is dG/dp: order 2n, exact against GiNaC's derivative", "[realize][jacobian]") {
    const auto model = cas::readModelFile(test::examplePath("hecker_rcam_a29"));
    const auto r = realizeModel(model, withMethod("lht"));
    std::mt19937 gen(7);
    for (int p = 0; p < 4; ++p) {
        INFO("parameter " << model.parameters()[p].name);
        const Lfr d = derivative(r.lfr, p);
        CHECK(d.n() == 2 * r.lfr.n());
        const Lfr reduced = minimizeNd(d, 1e-10, [&](int k) { return model.parameters().at(k).magnitude(); });
        CHECK(reduced.order() < d.order());
        const GiNaC::ex exact = model.matrix()(0, 0).diff(model.parameters()[p].symbol);
        for (int sample = 0; sample < 20; ++sample) {
            std::vector<double> values;
            GiNaC::exmap point;
            for (const auto& q : model.parameters()) {
                const double lo = q.min.to_double(), hi = q.max.to_double();
                values.push_back(std::uniform_real_distribution<double>(lo, hi)(gen));
                point[q.symbol] = values.back();
            }
            const double expected = GiNaC::ex_to<GiNaC::numeric>(exact.subs(point).evalf()).to_double();
            CHECK(at(d, values)(0, 0) == Approx(expected).epsilon(1e-9).margin(1e-12));
            CHECK(at(reduced, values)(0, 0) == Approx(expected).epsilon(1e-7).margin(1e-10));
        }
    }
    CHECK(derivative(r.lfr, 99).n() == 0);  // a parameter that does not occur: zero
}

TEST_CASE(
    "CSTR: both routes give the LFT of Figs. 4 and 6, and M_bar is the paper's up to a block-diagonal "
    "similarity",
    "[realize][jacobian]") {
    const auto model = cas::readModelFile(test::examplePath("marcos_cstr"));
    for (auto route : {LinearizationRoute::Symbolic, LinearizationRoute::Lft}) {
        INFO(routeName(route));
        const auto r = linearizeModel(model, route, {}, withMethod("lht"));
        const Lfr& ours = r.result.lfr;
        REQUIRE(r.result.check.passed);
        CHECK(ours.order() == 4);  // Delta^J = {cA_eq 1, cB_eq 1, q_eq 2}
        CHECK(ours.parameterSize(0) == 1);
        CHECK(ours.parameterSize(1) == 1);
        CHECK(ours.parameterSize(2) == 2);
        CHECK(ours.constantSize() == 0);
        if (route == LinearizationRoute::Lft) {
            CHECK(r.nonlinearLft->lfr.order() == 2);  // Fig. 5: Delta = diag(cA, cB)
            CHECK(r.deltaPart->lfr.order() == 4);     // Fig. 6
        }
        // The paper's M_bar (V = 1, k1 = 5/6, k2 = 5/3, cAf = 10), Delta^J = diag(q, cA, q, cB), put into
        // our block order (cA, cB, q, q): coordinates 2, 4, 1, 3.
        MatrixXd A = MatrixXd::Zero(4, 4), B(4, 3), C(2, 4), D(2, 3);
        B << 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1, 0;  // rows cA (sigma_q), cB (sigma_q), q (sigma_cA), q (sigma_cB)
        C << -1, 0, -1, 0, 0, -1, 0, -1;
        D << -5.0 / 6, 0, 10, 5.0 / 6, -5.0 / 3, 0;
        // A similarity T = diag(t1, t2, T_q) with T A_ours = A T, T B_ours = B, C_ours = C T.
        const MatrixXd Ao = ours.A(), Bo = ours.B(), Co = ours.C();
        CHECK(Ao.norm() == 0);
        CHECK((ours.D() - D).norm() < 1e-12);
        // With A = 0 both ways, T is fixed by T B_ours = B on the blocks, and must then give C T = C_ours.
        MatrixXd T = MatrixXd::Zero(4, 4);
        for (auto [row, size] : {std::pair<Index, Index>{0, 1}, {1, 1}, {2, 2}}) {
            const MatrixXd Bi = Bo.middleRows(row, size), Pi = B.middleRows(row, size);
            T.block(row, row, size, size) = Pi * Bi.completeOrthogonalDecomposition().pseudoInverse();
        }
        CHECK((T * Bo - B).norm() < 1e-12);
        CHECK((C * T - Co).norm() < 1e-12);
        CHECK(std::abs(T.determinant()) > 1e-6);
    }
}

TEST_CASE("Examples 5 and 6: order 4 {rho8 2, rho9 1, rho10 1} before substitution, Lemma 2's sum after",
          "[realize][jacobian]") {
    const auto model = cas::readModelFile(test::examplePath("marcos_aoa"));
    const auto none = realizeModel(model, withMethod("none"));
    REQUIRE(none.beforeSubstitution);
    const Lfr& before = *none.beforeSubstitution;
    CHECK(before.order() == 4);
    CHECK(before.parameterSize(model.parameterIndex("rho8")) == 2);
    CHECK(before.parameterSize(model.parameterIndex("rho9")) == 1);
    CHECK(before.parameterSize(model.parameterIndex("rho10")) == 1);
    REQUIRE(none.substitutions.size() == 2);
    CHECK(none.substitutions[0].by.order() == 3);  // rho9 = rho1 rho2 rho3
    CHECK(none.substitutions[1].by.order() == 4);  // rho10 = c2 (rho4 rho6 + rho5 rho7)
    CHECK(none.lfr.order() == 2 + 3 + 4);
    CHECK(none.check.passed);
    // Expanded, the order increases, as the paper says: 10 by the same method.
    const auto expanded = cas::readModelFile(test::examplePath("marcos_aoa"), {{}, {"all"}});
    CHECK(realizeModel(expanded, withMethod("none")).lfr.order() == 10);
    // The LHT factors rho8 out: 3 before, 8 after, and the expanded form also 8.
    const auto lht = realizeModel(model, withMethod("lht"));
    CHECK(lht.beforeSubstitution->order() == 3);
    CHECK(lht.lfr.order() == 8);
    CHECK(realizeModel(expanded, withMethod("lht")).lfr.order() == 8);
}

TEST_CASE("the missile short-period model: both routes verified, --at fixes the equilibrium", "[realize][jacobian]") {
    const auto model = cas::readModelFile(test::examplePath("short_period_missile"));
    RealizeOptions o = withMethod("etd");
    o.normalize = true;
    o.minimize = "nd";
    const auto symbolic = linearizeModel(model, LinearizationRoute::Symbolic, {}, o);
    const auto lft = linearizeModel(model, LinearizationRoute::Lft, {}, o);
    CHECK(symbolic.result.check.passed);
    CHECK(lft.result.check.passed);
    CHECK(symbolic.result.lfr.order() == 13);
    CHECK(lft.result.lfr.order() == 12);  // {Mach 6, m 2, alpha_eq 4}
    CHECK(lft.nonlinearLft->lfr.order() == 13);
    // The same Jacobian: both LFRs at one point of the box.
    const std::vector<double> values{3.3, 12.5, 7.0};
    const auto& maps = normalizationMaps(lft.linearization.model);
    auto normalizedAt = [&](const Lfr& l) {
        return evaluate(
            l, [&](int p) { return maps[p].inverse(values[p]); }, Conditioning::Unchecked);
    };
    CHECK((normalizedAt(symbolic.result.lfr) - normalizedAt(lft.result.lfr)).norm() < 1e-9);
    // Fixed at alpha = 10, Mach = 3 stays a parameter: the numbers of the linear model at 10 degrees.
    const auto fixed = linearizeModel(model, LinearizationRoute::Lft, {{"alpha", 10}}, o);
    CHECK(fixed.result.check.passed);
    CHECK(fixed.result.lfr.parameterSize(2) == 0);
    CHECK_THROWS_AS(linearizeModel(model, LinearizationRoute::Lft, {}, withMethod("nasa")), InputError);
}

// The Jacobian [df/dx df/du; dg/dx dg/du] of a nonlinear model by central differences of its own
// equations at one point (states, inputs and parameters by name): independent of cas::linearization.
static Eigen::MatrixXd centralDifferences(const cas::Model& model, const std::map<std::string, double>& point) {
    const cas::NonlinearSystem& system = *model.nonlinear();
    std::vector<int> variables = system.states;
    variables.insert(variables.end(), system.inputs.begin(), system.inputs.end());
    GiNaC::exvector equations = system.dynamics;
    equations.insert(equations.end(), system.outputs.begin(), system.outputs.end());
    auto valueAt = [&](const GiNaC::ex& e, int moved, double by) {
        GiNaC::exmap values;
        for (std::size_t p = 0; p < model.parameters().size(); ++p) {
            const double v = point.at(model.parameters()[p].name) + (static_cast<int>(p) == moved ? by : 0.0);
            values[model.parameters()[p].symbol] = v;
        }
        return GiNaC::ex_to<GiNaC::numeric>(model.expandSubstitutions(e).subs(values).evalf()).to_double();
    };
    Eigen::MatrixXd J(equations.size(), variables.size());
    for (std::size_t j = 0; j < variables.size(); ++j) {
        const double h = 1e-6 * std::max(1.0, std::abs(point.at(model.parameters()[variables[j]].name)));
        for (std::size_t i = 0; i < equations.size(); ++i)
            J(i, j) = (valueAt(equations[i], variables[j], h) - valueAt(equations[i], variables[j], -h)) / (2 * h);
    }
    return J;
}

TEST_CASE(
    "the lft route on a cart-pole, a light aircraft and a single-track model: verified, equal to "
    "central differences of the equations",
    "[realize][jacobian]") {
    // Each model's nominal point moved off the equilibrium so that every term of the Jacobian counts.
    const std::vector<std::pair<std::string, std::map<std::string, double>>> cases{
        {"cart_pole", {{"mp", 0.25}, {"l", 0.45}, {"x", 0.3}, {"v", -0.4}, {"th", 0.35}, {"w", 0.7}, {"F", 2}}},
        {"light_aircraft_longitudinal",
         {{"m", 1100}, {"xcg", 0.3}, {"V", 48}, {"al", 0.08}, {"q", 0.1}, {"th", 0.12}, {"de", -0.05}, {"T", 1800}}},
        {"single_track_cubic_tyres",
         {{"mu", 0.6}, {"v", 18}, {"m", 1700}, {"beta", 0.04}, {"r", 0.2}, {"delta", 0.05}}}};
    for (const auto& [name, point] : cases) {
        INFO(name);
        const auto model = cas::readModelFile(test::testModelPath(name));
        const auto lft = linearizeModel(model, LinearizationRoute::Lft, {}, withMethod("lht"));
        REQUIRE(lft.result.check.passed);
        REQUIRE(lft.deltaPart);
        CHECK(lft.deltaPart->check.passed);
        // The LFR's parameters: the model's, then x_eq and u_eq for each state and input.
        std::vector<double> values;
        for (const auto& p : lft.linearization.model.parameters()) {
            std::string variable = p.name;
            for (const auto& q : model.parameters())
                if (cas::equilibriumName(q.name) == p.name) variable = q.name;
            values.push_back(point.at(variable));
        }
        const MatrixXd J = at(lft.result.lfr, values), differences = centralDifferences(model, point);
        CHECK((J - differences).norm() <= 1e-6 * std::max(1.0, differences.norm()));
    }
}
