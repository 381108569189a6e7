// Errors of every layer, typed by what went wrong, each with the exit status the program gives it:
// bad input (the model, an option, an API argument), a numerical failure (a computation that could
// not be carried out: a singular matrix, no regular point, no worker process), and an internal
// error (a broken invariant: a bug). Messages say where and why.
#pragma once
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

class NumericalError : public Error {
public:
    explicit NumericalError(const std::string& what) : Error(Kind::Numerical, what) {}
};

class InternalError : public Error {
public:
    explicit InternalError(const std::string& what) : Error(Kind::Internal, "internal error: " + what) {}
};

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
