// The README stays true: its method list is the registry's, its C++ is the code of the examples
// that CI builds, its model is a model, its exit statuses are the program's, and every option the
// program shows in --help is documented.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/model.hpp"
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

TEST_CASE("the README's method list is the registry", "[docs]") {
    const std::string text = readme();
    const std::string section =
        text.substr(text.find("### Methods"), text.find("### Options of") - text.find("### Methods"));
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

TEST_CASE("the README's model is a model", "[docs]") {
    const auto blocks = fencedBlocks(readme(), "json");
    REQUIRE(blocks.size() == 1);
    const auto model = lfrc::cas::readModelText(blocks[0], "README");
    CHECK(model.parameters().size() == 2);
    CHECK(model.matrix().rows() == 2);
}

TEST_CASE("the README's exit statuses are the program's", "[docs]") {
    const std::string text = readme();
    for (int status : {lfrc::kExitSuccess, lfrc::kExitInputError, lfrc::kExitCommandLine, lfrc::kExitVerificationFailed,
                       lfrc::kExitNumericalFailure, lfrc::kExitInternalError})
        CHECK(text.find("| " + std::to_string(status) + " | ") != std::string::npos);
}

TEST_CASE("every option in --help is in the README", "[docs]") {
    const std::string text = readme();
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
