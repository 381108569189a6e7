// The lfrc program on bad inputs (clear message, non-zero exit, no crash) and its determinism.
#include <sys/wait.h>
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include "tests/support.hpp"

#include "lfrc/realize/driver/methods.hpp"

namespace {

using Run = lfrc::test::ProgramRun;
Run program(const std::string& args) { return lfrc::test::runProgram(args); }

std::string writeModel(const std::string& name, const std::string& json) {
    return lfrc::test::writeTestFile(name + ".json", json);
}

std::string model(const std::string& parameters, const std::string& entry) {
    return "{\"name\": \"t\", \"parameters\": [" + parameters + "], \"matrix\": [[\"" + entry + "\"]]}";
}

std::string example(const std::string& name) { return lfrc::test::examplePath(name); }

}  // namespace

TEST_CASE("bad inputs give a message that says where and why, and exit 1", "[cli]") {
    const std::string d = "{\"name\": \"d\", \"min\": 1, \"max\": 2}";
    struct Case {
        std::string label, json, expected;
    };
    std::vector<Case> cases{
        {"malformed", model(d, "d*(d+"), "column 6"},
        {"unknown", model(d, "d + q"), "unknown name 'q'"},
        {"sin", model(d, "sin(d)"), "function call 'sin(d)'"},
        {"sqrt", model(d, "d^(1/2)"), "not an integer"},
        {"exp", model(d, "2^d"), "a parameter in an exponent"},
        {"huge", model(d, "d^100000000"), "too large"},
        {"norange", model("{\"name\": \"d\", \"min\": 1}", "d"), "'max' is missing"},
        {"nonnumeric", model("{\"name\": \"d\", \"min\": \"one\", \"max\": 2}", "d"), "parameter 'd' min"},
        {"minmax", model("{\"name\": \"d\", \"min\": 3, \"max\": 2}", "d"), "min must be less than max"},
        {"json", "{\"parameters\": [\"d\"], \"matrix\": [[\"d\"]", "invalid JSON"},
    };
    for (const auto& c : cases) {
        INFO(c.label);
        Run r = program("realize " + writeModel(c.label, c.json));
        CHECK(r.status == 1);
        CHECK_THAT(r.output, Catch::Contains(c.expected) && Catch::Contains("lfrc: error: /tmp/lfrc-test-" + c.label));
    }
    Run pole = program("realize --normalize " + writeModel("pole", model(d, "1/(d - 3/2)")));
    CHECK(pole.status == 1);
    CHECK_THAT(pole.output, Catch::Contains("pole at the nominal point"));
    Run missing = program("realize /nonexistent/model.json");
    CHECK(missing.status == 1);
    CHECK_THAT(missing.output, Catch::Contains("cannot open"));
    CHECK(program("realize --method nosuch " + example("hecker_ex2_2")).status == 1);
}

TEST_CASE("exit statuses: 2 for a bad command line, 1 for an option a method does not take, 0 for --help", "[cli]") {
    for (const char* args : {"nosuchcommand", "realize --bogus x.json", "realize --samples 0 x.json", ""}) {
        INFO(args);
        CHECK(program(args).status == 2);
    }
    // eval prints values: it refuses what realize writes and prints of an LFR.
    for (const char* option : {"--tree t.svg", "-o x.m", "--print-matrix", "--show-form", "--no-timing"}) {
        INFO(option);
        CHECK(program("eval " + example("hecker_ex2_2") + " --at d=1.5 " + option).status == 2);
    }
    CHECK(program("eval " + example("hecker_ex2_2") + " --at d=1.5").status == 0);
    Run order = program("realize -m etd --order m " + example("hecker_rcam_a29"));
    CHECK(order.status == 1);
    CHECK_THAT(order.output,
               Catch::Contains("--order applies to the methods horner, parfrac, confrac, nasa, not to etd"));
    Run split = program("realize -m horner --split m/V " + example("hecker_rcam_a29"));
    CHECK(split.status == 1);
    CHECK_THAT(split.output, Catch::Contains("--split applies to the methods vs_etd"));
    Run exhaustive = program("realize -m horner --exhaustive " + example("hecker_rcam_a29"));
    CHECK(exhaustive.status == 1);
    CHECK_THAT(exhaustive.output, Catch::Contains("--exhaustive applies to the methods etd, not to horner"));
    Run both = program("realize -m etd --exhaustive --beam 2 " + example("hecker_rcam_a29"));
    CHECK(both.status == 1);
    CHECK_THAT(both.output, Catch::Contains("choose one of --beam and --exhaustive"));
    CHECK(program("--help").status == 0);
    CHECK(program("realize --help").status == 0);
    // Every method's name stands apart from its summary (the longest ran into it).
    const std::string help = program("realize --help").output;
    for (const auto& method : lfrc::realize::methods())
        CHECK_THAT(help, Catch::Contains(std::string(method.name) + "  "));
    CHECK_THAT(program("--help").output, Catch::Contains("130 interrupted"));
    Run version = program("--version");
    CHECK(version.status == 0);
    CHECK_THAT(version.output, Catch::StartsWith("lfrc "));
}

