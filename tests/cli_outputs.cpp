// Never a lost file: every output is written whole or not at all, a failed run writes nothing, two
// outputs to one path are refused before the work; eval --lfr trusts the file's own normalization.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support.hpp"

namespace {
using lfrc::test::examplePath;
using lfrc::test::runProgram;

using lfrc::test::readFile;
}  // namespace

TEST_CASE("outputs that cannot be written are errors, and an old file is kept", "[cli][outputs]") {
    const std::string a29 = examplePath("hecker_rcam_a29");
    for (const std::string path : {"/nonexistent_dir/t.svg", "/proc/t.svg"}) {
        const auto tree = runProgram("realize " + a29 + " -m vs_etd --tree " + path);
        CHECK(tree.status == 1);
        CHECK_THAT(tree.output, Catch::Contains("cannot write '" + path + "'"));
        CHECK_THAT(tree.output, !Catch::Contains("written   " + path));
    }
    const auto compareTree = runProgram("compare " + a29 + " --quick --tree /nonexistent_dir/t.svg");
    CHECK(compareTree.status == 1);
    CHECK_THAT(compareTree.output, Catch::Contains("cannot write '/nonexistent_dir/t.svg'"));
    // /dev/full: the write fails at once, one message (no HDF5 stack), nothing said to be written.
    for (const std::string format : {"mat", "mat73", "m", "json"}) {
        const auto full = runProgram("realize " + a29 + " -m vs_etd -o /dev/full --format " + format);
        INFO(format);
        CHECK(full.status == 1);
        CHECK_THAT(full.output, Catch::Contains("cannot write") && !Catch::Contains("written   /dev/full"));
        CHECK_THAT(full.output, !Catch::Contains("HDF5: infinite loop") && !Catch::Contains("#001:"));
    }
    // A failed run (exit 3: round-off above a tolerance of 1e-300) leaves an existing file as it was.
    const std::string keep = "/tmp/lfrc_test_outputs_keep.m";  // a .m file is named as a function
    std::ofstream(keep) << "% keep me\n";
    const auto failed = runProgram("realize -e \"x/3 + x^2/7 + 1/(x+5)\" -p x:1:2 --tolerance 1e-300 -o " + keep);
    CHECK(failed.status == 3);
    CHECK_THAT(failed.output, Catch::Contains("no file was written"));
    CHECK(readFile(keep) == "% keep me\n");
    // A good run replaces it whole, and leaves no temporary file beside it.
    CHECK(runProgram("realize " + a29 + " -m vs_etd -o " + keep).status == 0);
    CHECK_THAT(readFile(keep),
               Catch::StartsWith("function result = lfrc_test_outputs_keep()\n% LFR of the model 'hecker_rcam_a29'"));
    for (const auto& entry : std::filesystem::directory_iterator("/tmp"))
        CHECK_THAT(entry.path().filename().string(), !Catch::Contains(".lfrc-") || !Catch::Contains("outputs_keep"));
}

TEST_CASE("two outputs to one path are refused before the work", "[cli][outputs]") {
    const std::string a29 = examplePath("hecker_rcam_a29");
    const auto plotTree = runProgram("compare " + a29 + " --plot /tmp/lfrc-test-p.png --tree /tmp/lfrc-test-p.png");
    CHECK(plotTree.status == 1);
    CHECK_THAT(plotTree.output, Catch::Contains("is the file of --tree too"));
    CHECK_THAT(plotTree.output, !Catch::Contains("lower bound"));  // no table: refused before the work
    const auto twice = runProgram("realize " + a29 + " -o /tmp/lfrc-test-x.json -o /tmp/../tmp/lfrc-test-x.json");
    CHECK(twice.status == 1);
    CHECK_THAT(twice.output, Catch::Contains("is the file of --output too"));
}

TEST_CASE("eval --lfr uses the file's normalization and refuses a tampered map", "[cli][outputs][eval]") {
    const std::string a29 = examplePath("hecker_rcam_a29");
    const std::string lfr = "/tmp/lfrc-test-eval-a29.json";
    REQUIRE(runProgram("realize " + a29 + " -m vs_etd --normalize -o " + lfr).status == 0);
    // The model file with the range of m narrowed: the LFR keeps its own map, so it still agrees.
    std::string narrowed = readFile(a29);
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"\"min\": 100000", "\"min\": 124000"},
                                   {"\"max\": 150000", "\"max\": 126000"}}) {
        REQUIRE(narrowed.find(from) != std::string::npos);
        narrowed.replace(narrowed.find(from), from.size(), to);
    }
    const std::string narrow = lfrc::test::writeTestFile("eval-a29-narrow.json", narrowed);
    const auto inside = runProgram("eval " + narrow + " --lfr " + lfr + " --at m=124500 --json");
    CHECK(inside.status == 0);
    const auto key = inside.output.find("\"relative_error\": ");
    REQUIRE(key != std::string::npos);
    CHECK(std::stod(inside.output.substr(key + 18)) < 1e-12);  // the model's range would give 2.5e-2
    // A map altered in the file is an input error.
    std::string tampered = readFile(lfr);
    const auto at = tampered.find("\"alpha\": 25000.0");
    REQUIRE(at != std::string::npos);
    tampered.replace(at, std::string("\"alpha\": 25000.0").size(), "\"alpha\": 30000.0");
    const std::string bad = lfrc::test::writeTestFile("eval-a29-tampered.json", tampered);
    const auto refused = runProgram("eval " + a29 + " --lfr " + bad + " --at m=120000");
    CHECK(refused.status == 1);
    CHECK_THAT(refused.output, Catch::Contains("block 'm'") && Catch::Contains("the file was altered"));
    std::string degenerate = readFile(lfr);
    degenerate.replace(degenerate.find("\"alpha\": 25000.0"), std::string("\"alpha\": 25000.0").size(), "\"alpha\": 0");
    const auto constant = runProgram("eval " + a29 + " --lfr " +
                                     lfrc::test::writeTestFile("eval-a29-zero.json", degenerate) + " --at m=120000");
    CHECK(constant.status == 1);
    CHECK_THAT(constant.output, Catch::Contains("block 'm'"));
}

TEST_CASE("a nominal value at the end of its range is refused under normalization, not realized wrong",
          "[cli][outputs][normalize]") {
    const std::string model = lfrc::test::writeTestFile(
        "boundary-nominal.json",
        R"({"parameters": [{"name": "mu", "min": 0.5, "max": 1, "nominal": 1}, {"name": "x", "min": 1, "max": 2}],
            "matrix": [["mu*x + mu^2", "x"]]})");
    for (const std::string& args :
         {"realize " + model + " -m etd --normalize", "realize " + model + " -m etd --normalize --minimize nd",
          "realize " + model + " -m etd --normalize-first", "compare " + model}) {
        INFO(args);
        const auto run = runProgram(args);
        CHECK(run.status == 1);
        CHECK_THAT(run.output, Catch::Contains("parameter 'mu'") && Catch::Contains("at the end of its range"));
    }
    const auto plain = runProgram("realize " + model + " -m etd --minimize nd --json");
    CHECK(plain.status == 0);
    CHECK_THAT(plain.output, Catch::Contains("\"verified\": true"));
}
