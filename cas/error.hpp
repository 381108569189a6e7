// Errors of every layer, typed by what went wrong, each with the exit status the program gives it:
// bad input (the model, an option, an API argument), a numerical failure (a computation that could
// not be carried out: a singular matrix, no regular point, no worker process), and an internal
// error (a broken invariant: a bug). Messages say where and why.
#pragma once
#include <cctype>
#include <stdexcept>
#include <string>

namespace lfrc {

// Exit statuses of the `lfrc` program (the README's table).
enum ExitStatus : int {
    kExitSuccess = 0,
    kExitInputError = 1,
    kExitCommandLine = 2,
    kExitVerificationFailed = 3,  // the verified error is above --tolerance
    kExitNumericalFailure = 4,
    kExitInternalError = 5,
    kExitInterrupted = 130,
};

class Error : public std::runtime_error {
public:
    enum class Kind { Input, Numerical, Internal };
    Kind kind() const { return kind_; }
    int exitStatus() const;

protected:
    Error(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}

private:
    Kind kind_;
};

class InputError : public Error {
public:
    explicit InputError(const std::string& what) : Error(Kind::Input, what) {}
};

// A refused option: its message names the options as {name} (the command line's spelling without
// the dashes, "time-limit"), and each API writes them as its users do: the program as --time-limit,
// Python as its keyword time_limit, what() (C++) as the bare name.
class OptionError : public InputError {
public:
    explicit OptionError(const std::string& text) : InputError(spelled(text, nullptr)), text_(text) {}
    // The message with each {name} written spell(name).
    std::string message(std::string (*spell)(const std::string& name)) const { return spelled(text_, spell); }
    const std::string& text() const { return text_; }  // with the {name}s
    static std::string spelled(const std::string& text, std::string (*spell)(const std::string& name));

private:
    std::string text_;
};

class NumericalError : public Error {
public:
    explicit NumericalError(const std::string& what) : Error(Kind::Numerical, what) {}
};

class InternalError : public Error {
public:
    explicit InternalError(const std::string& what) : Error(Kind::Internal, "internal error: " + what) {}
};

inline std::string OptionError::spelled(const std::string& text, std::string (*spell)(const std::string& name)) {
    std::string out;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t close = text[at] == '{' ? text.find('}', at) : std::string::npos;
        const std::string name = close == std::string::npos ? "" : text.substr(at + 1, close - at - 1);
        const bool isName = !name.empty() && std::islower(static_cast<unsigned char>(name[0])) &&
                            name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") == std::string::npos;
        if (!isName) {
            out += text[at++];
            continue;
        }
        out += spell ? spell(name) : name;
        at = close + 1;
    }
    return out;
}

inline int Error::exitStatus() const {
    switch (kind_) {
        case Kind::Input: return kExitInputError;
        case Kind::Numerical: return kExitNumericalFailure;
        case Kind::Internal: return kExitInternalError;
    }
    return kExitInternalError;
}

// An error inside one expression text, with the 1-based column where it was found.
class ParseError : public InputError {
public:
    ParseError(const std::string& what, std::size_t column)
        : InputError("column " + std::to_string(column) + ": " + what), column_(column), reason_(what) {}
    std::size_t column() const { return column_; }
    const std::string& reason() const { return reason_; }

private:
    std::size_t column_;
    std::string reason_;
};

[[noreturn]] void assertionFailed(const char* condition, const char* file, int line, const std::string& what);

}  // namespace lfrc

// An invariant of the code (never a property of the input): a failure is a bug and throws
// InternalError. Checked in every build: the checks are cheap and guard the results we print.
#define LFRC_ASSERT(condition, what)                                                     \
    do {                                                                                 \
        if (!(condition)) ::lfrc::assertionFailed(#condition, __FILE__, __LINE__, what); \
    } while (false)