TEST_CASE("a mistyped command, option or name gets the closest known one", "[cli]") {
    Run command = program("realze " + example("hecker_ex2_2"));
    CHECK(command.status == 2);
    CHECK_THAT(command.output, Catch::Contains("'realze' is not a command (did you mean 'realize'?)"));
    Run option = program("compare " + example("hecker_ex2_2") + " --quik --budget=3 --samples 5");
    CHECK(option.status == 2);
    CHECK_THAT(option.output, Catch::Contains("compare has no option '--quik' (did you mean '--quick'?)"));
    CHECK_THAT(option.output, !Catch::Contains("--budget'") && !Catch::Contains("--samples'"));  // known ones
    CHECK_THAT(program("nothinglike " + example("hecker_ex2_2")).output, !Catch::Contains("did you mean"));
    const std::string d = "{\"name\": \"delta\", \"min\": 1, \"max\": 2}";
    Run name = program("realize " + writeModel("typo", model(d, "delta + detla")));
    CHECK(name.status == 1);
    CHECK_THAT(name.output, Catch::Contains("unknown name 'detla' (did you mean 'delta'?)"));
}

TEST_CASE("realize -m etd --exhaustive reports what its search tried, in text and JSON", "[cli]") {
    Run text = program("realize -m etd --exhaustive --minimize nd " + example("hecker_rcam_a29"));
    CHECK(text.status == 0);
    CHECK_THAT(text.output, Catch::Contains("order     11 "));  // written 21, after n-D 11 (greedy ETD: 14)
    CHECK_THAT(text.output, Catch::Contains("search    every step of the ETD at "));
    CHECK_THAT(text.output, Catch::Contains("(complete: the least written order of the ETD's steps)"));
    Run json = program("realize -m etd --exhaustive --json --no-timing " + example("hecker_rcam_a29"));
    CHECK(json.status == 0);
    CHECK_THAT(json.output, Catch::Contains("\"exhaustive\""));
    CHECK_THAT(json.output, Catch::Contains("\"complete\": true"));
}

TEST_CASE("realize --reduce-nodes says what the reduction at the nodes removed", "[cli]") {
    Run text = program("realize -m horner --normalize --reduce-nodes " + example("hecker_rcam_a29"));
    CHECK(text.status == 0);
    CHECK_THAT(text.output, Catch::Contains("order     15 "));
    CHECK_THAT(text.output, Catch::Contains("nodes     n-D reduction at "));
    Run json = program("realize -m horner --reduce-nodes --json --no-timing " + example("hecker_rcam_a29"));
    CHECK_THAT(json.output, Catch::Contains("\"reduce_nodes\""));
    Run numerical = program("realize -m nasa --reduce-nodes " + example("hecker_rcam_a29"));
    CHECK(numerical.status == 1);
    CHECK_THAT(numerical.output, Catch::Contains("--reduce-nodes applies to the symbolic methods"));
}

TEST_CASE("model files are read strictly", "[cli]") {
    Run typo =
        program("realize " + writeModel("typo", "{\"name\": \"t\", \"paramters\": [\"d\"], \"matrix\": [[\"d\"]]}"));
    CHECK(typo.status == 1);
    CHECK_THAT(typo.output, Catch::Contains("unknown key 'paramters' (did you mean 'parameters'?"));
    Run nom =
        program("realize " + writeModel("nom", model("{\"name\": \"d\", \"min\": 0, \"max\": 1, \"nom\": 0.5}", "d")));
    CHECK(nom.status == 1);
    CHECK_THAT(nom.output, Catch::Contains("unknown key 'nom' (did you mean 'nominal'?"));
    // E may be left out of a descriptor system: the identity.
    Run noE = program("realize --json --no-timing " +
                      writeModel("noE",
                                 "{\"name\": \"s\", \"parameters\": [\"d\"], \"system\": {\"A\": [[\"d - 2\"]], "
                                 "\"B\": [[\"1\"]], \"C\": [[\"1\"]], \"D\": [[\"0\"]]}}"));
    CHECK(noE.status == 0);
    CHECK_THAT(noE.output, Catch::Contains("\"name\": \"1/s\""));
}

