// The one table of the options of realizing and comparing (as CasADi's options tables): each
// option's name, type, default, help, and which commands and methods take it. The command line's
// options, Python's keyword arguments, --help, the docs check and the method registry's "takes"
// column all read it. Adding an option is one entry in options.cpp and the code that uses it.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "lfrc/realize/driver/methods.hpp"
#include "lfrc/realize/driver/pipeline.hpp"

namespace lfrc::realize {

// The commands an option belongs to; a command refuses the others.
enum OptionCommand : unsigned {
    kForRealize = 1u << 0,  // realize, linearize, eval (they realize one model), Python's realize and linearize
    kForCompare = 1u << 1,  // compare: every method on one model
};

// Where an option's value lives in the one options object: a function giving its field, typed.
using OptionField = std::variant<bool& (*)(RealizeOptions&), int& (*)(RealizeOptions&), long& (*)(RealizeOptions&),
                                 std::uint64_t& (*)(RealizeOptions&), double& (*)(RealizeOptions&),
                                 std::string& (*)(RealizeOptions&), std::vector<std::string>& (*)(RealizeOptions&),
                                 Minimization& (*)(RealizeOptions&), DescriptorProcedure& (*)(RealizeOptions&)>;

// The typed options a user gives as words (minimize nd, descriptor general): parsed once, where
// they are given (OptionError naming the option), and written back as the same words.
template <class T>
constexpr bool kWordOption = std::is_same_v<T, Minimization> || std::is_same_v<T, DescriptorProcedure>;
template <class T>
T fromWords(const std::string& words);
std::string optionWords(const Minimization& minimization);
std::string optionWords(DescriptorProcedure procedure);

struct OptionSpec {
    OptionSpec(const char* name_, OptionField field_, unsigned commands_, std::string help_)
        : name(name_), field(field_), commands(commands_), help(std::move(help_)) {}
    const char* name;   // the command line's name without "--": "time-limit"
    OptionField field;  // its value in RealizeOptions
    unsigned commands;  // OptionCommand bits
    std::string help;   // one line; other options as {name}, each API spells them (the methods that take it: fullHelp)
    unsigned methods = 0;              // a MethodOption bit: only the methods that take it (0: every method)
    const char* alias = nullptr;       // a second command-line name ("reduce" for "minimize")
    const char* keyword = nullptr;     // Python's keyword, where it is not the name with '_' for '-'
    char shortName = 0;                // a one-letter command-line name ('m' for method)
    std::vector<std::string> choices;  // the words a text option takes (empty: free text or a number)
    // A number's range, refused where the value is given (the command line: exit status 2); the
    // library's checks (checkRealizeOptions) hold for every caller.
    std::optional<std::pair<double, double>> range;  // [min, max], max may be infinite
    std::string rangeText() const;                   // "1 to 1000000", "at least 0"

    std::string keywordName() const;  // Python's keyword argument
    // The help with the methods that take it first ("horner, parfrac: ..."), options as {name}.
    std::string fullHelp() const;
    // The value as text (a list comma-separated): defaults in help and docstrings.
    std::string valueText(const RealizeOptions& options) const;
    // Whether the option has a value other than in `defaults` (given, for the method check).
    bool differs(const RealizeOptions& options, const RealizeOptions& defaults) const;
};

const std::vector<OptionSpec>& optionTable();
// The entry of that command-line name or Python keyword (or alias); nullptr when none.
const OptionSpec* findOption(const std::string& name);

}  // namespace lfrc::realize
