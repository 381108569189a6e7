// Exact reader for C++-like rational expressions: + - * / ^, parentheses, integer and decimal
// literals, names from a table. Decimals become the rational they spell (0.061601 = 61601/1000000).
#pragma once
#include <ginac/ginac.h>

#include <map>
#include <string>

namespace lfrc::cas {

// Names known to the reader: parameters (symbols), constants (numbers), definitions (expressions).
using NameTable = std::map<std::string, GiNaC::ex>;

// Largest |exponent| accepted anywhere, and largest degree an expression may reach: beyond it no
// LFR could be built on this machine, so the reader refuses early with a clear message.
constexpr long kMaxExponent = 1000;
// Longest expression text (one matrix entry, constant or definition) the reader takes.
constexpr std::size_t kMaxExpressionLength = 100000;
constexpr long kMaxDegree = 1000;

// Parses `text`. Unknown names, function calls, non-integer or non-constant exponents, `a^b^c`,
// division by zero and overflowing exponents throw lfrc::ParseError with the column.
GiNaC::ex parseExpression(const std::string& text, const NameTable& names);

// The exact rational spelled by a decimal literal such as "1.5e-3" (no sign).
GiNaC::numeric parseDecimal(const std::string& literal);

bool isIdentifier(const std::string& name);

}  // namespace lfrc::cas
