// The cases of "never a wrong answer that looks right": each gives a verified result or a clear
// failure with a non-zero exit status.
#include <catch2/catch.hpp>
#include <fstream>

#include "tests/support.hpp"

namespace {
using lfrc::test::runProgram;

std::string writeModel(const std::string& name, const std::string& json) {
    return lfrc::test::writeTestFile("verification-" + name + ".json", json);
}

std::string oneParameter(const std::string& range, const std::string& entry) {
    return "{\"name\": \"t\", \"parameters\": [{\"name\": \"x\", " + range + "}], \"matrix\": [[\"" + entry + "\"]]}";
}

std::string example(const std::string& name) { return lfrc::test::examplePath(name); }
}  // namespace

TEST_CASE("a check with nothing checked fails", "[cli][verification]") {
    const auto r = runProgram("realize -e \"1e400*x\" -p x --json");
    CHECK(r.status == 3);
    CHECK_THAT(r.output, Catch::Contains("\"verified\": false") && Catch::Contains("not finite"));
    // A 1000-digit literal is refused by the reader, with the limit.
    const auto digits = runProgram("realize -e \"" + std::string(1000, '7') + "*x\" -p x");
    CHECK(digits.status == 1);
    CHECK_THAT(digits.output, Catch::Contains("too long (at most 400)"));
    // A range at the edge of doubles: the samples stay finite.
    const auto wide = runProgram("realize -e x -p x:-1e308:1e308 --json");
    CHECK(wide.status == 0);
    CHECK_THAT(wide.output, Catch::Contains("\"samples\": 200") && Catch::Contains("\"verified\": true"));
    for (const char* args : {"compare --samples 0 --quick", "compare --samples -5 --quick", "realize --samples 0"}) {
        INFO(args);
        CHECK(runProgram(std::string(args) + " " + example("hecker_ex3_4")).status == 2);
    }
    for (const char* option :
         {"--tolerance nan", "--tolerance -1", "--tolerance 1", "--rank-tol 2", "--svd-tol nan", "--max-error 2"}) {
        INFO(option);
        const auto refused = runProgram(std::string("realize -e x -p x ") + option);
        CHECK(refused.status == 1);
        CHECK_THAT(refused.output, Catch::Contains("must be a number in (0, 1)"));
    }
}

TEST_CASE("compare never ranks a failed row", "[cli][verification]") {
    const auto x30 =
        runProgram("compare --quick --no-timing " + writeModel("x30", oneParameter("\"min\": 1, \"max\": 10", "x^30")));
    CHECK(x30.status == 3);
    CHECK_THAT(x30.output,
               Catch::Contains("failed: relative error") && Catch::Contains("no method gave a verified LFR"));
    CHECK_THAT(x30.output, !Catch::Contains("* ") && !Catch::Contains("gap"));
    const auto negative = runProgram("compare --quick --no-timing --json " +
                                     writeModel("negative", oneParameter("\"min\": 0.001, \"max\": 1", "x^-40 + x")));
    CHECK(negative.status == 3);
    CHECK_THAT(negative.output, Catch::Contains("\"verified\": false") && !Catch::Contains("\"best\": true"));
    // As realized (not normalized) both verify. (x^-120 + x, the reported case, behaves alike; its exact
    // lower bound takes a minute, a matter of the bound.)
    CHECK(runProgram("realize -e x^30 -p x:1:10 --minimize nd").status == 0);
    CHECK(runProgram("realize " + writeModel("negative", oneParameter("\"min\": 0.001, \"max\": 1", "x^-40 + x")))
              .status == 0);
}

TEST_CASE("the td row of the aircraft entry verifies", "[cli][verification]") {
    const std::string model =
        R"json({"name":"td_repro","parameters":[{"name":"m","min":100000,"max":150000,"nominal":125000},)json"
        R"json({"name":"V","min":70,"max":90,"nominal":80},{"name":"Xcg","min":1,"max":2.05,"nominal":1.525},)json"
        R"json({"name":"Zcg","min":0,"max":1.39,"nominal":0.695}],"constants":{"Sw":"260","g":"9.81","rho":"1.225"},)json"
        R"json("definitions":[{"name":"Cw","value":"m*g/(1/2*rho*V^2*Sw)"},{"name":"a","value":"-Cw^2 - 6*Zcg - Xcg*Zcg"}],)json"
        R"json("matrix":[["0.061601*a/(Cw*V)"]]})json";
    const std::string path = writeModel("td_repro", model);
    for (const char* flags : {"", "--normalize", "--normalize --minimize nd"}) {
        INFO(flags);
        const auto r = runProgram(std::string("realize -m td --tolerance 1e-10 ") + flags + " " + path);
        CHECK(r.status == 0);
    }
    const auto compare = runProgram("compare --quick --no-timing " + path);
    CHECK(compare.status == 0);
    CHECK_THAT(compare.output,
               !Catch::Contains("failed") && Catch::Contains("gap of the best row to the lower bound: 0"));
}

