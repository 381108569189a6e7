// The README stays true: its method list is the registry's, its C++ is the code of the examples
// that CI builds, its model is a model, its exit statuses are the program's, and every option the
// program shows in --help is documented.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interconnection.hpp"
#include "lfrc/cas/model.hpp"
#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/realize/driver/methods.hpp"
#include "tests/support.hpp"

namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string readme() { return readFile(std::string(LFRC_SOURCE_DIR) + "/README.md"); }

// The documentation: the top-level README, then the folders' (the methods, the checks).
std::string docs() {
    return readme() + readFile(std::string(LFRC_SOURCE_DIR) + "/reduce/README.md") +
           readFile(std::string(LFRC_SOURCE_DIR) + "/realize/README.md");
}

// The fenced blocks of one language.
std::vector<std::string> fencedBlocks(const std::string& text, const std::string& language) {
    std::vector<std::string> blocks;
    const std::string open = "```" + language + "\n";
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
        const std::size_t begin = at + open.size(), end = text.find("\n```", begin);
        blocks.push_back(text.substr(begin, end - begin));
        at = end;
    }
    return blocks;
}

}  // namespace

TEST_CASE("reduce/README.md's method list is the registry", "[docs]") {
    const std::string text = readFile(std::string(LFRC_SOURCE_DIR) + "/reduce/README.md");
    const std::string section =
        text.substr(text.find("## Methods"), text.find("## The numerical method") - text.find("## Methods"));
    std::vector<std::string> listed;
    std::regex item(R"(\n- `([a-z_0-9]+)`)");
    for (std::sregex_iterator it(section.begin(), section.end(), item), end; it != end; ++it)
        listed.push_back((*it)[1]);
    std::vector<std::string> registered;
    for (const auto& m : lfrc::realize::methods()) registered.push_back(m.name);
    CHECK(listed == registered);
}

TEST_CASE("the README names the default method", "[docs]") {
    CHECK_THAT(readme(), Catch::Contains("realizes a model by the default method, `" +
                                         std::string(lfrc::realize::kDefaultMethod) + "`"));
}

TEST_CASE("the README's C++ is the code of the examples", "[docs]") {
    std::string examples;
    for (const auto& entry : std::filesystem::directory_iterator(LFRC_EXAMPLES))
        if (entry.path().extension() == ".cpp") examples += readFile(entry.path().string()) + "\n";
    const auto blocks = fencedBlocks(readme(), "cpp");
    REQUIRE(!blocks.empty());
    for (const auto& block : blocks) {
        INFO(block);
        CHECK(examples.find(block) != std::string::npos);
    }
}

TEST_CASE("the README's model is a model, its interconnection the worked example", "[docs]") {
    const auto blocks = fencedBlocks(readme(), "json");
    REQUIRE(blocks.size() == 2);
    const auto model = lfrc::cas::readModelText(blocks[0], "README");
    CHECK(model.parameters().size() == 2);
    CHECK(model.matrix().rows() == 2);
    // Beside the example's plant, the README's interconnection reads as the example file does.
    const std::string path =
        std::string(LFRC_EXAMPLES) + "/systems/.readme_interconnection-" + std::to_string(getpid()) + ".json";
    std::ofstream(path) << blocks[1];
    const auto readme = lfrc::cas::readInterconnectionFile(path);
    std::filesystem::remove(path);
    const auto example =
        lfrc::cas::readInterconnectionFile(std::string(LFRC_EXAMPLES) + "/systems/uncertain_loop.json");
    CHECK(readme.name == example.name);
    REQUIRE(readme.subsystems.size() == example.subsystems.size());
    for (std::size_t k = 0; k < readme.subsystems.size(); ++k) {
        CHECK(readme.subsystems[k].name == example.subsystems[k].name);
        CHECK(readme.subsystems[k].inputs == example.subsystems[k].inputs);
        CHECK(readme.subsystems[k].outputs == example.subsystems[k].outputs);
    }
    REQUIRE(readme.uncertainties.size() == example.uncertainties.size());
    for (std::size_t k = 0; k < readme.uncertainties.size(); ++k) {
        CHECK(readme.uncertainties[k].nominal == example.uncertainties[k].nominal);
        CHECK(readme.uncertainties[k].radius == example.uncertainties[k].radius);
    }
}

TEST_CASE("the README's exit statuses are the program's", "[docs]") {
    const std::string text = readme();
    for (int status : {lfrc::kExitSuccess, lfrc::kExitInputError, lfrc::kExitCommandLine, lfrc::kExitVerificationFailed,
                       lfrc::kExitNumericalFailure, lfrc::kExitInternalError})
        CHECK(text.find("| " + std::to_string(status) + " | ") != std::string::npos);
}

