// Uncertain systems (realize/lfr/system): names, interconnections against the same arithmetic on
// the values, and the closed loops of the mass-spring-damper minimized in one call.
#include <catch2/catch.hpp>
#include <complex>

#include "tests/support.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/system.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {

cas::Model massSpringDamper(bool descriptor) {
    cas::Model model(descriptor ? "msd_system" : "msd_matrices");
    model.addParameter("m", "0.8", "1.2");
    model.addParameter("c", "0.1", "0.3");
    model.addParameter("k", "1", "3");
    // [A B; C 0] of x = (position, velocity), u a force, y the position.
    if (descriptor)
        model.setSystem({{"1", "0"}, {"0", "m"}}, {{"0", "1"}, {"-k", "-c"}}, {{"0"}, {"1"}}, {{"1", "0"}}, {{"0"}});
    else model.setMatrix({{"0", "1", "0"}, {"-k/m", "-c/m", "1/m"}, {"1", "0", "0"}});
    return model;
}

System realized(const cas::Model& model, bool normalize = false) {
    RealizeOptions options;
    options.normalize = normalize;
    const RealizeResult r = realizeModel(model, options);
    REQUIRE(r.check.passed);
    return systemOf(model, r.lfr, r.normalized);
}

const ParameterValues kPoint{{"m", 0.9}, {"c", 0.25}, {"k", 2.5}};

std::complex<double> msdResponse(std::complex<double> s, double m = 0.9, double c = 0.25, double k = 2.5) {
    return 1.0 / (m * s * s + c * s + k);
}

// A random system of the given blocks, inputs and outputs, its parameters p0, p1, ... in [-1, 1].
System randomSystem(const std::vector<Block>& blocks, Index rows, Index cols, unsigned seed) {
    System s{randomLfr(blocks, rows, cols, seed), {}, {}, {}};
    for (int p = 0; p < 3; ++p) s.parameters.push_back({"p" + std::to_string(p), -1, 1, 0, std::nullopt});
    s.inputs = std::vector<std::string>(static_cast<std::size_t>(cols), "u");
    s.outputs = std::vector<std::string>(static_cast<std::size_t>(rows), "y");
    return s;
}

}  // namespace

TEST_CASE("the mass-spring-damper in feedback: order 3 after one call", "[system]") {
    const System G = realized(massSpringDamper(true));
    CHECK(G.dynamic());
    CHECK(G.inputs == std::vector<std::string>{"u1"});
    const System loop = minimal(feedback(G, gain(MatrixXd::Constant(1, 1, 2.0))));
    CHECK(loop.order() == 3);
    CHECK(loop.lfr.integratorSize() == 2);
    // y = G / (1 + 2 G) = 1 / (m s^2 + c s + k + 2), at 20 frequencies.
    std::vector<std::complex<double>> s;
    for (int k = 0; k < 20; ++k) s.emplace_back(0.0, 0.1 * (k + 1));
    const auto response = frequencyResponse(loop, s, kPoint);
    for (std::size_t k = 0; k < s.size(); ++k)
        CHECK(std::abs(response[k](0, 0) - msdResponse(s[k], 0.9, 0.25, 4.5)) < 1e-12);
}

TEST_CASE("the closed-loop matrix A - B K C of the matrices [A B; C 0]: order 3 after one call", "[system]") {
    // The static LFR of [A B; C 0] with its last input and output closed through -K: A - B K C.
    const System ABC = realized(massSpringDamper(false));
    const double K = 2;
    const System closed = minimal(lft(ABC, gain(MatrixXd::Constant(1, 1, -K)), 1, 1));
    CHECK(closed.lfr.rows() == 2);
    CHECK(closed.lfr.cols() == 2);
    CHECK(closed.order() == 3);
    const Eigen::MatrixXcd value = evaluate(closed, kPoint);
    Eigen::Matrix2d expected;
    expected << 0, 1, -(2.5 + K) / 0.9, -0.25 / 0.9;
    CHECK((value - expected.cast<std::complex<double>>()).norm() < 1e-12);
    // A, B realized apart (method none) and composed: A - B K C is order 5 as written, 3 after minimal.
    auto part = [](const std::string& name, const std::vector<std::vector<std::string>>& entries) {
        cas::Model model(name);
        model.addParameter("m", "0.8", "1.2");
        model.addParameter("c", "0.1", "0.3");
        model.addParameter("k", "1", "3");
        model.setMatrix(entries);
        RealizeOptions none;
        none.method = "none";
        return systemOf(model, realizeModel(model, none).lfr, false);
    };
    const System A = part("A", {{"0", "1"}, {"-k/m", "-c/m"}}), B = part("B", {{"0"}, {"1/m"}});
    const System composed = A - B * gain(MatrixXd::Constant(1, 1, K)) * gain((MatrixXd(1, 2) << 1, 0).finished());
    CHECK(composed.order() == 5);
    const System reduced = minimal(composed);
    CHECK(reduced.order() == 3);
    CHECK((evaluate(reduced, kPoint) - expected.cast<std::complex<double>>()).norm() < 1e-12);
}

