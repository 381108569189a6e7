// Errors of every layer: one type, with a message that says where and why.
#pragma once
#include <stdexcept>
#include <string>

namespace lfrc {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// An error inside one expression text, with the 1-based column where it was found.
class ParseError : public Error {
public:
    ParseError(const std::string& what, std::size_t column)
        : Error("column " + std::to_string(column) + ": " + what), column_(column), reason_(what) {}
    std::size_t column() const { return column_; }
    const std::string& reason() const { return reason_; }

private:
    std::size_t column_;
    std::string reason_;
};

}  // namespace lfrc
