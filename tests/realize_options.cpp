// The options table (realize/driver/options.hpp): one entry per option, the method registry's
// "takes" column named by it, every method-bound option refused for the methods that do not take
// it, and every command's --help made of it (a command refuses the others).
#include <catch2/catch.hpp>
#include <set>
#include <type_traits>

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/realize/driver/options.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "tests/support.hpp"

using namespace lfrc;
using namespace lfrc::realize;

namespace {

// A value of the option other than its default, of its type.
RealizeOptions withOtherValue(const OptionSpec& spec) {
    RealizeOptions options;
    std::visit(
        [&](auto get) {
            auto& value = get(options);
            using T = std::decay_t<decltype(value)>;
            if constexpr (std::is_same_v<T, bool>) value = !value;
            else if constexpr (std::is_same_v<T, std::string>) value = "m/V";
            else if constexpr (std::is_same_v<T, std::vector<std::string>>) value = {"m"};
            else if constexpr (kWordOption<T>) FAIL("no method option is given in words");
            else value = value + 1;
        },
        spec.field);
    return options;
}

}  // namespace

TEST_CASE("the options table names each option once, and each method option", "[options]") {
    std::set<std::string> names, keywords;
    for (const auto& spec : optionTable()) {
        INFO(spec.name);
        CHECK(names.insert(spec.name).second);
        CHECK(keywords.insert(spec.keywordName()).second);
        if (spec.alias) CHECK(names.insert(spec.alias).second);
        CHECK(spec.commands != 0);
        CHECK(!spec.help.empty());
        CHECK(findOption(spec.name) == &spec);
        CHECK(findOption(spec.keywordName()) == &spec);
    }
    CHECK(findOption("reduce")->name == std::string("minimize"));
    CHECK(findOption("no-such-option") == nullptr);
    for (MethodOption bit :
         {kTakesTryHard, kTakesSplit, kTakesOrder, kTakesCoefficients, kTakesBeam, kTakesExhaustive}) {
        long entries = 0;
        for (const auto& spec : optionTable()) entries += spec.methods == bit;
        CHECK(entries == 1);
    }
}

TEST_CASE("a method option given to a method that does not take it is refused by its name", "[options]") {
    const cas::Model model = test::example("hecker_ex2_2");
    long refused = 0;
    for (const auto& spec : optionTable()) {
        if (!spec.methods) continue;
        for (const auto& method : methods()) {
            if (method.accepts(static_cast<MethodOption>(spec.methods))) continue;
            RealizeOptions options = withOtherValue(spec);
            options.method = method.name;
            INFO(spec.name << " with " << method.name);
            try {
                checkRealizeOptions(options);
                FAIL("not refused");
            } catch (const OptionError& e) {
                CHECK_THAT(e.text(), Catch::Contains("{" + std::string(spec.name) + "} applies to"));
                ++refused;
            }
        }
    }
    CHECK(refused > 20);
}

TEST_CASE("each command's --help lists the table's options of that command, and it refuses the others",
          "[options][cli]") {
    const std::string realizeHelp = test::runProgram("realize --help").output;
    const std::string compareHelp = test::runProgram("compare --help").output;
    for (const auto& spec : optionTable()) {
        const std::string option = std::string("--") + spec.name + " ";
        INFO(option);
        CHECK((realizeHelp.find(option) != std::string::npos) == bool(spec.commands & kForRealize));
        CHECK((compareHelp.find(option) != std::string::npos) == bool(spec.commands & kForCompare));
    }
    CHECK(test::runProgram("realize --quick " + test::examplePath("hecker_ex2_2")).status == kExitCommandLine);
    CHECK(test::runProgram("compare --split m/V " + test::examplePath("hecker_ex2_2")).status == kExitCommandLine);
    // Compare's own defaults: rows minimized n-D, searches within its budget.
    CHECK(findOption("minimize")->valueText(compareDefaults()) == "nd");
    CHECK(findOption("budget")->valueText(compareDefaults()) == std::to_string(kCompareBudget));
    CHECK_THAT(compareHelp, Catch::Contains("--budget INT=" + std::to_string(kCompareBudget)));
}

TEST_CASE("the options given in words are typed once, where they are given, and written back the same", "[options]") {
    for (const char* words : {"none", "nd", "1d", "nasa1d", "approx", "approx:0.001"})
        CHECK(Minimization(words).words() == words);
    CHECK(Minimization("approx:1e-3") == Minimization(Minimization::Kind::Approximate, 1e-3));
    for (const char* words : {"bogus", "approx:2", "approx:x", "ND"}) {
        INFO(words);
        CHECK_THROWS_AS(Minimization(words), OptionError);
    }
    CHECK(optionWords(fromWords<DescriptorProcedure>("general")) == "general");
    CHECK_THROWS_AS(fromWords<DescriptorProcedure>("x"), OptionError);
    // A Minimization built in C++ without its words is checked as well.
    RealizeOptions options;
    options.minimize = Minimization(Minimization::Kind::Approximate, 2.0);
    CHECK_THROWS_AS(checkRealizeOptions(options), OptionError);
    // The program refuses a word where it reads it: a bad command line, with the option's name.
    const auto minimize = test::runProgram("realize --minimize bogus " + test::examplePath("hecker_ex2_2"));
    CHECK(minimize.status == kExitCommandLine);
    CHECK_THAT(minimize.output, Catch::Contains("--minimize takes none, 1d"));
    const auto descriptor = test::runProgram("compare --descriptor x " + test::examplePath("hecker_ex2_2"));
    CHECK(descriptor.status == kExitCommandLine);
    CHECK_THAT(descriptor.output, Catch::Contains("--descriptor takes general or invertible"));
}