TEST_CASE("interconnections equal the same arithmetic on the values", "[system]") {
    const System a = randomSystem({{0, 2}, {1, 1}}, 2, 2, 3), b = randomSystem({{1, 2}, {2, 1}}, 2, 2, 4);
    const System small = randomSystem({{2, 1}}, 2, 2, 5);
    const ParameterValues at{{"p0", 0.3}, {"p1", -0.4}, {"p2", 0.7}};
    const Eigen::MatrixXcd A = evaluate(a, at), B = evaluate(b, at), I = Eigen::MatrixXcd::Identity(2, 2);
    const Eigen::MatrixXcd S = evaluate(small, at);
    auto near = [](const Eigen::MatrixXcd& x, const Eigen::MatrixXcd& y) {
        return (x - y).norm() < 1e-10 * (1 + y.norm());
    };
    CHECK(near(evaluate(series(a, b), at), B * A));
    CHECK(near(evaluate(a * b, at), A * B));
    CHECK(near(evaluate(a + b, at), A + B));
    CHECK(near(evaluate(a - b, at), A - B));
    CHECK(near(evaluate(feedback(a, b), at), (I + A * B).inverse() * A));
    CHECK(near(evaluate(feedback(a, b, +1), at), (I - A * B).inverse() * A));
    CHECK(near(evaluate(inverse(a), at), A.inverse()));
    Eigen::MatrixXcd side(2, 4), stacked(4, 2), diagonal = Eigen::MatrixXcd::Zero(4, 4);
    side << A, B;
    stacked << A, B;
    diagonal.topLeftCorner(2, 2) = A;
    diagonal.bottomRightCorner(2, 2) = B;
    CHECK(near(evaluate(horizontal(a, b), at), side));
    CHECK(near(evaluate(vertical(a, b), at), stacked));
    CHECK(near(evaluate(append(a, b), at), diagonal));
    // The star product with one channel each way: a's last input from small's first output, small's
    // first input from a's last output; Fl(a, small) = a11 + a12 s11 (1 - a22 s11)^-1 a21 for the loop, plus
    // small's own channel through.
    const System star = lft(a, small, 1, 1);
    REQUIRE(star.lfr.rows() == 2);
    REQUIRE(star.lfr.cols() == 2);
    const std::complex<double> loop = 1.0 - A(1, 1) * S(0, 0);
    const Eigen::MatrixXcd G = evaluate(star, at);
    CHECK(std::abs(G(0, 0) - (A(0, 0) + A(0, 1) * S(0, 0) * A(1, 0) / loop)) < 1e-10);
    CHECK(std::abs(G(1, 1) - (S(1, 1) + S(1, 0) * A(1, 1) * S(0, 1) / loop)) < 1e-10);
    // The parameters are joined by name: p1 is one parameter of the series.
    CHECK(series(a, b).parameters.size() == 3);
    CHECK(series(a, b).lfr.parameterSize(1) == 3);
}

TEST_CASE("connect by signal names is feedback where the names say so", "[system]") {
    const System G = realized(massSpringDamper(true));
    System plant = G;
    plant.inputs = {"u"};
    plant.outputs = {"y"};
    const System controller = gain(MatrixXd::Constant(1, 1, 2.0), {"e"}, {"v"});
    const System junction = gain((MatrixXd(1, 2) << 1, -1).finished(), {"r", "y"}, {"e"});
    System force = gain(MatrixXd::Identity(1, 1), {"v"}, {"u"});
    const System loop = minimal(connect({plant, controller, junction, force}, {"r"}, {"y"}));
    CHECK(loop.order() == 3);
    const std::complex<double> s(0.0, 1.3);
    // y = 2 G / (1 + 2 G) = 2 / (m s^2 + c s + k + 2).
    CHECK(std::abs(evaluate(loop, kPoint, s)(0, 0) - 2.0 * msdResponse(s, 0.9, 0.25, 4.5)) < 1e-12);
    CHECK_THROWS_WITH(connect({plant, controller}, {"r"}, {"y"}),
                      Catch::Contains("'r' is not an input of the systems"));
    CHECK_THROWS_WITH(connect({plant, controller, junction}, {"r"}, {"y"}),
                      Catch::Contains("the input 'u' is driven by no output"));
    CHECK_THROWS_WITH(connect({plant, controller, junction, force}, {"r"}, {"yy"}),
                      Catch::Contains("did you mean 'y'"));
    CHECK_THROWS_WITH(connect({plant, controller, junction, force}, {"r", "r"}, {"y"}), Catch::Contains("named twice"));
    // A tolerance outside (0, 1) is refused: NaN would remove every direction (order 0, a wrong LFR).
    for (double bad : {std::nan(""), 0.0, -1.0, 1.0}) CHECK_THROWS_AS(minimal(loop, bad), InputError);
}

