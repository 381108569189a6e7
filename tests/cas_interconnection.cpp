// Interconnection files (cas/interconnection.hpp): the worked example read, and every broken file
// refused with the file, the subsystem and the key in the message.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "tests/support.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interconnection.hpp"

using namespace lfrc;

namespace {

const std::string kLoop = std::string(LFRC_EXAMPLES) + "/systems/uncertain_loop.json";

// The text in a file of its own (test cases run in parallel: each file is named by the process and a count).
std::string written(const std::string& text) {
    static int count = 0;
    const std::string path =
        "/tmp/lfrc-test-interconnection-" + std::to_string(getpid()) + "-" + std::to_string(++count) + ".json";
    std::ofstream(path) << text;
    return path;
}

std::string refusal(const std::string& text) {
    const std::string path = written(text);
    try {
        cas::readInterconnectionFile(path);
    } catch (const InputError& e) {
        std::filesystem::remove(path);
        return e.what();
    }
    std::filesystem::remove(path);
    return "(accepted)";
}

const std::string kPlant = R"({"name": "plant", "model": ")" + std::string(LFRC_EXAMPLES) +
                           R"(/systems/msd_plant.json", "inputs": ["F"], "outputs": ["x", "v"]})";

}  // namespace

TEST_CASE("the worked example reads as an interconnection; a model file stays a model", "[cas][interconnection]") {
    const cas::Interconnection x = cas::readInterconnectionFile(kLoop);
    CHECK(x.name == "uncertain_loop");
    REQUIRE(x.uncertainties.size() == 2);
    CHECK(x.uncertainties[0].kind == "complex");
    CHECK(x.uncertainties[0].nominal == std::complex<double>(1, -0.1));  // [re, im]
    CHECK(x.uncertainties[1].rows == 2);
    CHECK(x.uncertainties[1].cols == 2);
    REQUIRE(x.subsystems.size() == 5);
    CHECK(x.subsystems[0].model->parameters().size() == 3);
    CHECK(x.subsystems[1].uncertainty == "d");
    CHECK(x.subsystems[3].model->parameters().empty());  // a gain: a model without parameters
    CHECK(x.inputs == std::vector<std::string>{"r"});
    CHECK(std::holds_alternative<cas::Model>(cas::readModelOrInterconnection(test::examplePath("hecker_rcam_a29"))));
    CHECK_THROWS_WITH(cas::readInterconnectionFile(test::examplePath("hecker_rcam_a29")),
                      Catch::Contains("not an interconnection"));
}

TEST_CASE("broken interconnection files are refused where and why", "[cas][interconnection]") {
    const std::string tail = R"(, "inputs": ["r"], "outputs": ["x"]})";
    CHECK_THAT(refusal(R"({"subsystems": [], "inputs": [], "outputs": []})"), Catch::Contains("non-empty list"));
    CHECK_THAT(refusal(R"({"subsystems": [)" + kPlant + "], \"inptus\": []}"),
               Catch::Contains("did you mean 'inputs'"));
    CHECK_THAT(refusal(R"({"format": 2, "subsystems": [)" + kPlant + "]" + tail), Catch::Contains("'format' is 3"));
    CHECK_THAT(
        refusal(R"({"subsystems": [{"name": "a", "uncertainty": "q", "inputs": ["u"], "outputs": ["y"]}])" + tail),
        Catch::Contains("subsystem 'a': 'q' is not a declared uncertainty"));
    CHECK_THAT(refusal(R"({"uncertainties": [{"name": "a b", "kind": "full", "size": 1}], "subsystems": [)" + kPlant +
                       "]" + tail),
               Catch::Contains("not an identifier"));
    CHECK_THAT(refusal(R"({"uncertainties": [{"name": "q", "kind": "real"}], "subsystems": [)" + kPlant + "]" + tail),
               Catch::Contains("'kind' must be \"complex\" or \"full\""));
    CHECK_THAT(refusal(R"({"uncertainties": [{"name": "q", "kind": "complex", "nominal": 1, "radius": -1}],
                          "subsystems": [)" +
                       kPlant + "]" + tail),
               Catch::Contains("'radius' must be positive"));
    for (const char* nominal : {"[1]", "[1, \"i\"]", "[1, 2, 3]", "\"1+2i\""}) {
        INFO(nominal);
        CHECK_THAT(refusal(R"({"uncertainties": [{"name": "q", "kind": "complex", "radius": 1, "nominal": )" +
                           std::string(nominal) + "}], \"subsystems\": [" + kPlant + "]" + tail),
                   Catch::Contains("'nominal' must be a finite number"));
    }
    CHECK_THAT(refusal(R"({"uncertainties": [{"name": "q", "kind": "full", "size": 0}], "subsystems": [)" + kPlant +
                       "]" + tail),
               Catch::Contains("'size' must be an integer"));
    CHECK_THAT(refusal(R"({"uncertainties": [{"name": "q", "kind": "full", "size": [1]}], "subsystems": [)" + kPlant +
                       "]" + tail),
               Catch::Contains("[rows, cols]"));
    CHECK_THAT(refusal(R"({"uncertainties": [{"name": "q", "kind": 3}], "subsystems": [)" + kPlant + "]" + tail),
               Catch::Contains("'kind' must be"));
    CHECK_THAT(refusal(R"({"name": 7, "subsystems": [)" + kPlant + "]" + tail),
               Catch::Contains("'name' must be a string"));
    CHECK_THAT(refusal(R"({"subsystems": [)" + kPlant + ", " + kPlant + "]" + tail),
               Catch::Contains("two subsystems are named 'plant'"));
    CHECK_THAT(
        refusal(R"({"subsystems": [{"name": "a", "model": "missing.json", "inputs": [], "outputs": []}])" + tail),
        Catch::Contains("subsystem 'a': ") && Catch::Contains("cannot open"));
    CHECK_THAT(refusal(R"({"subsystems": [{"name": "a", "gain": [["2*"]], "inputs": ["u"], "outputs": ["y"]}])" + tail),
               Catch::Contains("subsystem 'a'"));
    CHECK_THAT(refusal(R"({"subsystems": [{"name": "a", "gain": [[1]], "model": "x.json"}])" + tail),
               Catch::Contains("exactly one of 'model', 'gain' and 'uncertainty'"));
    CHECK_THAT(refusal(R"({"subsystems": [{"name": "a", "gain": [[1]], "inputs": "u", "outputs": ["y"]}])" + tail),
               Catch::Contains("'inputs' must be a list of signal names"));
    CHECK_THAT(refusal(R"({"subsystems": [)" + kPlant + "], \"inputs\": [\"r\"]}"),
               Catch::Contains("'outputs' is missing"));
    CHECK_THAT(refusal("{\"subsystems\": [" + kPlant), Catch::Contains("invalid JSON"));
}

TEST_CASE("a full uncertainty's size is n or [rows, cols]", "[cas][interconnection]") {
    const std::string path = written(R"({"uncertainties": [{"name": "W", "kind": "full", "size": [1, 2]}],
        "subsystems": [{"name": "w", "uncertainty": "W", "inputs": ["x", "v"], "outputs": ["y"]}],
        "inputs": ["x", "v"], "outputs": ["y"]})");
    const cas::Interconnection x = cas::readInterconnectionFile(path);
    std::filesystem::remove(path);
    CHECK(x.uncertainties[0].rows == 1);
    CHECK(x.uncertainties[0].cols == 2);
    CHECK(x.uncertainties[0].bound == 1);
}
