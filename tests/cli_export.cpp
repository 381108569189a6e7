// The program's exports and evaluation: -o files, --tree, --print-matrix, compare -o/--plot, eval.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "tests/support.hpp"

namespace {

using lfrc::test::runProgram;
std::string example(const std::string& name) { return lfrc::test::examplePath(name); }

using lfrc::test::readFile;

}  // namespace

TEST_CASE("realize -o writes .m, .mat and .json; a bad extension is refused before any work", "[cli][export]") {
    const auto run =
        runProgram("realize " + example("hecker_rcam_a29") +
                   " -m vs_etd --normalize --minimize nd -o /tmp/lfrc_test_a29.m -o /tmp/lfrc-test-a29.mat "
                   "-o /tmp/lfrc-test-a29.json --tree /tmp/lfrc-test-a29.svg --print-matrix");
    REQUIRE(run.status == 0);
    CHECK_THAT(run.output, Catch::Contains("written   /tmp/lfrc_test_a29.m (MATLAB/Octave function lfrc_test_a29)"));
    CHECK_THAT(run.output, Catch::Contains("written   /tmp/lfrc-test-a29.mat (MAT-file v5)"));
    CHECK_THAT(run.output, Catch::Contains("rows: the Delta coordinates by block"));
    CHECK_THAT(readFile("/tmp/lfrc_test_a29.m"), Catch::Contains("result.Fu = @(varargin)"));
    CHECK(readFile("/tmp/lfrc-test-a29.mat").substr(0, 6) == "MATLAB");
    CHECK_THAT(readFile("/tmp/lfrc-test-a29.json"), Catch::Contains("\"order\": 11"));
    CHECK_THAT(readFile("/tmp/lfrc-test-a29.svg"), Catch::Contains("<svg"));

    const auto bad = runProgram("realize " + example("hecker_rcam_a29") + " -o /tmp/lfrc-test-a29.xlsx");
    CHECK(bad.status == 1);
    CHECK_THAT(bad.output, Catch::Contains("no format from its extension"));
    const auto numerical =
        runProgram("realize " + example("belcastro_missile") + " -m nasa --tree /tmp/lfrc-test-n.svg");
    CHECK(numerical.status == 1);
    CHECK_THAT(numerical.output, Catch::Contains("hands on no rewritten form"));
}

TEST_CASE("eval: the model and the LFR side by side, realized here or read from --lfr", "[cli][eval]") {
    const auto here = runProgram("eval " + example("hecker_rcam_a29") + " -m etd --normalize --at m=120000,V=80");
    REQUIRE(here.status == 0);
    CHECK_THAT(here.output, Catch::Contains("Xcg, Zcg at their nominal values"));
    CHECK_THAT(here.output, Catch::Contains("m = 120000, V = 80, Xcg = 1.525"));
    REQUIRE(runProgram("realize " + example("hecker_rcam_a29") + " -m vs_etd -o /tmp/lfrc-test-eval.json").status == 0);
    const auto json = runProgram("eval " + example("hecker_rcam_a29") +
                                 " --lfr /tmp/lfrc-test-eval.json --at m=120000,V=80,Xcg=1.2,Zcg=0.3 --json");
    REQUIRE(json.status == 0);
    CHECK_THAT(json.output, Catch::Contains("\"method\": \"vs_etd\""));
    CHECK_THAT(json.output, Catch::Matches("(.|\\n)*\"relative_error\": [0-9.]+e-1[4-9](.|\\n)*"));

    // A descriptor model at s on the imaginary axis.
    const auto roll =
        runProgram("eval " + example("hecker_roll_descriptor") + " -m etd --normalize --at v=50 --s 0.5j");
    REQUIRE(roll.status == 0);
    CHECK_THAT(roll.output, Catch::Contains("s = 0+0.5j"));
    CHECK_THAT(roll.output, Catch::Matches("(.|\\n)*error +[0-9.]+e-1[3-9] absolute(.|\\n)*"));

    struct Case {
        std::string args, expected;
    };
    for (const auto& c : std::vector<Case>{
             {example("hecker_rcam_a29") + " --at q=1", "'q' is not a parameter"},
             {example("hecker_rcam_a29") + " --at m", "is not name=value"},
             {example("hecker_rcam_a29") + " --at m=1 --s 1j", "has no Laplace variable"},
             {example("hecker_roll_descriptor") + " --at v=50", "evaluated at a Laplace variable"},
             {example("hecker_roll_descriptor") + " --at v=50 --s 1k", "is not a number like"},
             {example("hecker_roll_descriptor") + " --at v=50 --s 0", "pole of the integrator"},
             {example("belcastro_missile") + " --at M=3 --lfr /tmp/lfrc-test-eval.json", "is of the model"},
             {example("hecker_rcam_a29") + " --at m=1 --lfr " +
                  lfrc::test::writeTestFile("broken.json", "{\"model\": \"hecker_rcam_a29\", \"M\": [1,"),
              "not JSON"},
         }) {
        const auto run = runProgram("eval " + c.args);
        INFO(c.args);
        CHECK(run.status == 1);
        CHECK_THAT(run.output, Catch::Contains(c.expected));
    }
}

TEST_CASE("compare writes the best row with -o and draws --plot", "[cli][export]") {
    const auto run = runProgram("compare " + example("hecker_ex3_4") +
                                " --quick -o /tmp/lfrc_test_best.m --plot /tmp/lfrc-test-plot.svg");
    REQUIRE(run.status == 0);
    CHECK_THAT(run.output,
               Catch::Contains("written /tmp/lfrc_test_best.m (MATLAB/Octave function lfrc_test_best): the best row"));
    CHECK_THAT(readFile("/tmp/lfrc-test-plot.svg"), Catch::Contains("<svg"));
    CHECK_THAT(readFile("/tmp/lfrc_test_best.m"), Catch::Contains("result.normalized = true"));
}
