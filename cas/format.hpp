// Numbers in messages and reports, written one way: errors and ratios as 1.23e-04.
#pragma once
#include <charconv>
#include <complex>
#include <cstdio>
#include <string>

namespace lfrc::cas {

inline std::string scientific(double x, int digits = 2) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*e", digits, x);
    return buffer;
}

// The shortest decimal that reads back as the same double (what Python's repr gives): 0.1, 1e+300,
// never 300 digits. For values the user gave, in messages, and where a double becomes exact.
inline std::string shortest(double x) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
    return std::string(buffer, end);
}
// 2, 2 + 0.5i, 2 - 0.5i.
inline std::string shortest(std::complex<double> z) {
    if (z.imag() == 0) return shortest(z.real());
    return shortest(z.real()) + (z.imag() < 0 ? " - " : " + ") + shortest(std::abs(z.imag())) + "i";
}

}  // namespace lfrc::cas
