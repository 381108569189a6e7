// Interconnection files realized (realize/driver/interconnection): the worked example connected,
// minimized and checked against the connected models; parts that do not fit are refused by name.
#include <catch2/catch.hpp>

#include "tests/support.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/driver/interconnection.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {
const std::string kLoop = std::string(LFRC_EXAMPLES) + "/systems/uncertain_loop.json";
}  // namespace

TEST_CASE("the worked example: order 6 with real, complex, full and integrator blocks, verified", "[interconnection]") {
    const cas::Interconnection x = cas::readInterconnectionFile(kLoop);
    for (bool normalize : {false, true}) {
        RealizeOptions options;
        options.normalize = normalize;
        const InterconnectionResult r = realizeInterconnection(x, options);
        CHECK(r.system.order() == 6);
        CHECK(r.system.lfr.integratorSize() == 2);
        CHECK(r.system.lfr.constantSize() == (normalize ? 0 : 3));
        REQUIRE(r.parts.size() == 3);  // the plant and the two gains
        CHECK(r.parts[0].second.lfr.order() == 3);
        CHECK(r.check.passed);
        CHECK(r.check.samples == 200);
        CHECK(r.check.frequencies == 100);
        CHECK(r.check.maxRelativeError < 1e-12);
        if (!normalize) continue;  // mu analysis needs |t| <= 1
        const MuProblem mu = muProblem(r.system, std::complex<double>(0, 1.5));
        CHECK(mu.blockNames == std::vector<std::string>{"m", "c", "k", "d", "D"});
        CHECK(mu.blk.bottomRows(2) == (Eigen::MatrixXi(2, 2) << 1, 0, 2, 2).finished());
    }
}

TEST_CASE("the check fails a wrong system: it compares with the models, not with itself", "[interconnection]") {
    const cas::Interconnection x = cas::readInterconnectionFile(kLoop);
    const InterconnectionResult r = realizeInterconnection(x, {});
    System wrong = r.system;
    Eigen::MatrixXd M = wrong.lfr.M();
    M(M.rows() - 1, M.cols() - 1) += 1e-6;  // D of the loop
    wrong.lfr = Lfr(M, wrong.lfr.blocks(), wrong.lfr.rows(), wrong.lfr.cols());
    const InterconnectionCheck check = checkInterconnection(x, wrong, 20, 1);
    CHECK_FALSE(check.passed);
    CHECK(check.maxRelativeError > 1e-7);
}

TEST_CASE("a subsystem whose signals do not fit is refused by its name", "[interconnection]") {
    cas::Interconnection x = cas::readInterconnectionFile(kLoop);
    x.subsystems[0].outputs = {"x"};
    CHECK_THROWS_WITH(realizeInterconnection(x, {}), Catch::Contains("subsystem 'plant'"));
    x = cas::readInterconnectionFile(kLoop);
    x.subsystems[1].inputs = {"u", "e"};
    CHECK_THROWS_WITH(realizeInterconnection(x, {}), Catch::Contains("subsystem 'actuator'") &&
                                                         Catch::Contains("a complex parameter is a 1 x 1 system"));
    x = cas::readInterconnectionFile(kLoop);
    x.outputs = {"xx"};
    CHECK_THROWS_WITH(realizeInterconnection(x, {}), Catch::Contains("did you mean 'x'"));
}