TEST_CASE("high degrees: verified or refused, never a small order with a large error", "[cli][verification]") {
    CHECK(runProgram("realize -e x^20 -p x:1:10 --minimize nd --tolerance 1e-10").status == 0);
    CHECK(runProgram("realize -e x^30 -p x:1:10 --tolerance 1e-10").status == 0);
    const auto normalized = runProgram("realize -e x^30 -p x:1:10 --normalize --minimize nd --json");
    CHECK(normalized.status == 3);
    CHECK_THAT(normalized.output, Catch::Contains("\"verified\": false") && !Catch::Contains("\"order\": 1,"));
    // A minimization that loses accuracy is undone, not printed as a result.
    // (x^30 + x^29 as written, order 59: above the floor 30, where the minimization is not tried.)
    const auto undone = runProgram("realize -e x^30+x^29 -p x:1:10 -m none --minimize nd --rank-tol 0.5 --json");
    CHECK(undone.status == 0);
    CHECK_THAT(undone.output, Catch::Contains("\"order\": 59") && Catch::Contains("the minimization lost accuracy"));
    // The LFR kept is checked whole again: a user's dense solve at 10 of its points, as without --minimize.
    CHECK_THAT(undone.output, Catch::Contains("\"dense_samples\": 10"));
}

TEST_CASE("numbers near the ends of the double range: verified or a true message, never a signal",
          "[cli][verification]") {
    // 10^300 beside 10^-30: GiNaC's normal form scales the denominator to 10^30 (x + 1), and the SVD
    // of Morton's step met 10^330 (SIGBUS in Eigen's BDCSVD); the ETD printed "M not finite".
    for (const char* method : {"morton", "best", "etd", "nasa", "none", "td", "lht"}) {
        const auto run = runProgram("realize -e \"(1e300 + 1e-30)/(x+1)\" -p x:0.5:1.5 -m " + std::string(method));
        INFO(method << ": " << run.output);
        CHECK(run.status == 0);
        CHECK_THAT(run.output, Catch::Contains("verified"));
    }
    // 10^-300 beside 10^300 in one matrix: the symbolic methods verify; the numerical method's
    // Hankel SVD cannot hold both, and says so by its check (it died by SIGSEGV).
    const std::string model = lfrc::test::writeTestFile(
        "verification-range.json",
        R"json({"parameters": [{"name": "x", "min": 0, "max": 3}, {"name": "y", "min": 0.5, "max": 1.5}],
            "matrix": [["0", "1e-300*y^10/(y+1)"], ["1e300*y^3*x^10/(y-5)", "1e30*x^10/(y+3)"]]})json");
    for (const char* method : {"etd", "morton", "none"})
        CHECK(runProgram("realize " + model + " -m " + method).status == 0);
    const auto nasa = runProgram("realize " + model + " -m nasa");
    CHECK(nasa.status == 3);
    CHECK_THAT(nasa.output, Catch::Contains("relative error") && Catch::Contains("above the tolerance"));
    // compare normalizes, which these ranges do not survive: no row verifies, said with exit 3.
    const auto compared = runProgram("compare --no-timing " + model);
    CHECK(compared.status == 3);
    CHECK_THAT(compared.output, Catch::Contains("no method gave a verified LFR"));
    // Every row failed by its check, none by its worker (under the sanitizers a worker's report ends it).
    CHECK_THAT(compared.output, !Catch::Contains("worker process died"));
}