TEST_CASE("the hand-off to mu analysis: N with 1/s closed, blk, and Fu(N, Delta) = G", "[system]") {
    const System G = realized(massSpringDamper(true), true);
    const System loop = minimal(feedback(G, gain(MatrixXd::Constant(1, 1, 2.0))));
    const std::complex<double> s(0.0, 0.8);
    const MuProblem mu = muProblem(loop, s);
    REQUIRE(mu.blk.rows() == 3);
    CHECK(mu.blk.col(0).sum() == -3);
    CHECK(mu.blk.col(1).isZero());
    CHECK(mu.blockNames == std::vector<std::string>{"m", "c", "k"});
    // Fu(N, diag(t)) at the coordinates t of the point is G there.
    Eigen::VectorXcd t(3);
    for (int k = 0; k < 3; ++k) {
        const auto& p = loop.parameters[k];
        t[k] = p.normalization->inverse(kPoint.at(p.name).real());
    }
    const Index r = 3;
    const Eigen::MatrixXcd& N = mu.N;
    const Eigen::MatrixXcd Dt = t.asDiagonal();
    const Eigen::MatrixXcd value =
        N.bottomRightCorner(1, 1) +
        N.bottomLeftCorner(1, r) * Dt *
            (Eigen::MatrixXcd::Identity(r, r) - N.topLeftCorner(r, r) * Dt).lu().solve(N.topRightCorner(r, 1));
    CHECK(std::abs(value(0, 0) - msdResponse(s, 0.9, 0.25, 4.5)) < 1e-12);
    CHECK_THROWS_WITH(muProblem(realized(massSpringDamper(true)), s), Catch::Contains("needs the system normalized"));
    CHECK_THROWS_AS(muProblem(loop), InputError);  // a dynamic system: N at a frequency
}

TEST_CASE("usubs, evaluation and the refusals of systems", "[system]") {
    const System G = realized(massSpringDamper(true), true);
    const System fixed = substitute(G, {{"m", 0.9}});
    CHECK(fixed.parameters.size() == 2);
    CHECK(fixed.parameters[0].name == "c");
    CHECK(fixed.order() == 2);
    const std::complex<double> s(0.2, 0.7);
    CHECK(std::abs(evaluate(fixed, {{"c", 0.25}, {"k", 2.5}}, s)(0, 0) - msdResponse(s)) < 1e-12);
    CHECK(std::abs(evaluate(G, kPoint, s)(0, 0) - msdResponse(s)) < 1e-12);  // physical values of a normalized system
    CHECK_THROWS_AS(evaluate(G, kPoint), InputError);                        // a dynamic system needs s
    CHECK_THROWS_WITH(evaluate(G, {{"kk", 1.0}}, s), Catch::Contains("did you mean 'k'"));
    CHECK_THROWS_AS(feedback(G, gain(MatrixXd::Identity(2, 2))), InputError);
    // Different ranges for one name cannot be joined.
    System other = realized(massSpringDamper(true));
    CHECK_THROWS_WITH(series(G, other), Catch::Contains("the parameter 'm'"));
    // An algebraic loop of gain 1 is not well-posed.
    CHECK_THROWS_AS(feedback(gain(MatrixXd::Identity(1, 1)), gain(MatrixXd::Identity(1, 1)), +1), NumericalError);
}

