// What every registered method must satisfy, on every model in examples/ (like Eigen's
// svd_common.h for its SVDs): a new method gets all of it by being registered.
//  - its form multiplies back to the model's matrix (exactly when the form's constants are
//    exact integers, otherwise to 1e-9 relative at random rational points: SVD factors and large
//    coefficients are doubles);
//  - the order predicted from the form is the order realized;
//  - the normalized LFR, and its n-D minimization, verify to 1e-9 relative;
//  - the program prints the same bytes on three runs (GiNaC's term order changes with the address layout);
//  - a method that promises never to be worse than `none` is not;
//  - the exact column: a symbolic method with --exact (static matrices, realizations up to
//    kExactColumnOrder) gives an order no higher than the double path's, and a proof;
//  - the interconnection column: the LFR as a System in series, in feedback and in the star product
//    with a scaled transpose of itself equals the same arithmetic on the model's values (1e-8).
#include <sys/wait.h>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <random>

#include "tests/support.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/check/reference.hpp"
#include "lfrc/realize/check/verify.hpp"
#include "lfrc/realize/driver/linearize.hpp"
#include "lfrc/realize/driver/methods.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/system.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {

std::vector<std::string> exampleFiles() {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(LFRC_EXAMPLES))
        if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

// Constants that are integers small enough to be exact doubles: the form is then exact.
bool exactConstants(const reduce::Form& form) {
    if (form.kind == reduce::Form::Kind::Constant)
        return (form.constant.array() == form.constant.array().round()).all() &&
               (form.constant.array().abs() < 0x1p52).all();
    return std::all_of(form.parts.begin(), form.parts.end(), exactConstants);
}

// The largest |form - model| at random rational points of the box, relative to max(1, |model|).
double formError(const reduce::Form& form, const GiNaC::matrix& m, const cas::Model& model) {
    const GiNaC::matrix difference = (reduce::formMatrix(form).sub(m));
    if (exactConstants(form)) {
        for (unsigned k = 0; k < difference.nops(); ++k)
            if (!difference.op(k).normal().is_zero()) return INFINITY;
        return 0;
    }
    std::mt19937_64 gen(7);
    std::uniform_int_distribution<int> step(1, 96);
    double worst = 0;
    for (int sample = 0; sample < 5; ++sample) {
        GiNaC::exmap point;
        for (const auto& p : model.parameters())
            point[p.symbol] = p.min + (p.max - p.min) * GiNaC::numeric(step(gen), 97);
        for (unsigned k = 0; k < difference.nops(); ++k) {
            const double d = GiNaC::ex_to<GiNaC::numeric>(difference.op(k).subs(point).evalf()).to_double();
            const double g = GiNaC::ex_to<GiNaC::numeric>(m.op(k).subs(point).evalf()).to_double();
            worst = std::max(worst, std::abs(d) / std::max(1.0, std::abs(g)));
        }
    }
    return worst;
}

// Redheffer's star product of values, as lft(a, b, nu, ny) connects the systems: a's last nu inputs
// from b's first nu outputs, b's first ny inputs from a's last ny outputs.
Eigen::MatrixXcd starProduct(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, Index nu, Index ny) {
    const Index pa = a.rows() - ny, ma = a.cols() - nu, pb = b.rows() - nu, mb = b.cols() - ny;
    const Eigen::MatrixXcd A11 = a.topLeftCorner(pa, ma), A12 = a.topRightCorner(pa, nu),
                           A21 = a.bottomLeftCorner(ny, ma), A22 = a.bottomRightCorner(ny, nu);
    const Eigen::MatrixXcd B11 = b.topLeftCorner(nu, ny), B12 = b.topRightCorner(nu, mb),
                           B21 = b.bottomLeftCorner(pb, ny), B22 = b.bottomRightCorner(pb, mb);
    const Eigen::MatrixXcd loop = (Eigen::MatrixXcd::Identity(nu, nu) - B11 * A22).inverse();
    const Eigen::MatrixXcd Wu1 = loop * B11 * A21, Wu2 = loop * B12;  // w = Wu1 u1 + Wu2 u2
    Eigen::MatrixXcd out(pa + pb, ma + mb);
    out << A11 + A12 * Wu1, A12 * Wu2, B21 * (A21 + A22 * Wu1), B21 * A22 * Wu2 + B22;
    return out;
}

// The interconnection column: G (the method's LFR as a System) and back = kappa G^T, kappa small
// enough for a well-posed loop, in series, feedback and the star product, at sample points.
void checkInterconnections(const cas::Model& model, const RealizeResult& result) {
    const System G = systemOf(model, result.lfr, result.normalized);
    const auto points = samplePoints(model, modelReference(model), result.normalized, G.dynamic(), 3, 5).points;
    REQUIRE(!points.empty());
    double largest = 1;
    for (const auto& p : points) largest = std::max(largest, p.model.norm());
    const double kappa = 0.25 / (largest * largest);
    const System back{scale(kappa, transpose(G.lfr)), G.parameters, G.outputs, G.inputs};
    const System inSeries = series(G, back), closed = feedback(G, back), star = lft(G, back, 1, 1);
    double worst = 0;
    for (const auto& p : points) {
        ParameterValues at;
        for (std::size_t i = 0; i < model.parameters().size(); ++i)
            at[model.parameters()[i].name] = static_cast<double>(p.values[i]);
        const std::optional<std::complex<double>> s =
            G.dynamic() ? std::optional<std::complex<double>>(1.0 / p.inverseS) : std::nullopt;
        const Eigen::MatrixXcd& g = p.model;
        const Eigen::MatrixXcd b = kappa * g.transpose();
        const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(g.rows(), g.rows());
        const std::pair<const System*, Eigen::MatrixXcd> cases[] = {
            {&inSeries, b * g}, {&closed, (I + g * b).inverse() * g}, {&star, starProduct(g, b, 1, 1)}};
        for (const auto& [system, expected] : cases)
            worst = std::max(worst, (evaluate(*system, at, s) - expected).norm() / std::max(1.0, expected.norm()));
    }
    CHECK(worst <= 1e-8);
}