TEST_CASE("the same input gives the same output, byte for byte", "[cli]") {
    for (const char* name : {"hecker_rcam_a29", "hecker_ex2_3"}) {
        for (const char* flags : {"", "--normalize", "--method written --normalize"}) {
            std::string args = std::string("realize --json --no-timing ") + flags + " " + example(name);
            // Several runs: GiNaC's term order changes with the address layout of each process.
            Run first = program(args);
            CHECK(first.status == 0);
            for (int k = 0; k < 3; ++k) CHECK(program(args).output == first.output);
        }
    }
}

TEST_CASE("JSON output carries the documented keys", "[cli]") {
    Run r = program("realize --json --normalize --method none " + example("hecker_ex2_3"));
    REQUIRE(r.status == 0);
    for (const char* key :
         {"\"model\"", "\"method\"", "\"normalized\": true", "\"order\": 5", "\"blocks\"", "\"rows\": 1", "\"cols\": 2",
          "\"M\"", "\"max_error\"", "\"seconds\"", "\"gamma\"", "\"alpha\"", "\"beta\""})
        CHECK_THAT(r.output, Catch::Contains(key));
    Run raw = program("realize --json --method none " + example("hecker_ex2_3"));
    CHECK_THAT(raw.output, Catch::Contains("\"name\": \"1\""));
}

TEST_CASE("option --tolerance turns a large error into exit status 3", "[cli]") {
    CHECK(program("realize --tolerance 1e-10 " + example("hecker_ex2_3")).status == 0);
    CHECK(program("realize --tolerance 1e-300 -e \"1/3 + d/7\" -p d").status == 3);
}

TEST_CASE("compare prints every method with the best row marked, and the bound", "[cli]") {
    Run r = program("compare --quick --no-timing " + example("hecker_ex3_7"));
    REQUIRE(r.status == 0);
    for (const auto& method : lfrc::realize::methods())
        CHECK_THAT(r.output, Catch::Contains(std::string("  ") + method.name) ||
                                 Catch::Contains(std::string("* ") + method.name));
    CHECK_THAT(r.output, Catch::Contains("lower bound 1"));
    CHECK(program("compare --quick --no-timing " + example("hecker_ex3_7")).output == r.output);
    Run json = program("compare --quick --json " + example("hecker_ex3_7"));
    CHECK_THAT(json.output, Catch::Contains("\"reduced_order\"") && Catch::Contains("\"best\": true"));
}

TEST_CASE("realize -m nasa prints the paper's maxtest beside the check; --order and --tryhard choose the order",
          "[cli]") {
    Run r = program("realize -m nasa --minimize nasa1d " + example("belcastro_generic"));
    REQUIRE(r.status == 0);
    CHECK_THAT(r.output, Catch::Contains("order     45  {x 9, y 24, z 12}"));  // [Belcastro et al., Table 1]
    CHECK_THAT(r.output, Catch::Contains("numerics  maxtest: coefficients to"));
    CHECK_THAT(program("realize -m nasa --order M " + example("belcastro_missile")).output,
               Catch::Contains("{alpha 4, M 7}"));
    Run json = program("realize -m nasa --tryhard --workers 1 --json " + example("belcastro_missile"));
    CHECK_THAT(json.output, Catch::Contains("\"parameter_order\": [\n    \"M\",\n    \"alpha\"\n  ]"));
    CHECK(program("realize -m nasa --minimize nasa2d " + example("belcastro_missile")).status == 1);
}