TEST_CASE("a complex parameter (ucomplex): its kind in Delta, blk, evaluation at complex values", "[system]") {
    const System d = uncertainComplex("d", 2.0, 0.5);
    REQUIRE(d.lfr.blocks().size() == 1);
    CHECK(d.lfr.blocks()[0].kind == BlockKind::Complex);
    CHECK(d.parameters[0].kind == BlockKind::Complex);
    // 3 / (1 + 3 d) and d^2 at a complex d inside the disc, by the LFR of each loop.
    const std::complex<double> at(2.1, -0.3);
    const System loop = feedback(gain(MatrixXd::Constant(1, 1, 3.0)), d);
    CHECK(std::abs(evaluate(loop, {{"d", at}})(0, 0) - 3.0 / (1.0 + 3.0 * at)) < 1e-12);
    const System square = minimal(d * d);
    CHECK(square.order() == 2);
    CHECK(std::abs(evaluate(square, {{"d", at}})(0, 0) - at * at) < 1e-12);
    // mussv's row of a repeated complex scalar is [r 0]; Fu(N, t I) = d^2 at t = (d - 2) / 0.5.
    const MuProblem mu = muProblem(square);
    REQUIRE(mu.blk.rows() == 1);
    CHECK(mu.blk(0, 0) == 2);
    CHECK(mu.blk(0, 1) == 0);
    const std::complex<double> t = (at - 2.0) / 0.5;
    const Eigen::MatrixXcd& N = mu.N;
    const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(2, 2);
    const std::complex<double> value =
        (N.bottomRightCorner(1, 1) +
         N.bottomLeftCorner(1, 2) * t * (I - N.topLeftCorner(2, 2) * t).lu().solve(N.topRightCorner(2, 1)))(0, 0);
    CHECK(std::abs(value - at * at) < 1e-12);
    // usubs at a real value closes the block; a real parameter takes no complex value; the kinds of
    // one name must agree.
    CHECK(std::abs(evaluate(substitute(loop, {{"d", 2.2}}), {})(0, 0) - 3.0 / 7.6) < 1e-12);
    const System real = realized(massSpringDamper(false), true);
    CHECK_THROWS_WITH(evaluate(real, {{"m", std::complex<double>(1, 0.1)}}), Catch::Contains("is a real parameter"));
    System named = d;
    named.parameters[0].name = "m";
    CHECK_THROWS_WITH(append(named, real), Catch::Contains("the parameter 'm' is complex"));
    CHECK_THROWS_AS(uncertainComplex("e", 1.0, 0.0), InputError);
    CHECK_THROWS_AS(uncertainComplex("", 1.0, 1.0), InputError);
    CHECK_THROWS_AS(uncertainComplex("e", std::nan(""), 1.0), InputError);
}

TEST_CASE("a complex parameter with a complex nominal: M real, N centred for mussv", "[system]") {
    const std::complex<double> c(2.0, 0.3);
    const System d = uncertainComplex("d", c, 0.5);
    CHECK(d.lfr.M().allFinite());  // real: the imaginary part is in the coordinate's centre
    CHECK(d.parameters[0].complexNominal() == c);
    CHECK(std::abs(d.parameters[0].nominalCoordinate() - std::complex<double>(0, 0.6)) < 1e-15);
    // At its nominal (no value given) the system is c; d^2 / (1 + d) at a point of the disc.
    CHECK(std::abs(evaluate(d, {})(0, 0) - c) < 1e-15);
    const System f = minimal(feedback(d * d, gain(MatrixXd::Constant(1, 1, 1.0)) * inverse(d), -1));
    const std::complex<double> at = c + std::polar(0.45, 2.0);
    const std::complex<double> expected = at * at / (1.0 + at);
    CHECK(std::abs(evaluate(f, {{"d", at}})(0, 0) - expected) < 1e-12);
    // mussv's N: a disc about 0, |t| <= 1, t = (d - c) / radius; N is complex.
    const MuProblem mu = muProblem(f);
    CHECK(mu.N.imag().norm() > 0.1);
    const Index n = mu.N.rows() - 1;
    REQUIRE(mu.blk.rows() == 1);
    CHECK(mu.blk(0, 0) == n);
    const std::complex<double> t = (at - c) / 0.5;
    const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(n, n);
    const std::complex<double> value =
        (mu.N.bottomRightCorner(1, 1) +
         mu.N.bottomLeftCorner(1, n) * t * (I - mu.N.topLeftCorner(n, n) * t).lu().solve(mu.N.topRightCorner(n, 1)))(0,
                                                                                                                     0);
    CHECK(std::abs(value - expected) < 1e-12);
    // usubs at a real value; the same name with another nominal is another parameter.
    CHECK(std::abs(evaluate(substitute(d, {{"d", 2.2}}), {})(0, 0) - 2.2) < 1e-15);
    CHECK_THROWS_WITH(append(d, uncertainComplex("d", 2.0, 0.5)), Catch::Contains("about 2 + 0.3i"));
    CHECK_THROWS_AS(uncertainComplex("e", {1.0, std::nan("")}, 1.0), InputError);
}