// Beyond it the exact normalization (a dense rational LU) and the proof take seconds each.
constexpr Index kExactColumnOrder = 60;

}  // namespace

TEST_CASE("every method conforms on every example", "[conformance]") {
    for (const auto& file : exampleFiles()) {
        const cas::Model model = cas::readModelFile(file);
        long noneOrder = -1;
        for (const auto& method : methods()) {
            INFO(file << ", method " << method.name);
            RealizeOptions options;
            options.method = method.name;
            options.normalize = true;
            const RealizeResult result = realizeModel(model, options);

            if (method.rewrite) {
                REQUIRE(result.form);
                const GiNaC::matrix m = methodMatrix(model, options);
                const reduce::Form rewritten = method.rewrite(m, passOptions(model, options)).form;
                CHECK(formError(rewritten, m, model) <= 1e-9);
                // The form realizes as written: its order, before any substitution.
                const Lfr& realized = result.beforeSubstitution ? *result.beforeSubstitution : result.lfr;
                CHECK(reduce::totalWrittenOrder(*result.form, model.symbols()) == realized.order());
            }
            if (result.beforeSubstitution) {
                // [Marcos et al., Lemma 2]: each occurrence of a substituted parameter becomes the
                // definition's LFR, so the orders add up.
                Index order = result.beforeSubstitution->order();
                for (const auto& s : result.substitutions) order += s.occurrences * (s.by.order() - 1);
                CHECK(result.lfr.order() == order);
            }
            if (model.nonlinear()) {
                // Both routes of linearize give verified LFRs of the same Jacobian; the lft route
                // refuses numerical methods.
                RealizeOptions plain;
                plain.method = method.name;
                const auto symbolic = linearizeModel(model, LinearizationRoute::Symbolic, {}, plain);
                CHECK(symbolic.result.check.passed);
                if (method.numerical) {
                    CHECK_THROWS_AS(linearizeModel(model, LinearizationRoute::Lft, {}, plain), InputError);
                } else {
                    const auto lft = linearizeModel(model, LinearizationRoute::Lft, {}, plain);
                    CHECK(lft.result.check.passed);
                    CHECK(lft.result.check.maxRelativeError <= 1e-9);
                }
            }
            CHECK(result.check.samples == options.verify.samples);
            CHECK(result.check.passed);
            CHECK(result.check.maxRelativeError <= 1e-9);
            const Lfr minimized = minimizeLfr(result.lfr, "nd", options.rankTolerance, model, true);
            CHECK(minimized.order() <= result.lfr.order());
            CHECK(verify(minimized, model, modelReference(model), true, {200, 3, 1e-9}).passed);
            checkInterconnections(model, result);

            if (method.rewrite && model.hasMatrix() && !model.hasSubstitutions() &&
                result.lfr.order() <= kExactColumnOrder) {
                RealizeOptions exact = options;
                exact.exact = true;
                const RealizeResult proved = realizeModel(model, exact);
                CHECK(proved.lfr.order() <= result.lfr.order());
                REQUIRE(proved.proof);
                CHECK(proved.proof->proved);
                CHECK(proved.check.passed);
            }
            if (std::string(method.name) == "none") noneOrder = result.lfr.order();
            if (method.neverWorseThanNone && noneOrder >= 0) CHECK(result.lfr.order() <= noneOrder);

            const std::string args = "realize " + file + " --normalize --json --no-timing -m " + method.name;
            const std::string first = test::runProgram(args).output;
            CHECK_THAT(first, Catch::Contains("\"max_relative_error\""));
            for (int run = 0; run < 2; ++run) CHECK(test::runProgram(args).output == first);  // 3 runs in all
        }
    }
}

TEST_CASE("the registry: unique names, a summary each, every option taken by some method", "[conformance]") {
    std::set<std::string> names;
    for (const auto& m : methods()) {
        CHECK(names.insert(m.name).second);
        CHECK(std::string(m.summary).size() > 10);
        CHECK((m.rewrite != nullptr) != (m.numerical != nullptr));
        CHECK(m.accepts(kTakesTryHard) == (m.search != nullptr));
        CHECK(&findMethod(m.name) == &m);
    }
    CHECK(methods().front().name == std::string("none"));  // the reference of neverWorseThanNone
    for (MethodOption o : {kTakesTryHard, kTakesSplit, kTakesOrder, kTakesCoefficients})
        CHECK(methodsTaking(o) != "no method");
    CHECK_THROWS_AS(findMethod("nosuch"), InputError);
}