TEST_CASE("verified means a user's dense solve agrees too: the condition printed, ill-posed LFRs refused",
          "[cli][verification]") {
    // lfrc's own evaluation equilibrates I - A Delta; Octave's and NumPy's backslash do not.
    // x^40/(x+1)^40 was "verified" by none (order 860) and best (order 40), and a dense solve was off
    // by 3e-2; so was the order-82 realization of x^20 - 2x^10/(x^2+1)^2 as written (condition 2.4e23,
    // NumPy off by 3e-2 near x = 8): lfrc's check now uses the same LAPACK routine and fails them.
    const struct {
        std::string args, expected;
    } refused[] = {
        {"-e \"x^40/(x+1)^40\" -p x:0.5:20 -m none --json", "\"dense_samples\": 10"},
        {"-e \"x^40/(x+1)^40\" -p x:0.5:20 -m best", "ill-conditioned in the box"},
        {"-e \"x^20 - 2*x^10/(x^2+1)^2\" -p x:0.5:10 -m none", "ill-conditioned in the box: I - A Delta has condition"},
    };
    for (const auto& c : refused) {
        const auto run = runProgram("realize " + c.args);
        INFO(c.args);
        CHECK(run.status == 3);
        CHECK_THAT(run.output, Catch::Contains("ill-conditioned in the box") && Catch::Contains(c.expected));
    }
    // The ETD's order-24 LFR of the same model is as ill-conditioned, yet its solve is accurate: it
    // verifies, flagged.
    const auto good = runProgram("realize -e \"x^20 - 2*x^10/(x^2+1)^2\" -p x:0.5:10 -m etd");
    CHECK(good.status == 0);
    CHECK_THAT(good.output, Catch::Contains("condition 8.5e+19 at worst") && Catch::Contains("verified") &&
                                Catch::Contains("warning   I - A Delta is ill-conditioned beyond double precision"));
    const auto a29 = runProgram("realize " + lfrc::test::examplePath("hecker_rcam_a29") + " -m horner --json");
    CHECK(a29.status == 0);
    CHECK_THAT(a29.output, Catch::Contains("\"dense_samples\": 200") && Catch::Contains("\"condition\": ") &&
                               Catch::Contains("\"ill_conditioned\": false"));
}

TEST_CASE("an approximation that cannot be made keeps the exact LFR", "[cli][verification]") {
    // Without --normalize the realization of 1/(x + 3) has spectral radius 1: no Gramians.
    const auto run = runProgram("realize -e \"1/(x+3)\" -p x:1:2 -m etd --minimize approx:1e-6");
    CHECK(run.status == 0);
    CHECK_THAT(run.output, Catch::Contains("the minimization could not be made (approximation: the spectral radius") &&
                               Catch::Contains("order     1 "));
}

TEST_CASE("a pole in the box is an error with the entry and the values", "[cli][verification]") {
    struct Case {
        std::string range, entry, where;
    };
    for (const Case& c : {Case{"\"min\": 1, \"max\": 2", "1/(x - 3/2)", "x = 1.5"},
                          Case{"\"min\": -1, \"max\": 1, \"nominal\": 0.5", "1/x", "x = 0"},
                          Case{"\"min\": 1, \"max\": \"1 + 1/4503599627370496\"", "1/(x - 1)", "x = 1"}}) {
        INFO(c.entry);
        const std::string path = writeModel("pole", oneParameter(c.range, c.entry));
        const auto r = runProgram("realize " + path);
        CHECK(r.status == 1);
        CHECK_THAT(r.output, Catch::Contains("matrix entry (1,1) has a pole in the parameter box") &&
                                 Catch::Contains(c.where) && Catch::Contains("Sturm sequence"));
        CHECK(runProgram("realize --allow-poles " + path).status != 1);
    }
    const auto circle = runProgram("realize -e \"1/(a^2 + b^2 - 1/4)\" -p a,b");
    CHECK(circle.status == 1);
    CHECK_THAT(circle.output, Catch::Contains("interval bounds"));
    const auto clear = runProgram("realize -e \"1/(a^2 + b^2 + 1/4)\" -p a,b");
    CHECK(clear.status == 0);
    CHECK_THAT(clear.output, Catch::Contains("proven: no denominator vanishes in the box"));
}

TEST_CASE("compare and try-hard give the same bytes on every run and for any number of workers",
          "[cli][verification]") {
    for (const char* model : {"hecker_rcam_a29", "belcastro_missile"}) {
        INFO(model);
        const std::string base = std::string("compare --json --no-timing ") + example(model);
        const auto first = runProgram(base + " --workers 1");
        CHECK(first.status == 0);
        CHECK(runProgram(base + " --workers 2").output == first.output);
        CHECK(runProgram(base + " --workers 3").output == first.output);
    }
    for (const char* method : {"horner", "parfrac", "confrac"}) {
        INFO(method);
        const std::string base =
            std::string("realize --json --no-timing --tryhard -m ") + method + " " + example("belcastro_generic");
        const auto first = runProgram(base + " --workers 1");
        CHECK(runProgram(base + " --workers 2").output == first.output);
        CHECK(runProgram(base).output == first.output);
    }
}