TEST_CASE("a full complex block (ultidyn): not reduced, blk [r r], evaluated with its matrix", "[system]") {
    const System D = uncertainFull("D", 2, 2, 0.5);
    CHECK(D.lfr.blocks()[0].kind == BlockKind::Full);
    // Multiplicative uncertainty on a 2 x 2 gain in feedback: K (I + Delta), ||Delta|| <= 0.5, closed by -I.
    MatrixXd K(2, 2);
    K << 1.0, 0.3, -0.2, 0.8;
    const System plant = gain(K) * (gain(MatrixXd::Identity(2, 2)) + D);
    const System loop = minimal(feedback(plant, gain(MatrixXd::Identity(2, 2))));
    CHECK(loop.order() == 2);  // the full block is kept whole
    Eigen::MatrixXcd delta(2, 2);
    delta << std::complex<double>(0.3, 0.1), -0.2, std::complex<double>(0, 0.25), 0.1;
    const Eigen::MatrixXcd open = K.cast<std::complex<double>>() * (Eigen::MatrixXcd::Identity(2, 2) + delta);
    const Eigen::MatrixXcd expected = (Eigen::MatrixXcd::Identity(2, 2) + open).inverse() * open;
    CHECK((evaluate(loop, {}, std::nullopt, {{"D", delta}}) - expected).norm() < 1e-12);
    CHECK((evaluate(loop, {}) - (MatrixXd::Identity(2, 2) + K).inverse() * K).norm() < 1e-12);  // nominal 0
    // mussv: [2 2] per occurrence; D used twice is two blocks.
    CHECK(muProblem(loop).blk == (Eigen::MatrixXi(1, 2) << 2, 2).finished());
    const System twice = D * D;
    REQUIRE(twice.lfr.blocks().size() == 2);
    CHECK(muProblem(twice).blk == (Eigen::MatrixXi(2, 2) << 2, 2, 2, 2).finished());
    CHECK((evaluate(twice, {}, std::nullopt, {{"D", delta}}) - delta * delta).norm() <
          1e-12);  // Delta itself, of norm <= 0.5
    CHECK(minimal(twice).order() == 4);
    CHECK_THROWS_WITH(evaluate(loop, {{"D", 0.1}}), Catch::Contains("is a full block"));
    CHECK_THROWS_WITH(evaluate(loop, {}, std::nullopt, {{"D", Eigen::MatrixXcd::Zero(3, 3)}}),
                      Catch::Contains("must be 2 x 2"));
    CHECK_THROWS_AS(substitute(loop, {{"D", 0.0}}), InputError);
    CHECK_THROWS_AS(uncertainFull("E", 0, 1), InputError);
}

TEST_CASE("a full block that is not square sits in a square one: same values, blk [k k]", "[system]") {
    // y = K1 u + W (K2 u), W 1 x 2 with ||W|| <= 0.3.
    const System W = uncertainFull("W", 1, 2, 0.3);
    CHECK(W.lfr.rows() == 1);
    CHECK(W.lfr.cols() == 2);
    MatrixXd K1(1, 1), K2(2, 1);
    K1 << 1.5;
    K2 << 1.0, -2.0;
    const System G = minimal(gain(K1) + W * gain(K2));
    CHECK(G.order() == 2);
    Eigen::MatrixXcd w(1, 2);
    w << std::complex<double>(0.1, 0.2), -0.15;
    const std::complex<double> expected = 1.5 + (w * K2.cast<std::complex<double>>())(0, 0);
    CHECK(std::abs(evaluate(G, {}, std::nullopt, {{"W", w}})(0, 0) - expected) < 1e-12);
    Eigen::MatrixXcd padded = Eigen::MatrixXcd::Zero(2, 2);
    padded.topRows(1) = w;
    padded(1, 0) = 7.0;  // the added row meets zeros of M
    CHECK(std::abs(evaluate(G, {}, std::nullopt, {{"W", padded}})(0, 0) - expected) < 1e-12);
    CHECK(muProblem(G).blk == (Eigen::MatrixXi(1, 2) << 2, 2).finished());
    CHECK_THROWS_WITH(evaluate(G, {}, std::nullopt, {{"W", Eigen::MatrixXcd::Zero(2, 1)}}),
                      Catch::Contains("must be 1 x 2"));
}