TEST_CASE("realize --exact prints M in rationals and the proof; refuses what it cannot do exactly", "[cli][exact]") {
    const Run exact = program("realize " + lfrc::test::examplePath("hecker_rcam_a29") +
                              " -m vs_etd --exact --normalize --minimize nd --json --no-timing");
    CHECK(exact.status == 0);
    CHECK_THAT(exact.output, Catch::Contains("\"order\": 11") && Catch::Contains("\"proved\": true") &&
                                 Catch::Contains("\"points\": 1125") && Catch::Contains("\"largest_bits\": 93"));
    const auto at = exact.output.find("\"exact\"");
    REQUIRE(at != std::string::npos);
    CHECK(exact.output.find('/', at) != std::string::npos);  // entries "p/q" (std::regex recurses per character)
    const Run summary = program("realize " + lfrc::test::examplePath("belcastro_generic") + " -m vs_etd --exact");
    CHECK_THAT(summary.output,
               Catch::Contains("exact     M in rationals") &&
                   Catch::Contains("proved: Fu(M, Delta) = G exactly at every point of a grid of 4752"));
    // --no-timing: the proof's line has no seconds, the summary is the same bytes on every run.
    const std::string untimed = "realize " + lfrc::test::examplePath("hecker_rcam_a29") + " --exact --no-timing";
    const Run once = program(untimed), twice = program(untimed);
    CHECK_THAT(once.output, Catch::Contains("make a proof\n"));
    CHECK(once.output == twice.output);
    const Run numerical = program("realize " + lfrc::test::examplePath("belcastro_generic") + " -m nasa --exact");
    CHECK(numerical.status == 1);
    CHECK_THAT(numerical.output, Catch::Contains("nasa is a numerical method"));
}

TEST_CASE("realize of an interconnection file: the connected system, its check, JSON out", "[cli][interconnection]") {
    const std::string loop = std::string(LFRC_EXAMPLES) + "/systems/uncertain_loop.json";
    const Run text = program("realize " + loop + " --normalize --no-timing");
    CHECK(text.status == 0);
    CHECK_THAT(text.output,
               Catch::Contains("order     6  {m 1, c 1, k 1, d 1 (complex), D 2 (full)} + integrator block "
                               "1/s of size 2"));
    CHECK_THAT(text.output, Catch::Contains("parameter d complex, in the disc of radius 0.2 about 1 - 0.1i"));
    CHECK_THAT(text.output, Catch::Contains("parameter m [0.8, 1.2] (nominal 1, normalized)"));
    CHECK_THAT(text.output, Catch::Contains("check     200 points (100 at s = j omega)"));
    CHECK_THAT(text.output, Catch::Contains("verified"));
    const Run json = program("realize " + loop + " --json --no-timing");
    CHECK(json.status == 0);
    CHECK_THAT(json.output, Catch::Contains("\"connected_order\": 6"));
    CHECK_THAT(json.output, Catch::Contains("\"kind\": \"full\""));
    const Run m = program("realize " + loop + " -o /tmp/lfrc_loop.m");
    CHECK(m.status == 0);
    CHECK_THAT(m.output, Catch::Contains("(MATLAB/Octave function lfrc_loop)"));
    const Run badName = program("realize " + loop + " -o /tmp/lfrc-loop.m");
    CHECK(badName.status == 1);
    CHECK_THAT(badName.output, Catch::Contains("is not a function name"));
    for (const char* command : {"compare", "bound", "metrics"}) {
        const Run other = program(std::string(command) + " " + loop);
        CHECK(other.status == 1);
        CHECK_THAT(other.output, Catch::Contains("an interconnection (it names 'subsystems'), not a model"));
    }
    const Run tree = program("realize " + loop + " --tree /tmp/lfrc_loop.svg");
    CHECK(tree.status == 1);
    CHECK_THAT(tree.output, Catch::Contains("takes no --tree"));
}

TEST_CASE("each exit status the README documents comes from a run that gives it", "[cli]") {
    // 5 (internal error) is a broken invariant, which no input gives; 130 (interrupted before any
    // result) is exercised by the interruption tests.
    struct Case {
        const char* args;
        int status;
        const char* says;
    };
    for (const Case& c :
         {Case{"realize -e x -p x", lfrc::kExitSuccess, "order     1"},
          Case{"realize /nonexistent/model.json", lfrc::kExitInputError, "cannot open the file"},
          Case{"realize -e x -p x --samples 0", lfrc::kExitCommandLine, "--samples: must be 1 to 1000000"},
          Case{"realize -e 10^400*x -p x", lfrc::kExitVerificationFailed, "exceed double precision"},
          Case{"realize -e 10^400*x+x^2 -p x --normalize", lfrc::kExitNumericalFailure, "cannot be normalized"}}) {
        INFO(c.args);
        const Run r = program(c.args);
        CHECK(r.status == c.status);
        CHECK_THAT(r.output, Catch::Contains(c.says));
    }
}