TEST_CASE("every option in --help is in the README or a folder's", "[docs]") {
    const std::string text = docs();
    std::regex option(R"((--[a-z][a-z-]*))");
    for (const char* command : {"--help", "realize --help", "compare --help", "bound --help", "eval --help",
                                "metrics --help", "linearize --help"}) {
        const std::string help = lfrc::test::runProgram(command).output;
        for (std::sregex_iterator it(help.begin(), help.end(), option), end; it != end; ++it) {
            const std::string name = (*it)[1];
            if (name == "--help") continue;
            INFO(command << ": " << name);
            CHECK(std::regex_search(text, std::regex(name + "(?![a-z-])")));
        }
    }
}

TEST_CASE("the README's first section runs as written", "[docs][cli]") {
    const std::string text = readme();
    const std::size_t begin = text.find("## Start here"), end = text.find("\n## ", begin + 1);
    REQUIRE(begin != std::string::npos);
    const std::string section = text.substr(begin, end - begin);
    CHECK(std::count(section.begin(), section.end(), '\n') < 80);  // a first section, not a manual
    // Its model files where its commands run, a folder of their own.
    const std::filesystem::path here = std::filesystem::temp_directory_path() / "lfrc-readme-start";
    std::filesystem::remove_all(here);
    std::filesystem::create_directories(here);
    const std::regex file(R"(```json ([A-Za-z_0-9.]+)\n([^`]*)```)");
    int files = 0;
    for (std::sregex_iterator it(section.begin(), section.end(), file), e; it != e; ++it, ++files) {
        std::ofstream((here / (*it)[1].str()).string()) << (*it)[2];
        CHECK_NOTHROW(lfrc::cas::readModelFile((here / (*it)[1].str()).string()));
    }
    CHECK(files == 2);
    // Its commands, with build/ the build directory of these tests and python3 the one CMake found.
    const std::string build = std::filesystem::path(LFRC_BINARY).parent_path().string();
    std::vector<std::string> commands;
    for (const auto& block : fencedBlocks(section, "sh")) {
        std::istringstream lines(block);
        for (std::string line; std::getline(lines, line);)
            if (!line.empty()) commands.push_back(line);
    }
    CHECK(commands.size() == 7);
    for (std::string command : commands) {
        if (command.find("python3 ") != std::string::npos && std::string(LFRC_PYTHON).empty()) {
            WARN("no Python module in this build (pybind11 not found, or a sanitizer build): not run: " << command);
            continue;
        }
        command = std::regex_replace(command, std::regex("build/"), build + "/");
        command = std::regex_replace(command, std::regex("(^| )python3 "), "$1" LFRC_PYTHON " ");
        INFO(command);
        const std::string out = (here / "out.txt").string();
        // On lines of their own: a comment ends with its line, not with the redirection.
        const int status =
            std::system(("cd " + here.string() + " && {\n" + command + "\n} > " + out + " 2>&1").c_str());
        INFO(readFile(out));
        CHECK(status == 0);
        // What the comments promise.
        if (command.find("realize msd.json  ") != std::string::npos)
            CHECK_THAT(readFile(out), Catch::Contains("order     3  {m 1, c 1, k 1} + constant block 1 of size 1"));
        if (command.find("octave") != std::string::npos)
            CHECK_THAT(readFile(out), Catch::Contains("-1.8182  -0.1818"));  // -k/m, -c/m at m 1.1, c 0.2, k 2
        if (command.find("loadmat") != std::string::npos) CHECK_THAT(readFile(out), Catch::Contains("(5, 5)"));
        if (command.find("import lfrc") != std::string::npos) CHECK_THAT(readFile(out), Catch::Contains("3 (5, 5)"));
    }
}

TEST_CASE("the README's compare table is what compare gives (the rows that take under a second)", "[docs]") {
    // | model | seconds | best row | order | bound |: the best row, its order and the lower bound of
    // each example the table lists; the rows of a second or more (F-16, generic, RCAM S) lfrc-bench
    // prints beside them, where their candidate counts are tested.
    const std::string text = readme();
    const std::regex row(
        R"(\| ([a-z0-9_]+) +\| ([0-9.]+) +\| ([a-z_]+(?: \(try-hard\))?) +\| ([0-9]+) +\| ([0-9]+) +\|)");
    int checked = 0, listed = 0;
    for (std::sregex_iterator it(text.begin(), text.end(), row), end; it != end; ++it) {
        const std::string name = (*it)[1];
        ++listed;
        if (std::stod((*it)[2]) >= 1.0) continue;
        INFO(name);
        lfrc::realize::RealizeOptions options = lfrc::realize::compareDefaults();
        options.search.progress = false;
        const auto table = lfrc::realize::compareMethods(lfrc::test::example(name), options);
        REQUIRE(table.best >= 0);
        const auto& best = table.rows[table.best];
        CHECK(best.label() == std::string((*it)[3]));
        CHECK(best.result->lfr.order() == std::stol((*it)[4]));
        REQUIRE(table.bound);
        CHECK(table.bound->lowerBound == std::stol((*it)[5]));
        ++checked;
    }
    CHECK(listed >= 6);
    CHECK(checked >= 4);
}
