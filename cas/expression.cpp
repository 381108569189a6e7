#include "lfrc/cas/expression.hpp"

#include "lfrc/cas/memo.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lfrc::cas {

constexpr std::size_t kFactorMemoEntries = 20000;
using namespace GiNaC;

namespace {
// Saturation value of degreeBound: far above any degree the reader accepts.
constexpr long kHugeDegree() { return 1L << 40; }

std::string numericText(const numeric& n) {
    std::ostringstream os;
    os << n;
    return os.str();
}
}  // namespace

Canonical canonical(const ex& e) {
    if (is_a<numeric>(e)) {
        const numeric& n = ex_to<numeric>(e);
        return {n.is_negative() ? -1 : 1, "#" + numericText(abs(n))};
    }
    if (is_a<symbol>(e)) return {1, "$" + ex_to<symbol>(e).get_name()};
    if (is_a<power>(e)) {
        Canonical base = canonical(e.op(0));
        const long k = ex_to<numeric>(e.op(1)).to_long();
        return {k % 2 == 0 ? 1 : base.sign, "^(" + base.key + "," + std::to_string(k) + ")"};
    }
    if (is_a<mul>(e)) {
        // The numeric factors folded into one coefficient, so (-1)*y*(z - 1) and y*(1 - z), which
        // GiNaC produces in different runs, get the same key.
        numeric coefficient = 1;
        std::vector<Canonical> parts;
        for (const auto& operand : e) {
            if (is_a<numeric>(operand)) coefficient *= ex_to<numeric>(operand);
            else parts.push_back(canonical(operand));
        }
        std::sort(parts.begin(), parts.end(), [](const Canonical& a, const Canonical& b) { return a.key < b.key; });
        int sign = coefficient.is_negative() ? -1 : 1;
        // -z inside a sum arrives as the product z*(-1): the key of z.
        if (abs(coefficient) == 1 && parts.size() == 1) return {sign * parts[0].sign, parts[0].key};
        std::string key = "*(";
        if (abs(coefficient) != 1) key += "#" + numericText(abs(coefficient)) + ",";
        for (const auto& p : parts) {
            sign *= p.sign;
            key += p.key + ",";
        }
        return {sign, key + ")"};
    }
    std::vector<Canonical> parts;
    for (const auto& operand : e) parts.push_back(canonical(operand));
    std::sort(parts.begin(), parts.end(), [](const Canonical& a, const Canonical& b) { return a.key < b.key; });
    // A sum: signs of the terms relative to the leading one.
    const int lead = parts.empty() ? 1 : parts.front().sign;
    std::string key = "+(";
    for (const auto& p : parts) key += (p.sign == lead ? "+" : "-") + p.key + ",";
    return {lead, key + ")"};
}

std::string canonicalKey(const ex& e) { return canonical(e).key; }

ex factored(const ex& polynomial) {
    static ExpressionMemo<ex> memo(kFactorMemoEntries);
    return memo.get(polynomial, [&] { return factor(polynomial); });
}

std::vector<ex> sortedOperands(const ex& e) {
    std::vector<std::pair<std::string, ex>> keyed;
    for (const auto& operand : e) keyed.emplace_back(canonicalKey(operand), operand);
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<ex> out;
    for (auto& [key, operand] : keyed) out.push_back(operand);
    return out;
}

long degreeBound(const ex& e) {
    if (is_a<symbol>(e)) return 1;
    if (is_a<numeric>(e)) return 0;
    if (is_a<power>(e)) {
        const ex& exponent = e.op(1);
        long k = is_a<numeric>(exponent) && ex_to<numeric>(exponent).is_integer()
                     ? std::labs(ex_to<numeric>(exponent).to_long())
                     : kHugeDegree();
        long base = degreeBound(e.op(0));
        if (base != 0 && k > kHugeDegree() / base) return kHugeDegree();
        return base * k;
    }
    long total = 0;
    for (const auto& operand : e) {
        long d = degreeBound(operand);
        total = is_a<add>(e) ? std::max(total, d) : std::min(kHugeDegree(), total + d);
    }
    return total;
}

double expandedTermBound(const ex& e, double cap) {
    if (is_a<symbol>(e) || is_a<numeric>(e)) return 1;
    if (is_a<power>(e)) {
        double base = expandedTermBound(e.op(0), cap);
        double k = std::fabs(ex_to<numeric>(e.op(1)).to_double());
        // Monomials of degree k in `base` terms: C(base + k - 1, k), computed in logs.
        double logCount = std::lgamma(base + k) - std::lgamma(k + 1) - std::lgamma(base);
        return std::min(cap, std::exp(std::min(logCount, std::log(cap))));
    }
    double total = is_a<add>(e) ? 0 : 1;
    for (const auto& operand : e) {
        double t = expandedTermBound(operand, cap);
        total = is_a<add>(e) ? total + t : total * t;
        total = std::min(total, cap);
    }
    return total;
}

namespace {
// The text of the canonical version of e (canonical(e).sign times it is e): signs are printed
// where the canonical key puts them, so the text is the same whichever sign GiNaC pulled out.
std::string canonicalText(const ex& e) {
    if (is_a<numeric>(e)) {
        const numeric n = abs(ex_to<numeric>(e));
        return n.is_integer() ? numericText(n) : "(" + numericText(n) + ")";
    }
    if (is_a<symbol>(e)) return ex_to<symbol>(e).get_name();
    if (is_a<power>(e)) {
        const numeric k = ex_to<numeric>(e.op(1));
        std::string base = canonicalText(e.op(0));
        if (is_a<add>(e.op(0)) || is_a<mul>(e.op(0))) base = "(" + base + ")";
        else if (canonical(e.op(0)).sign < 0) base = "(-" + base + ")";
        return base + "^" + (k < 0 ? "(" + numericText(k) + ")" : numericText(k));
    }
    std::string out;
    if (is_a<mul>(e)) {
        numeric coefficient = 1;
        for (const auto& operand : e)
            if (is_a<numeric>(operand)) coefficient *= ex_to<numeric>(operand);
        if (abs(coefficient) != 1) out = canonicalText(coefficient);
        for (const auto& operand : sortedOperands(e)) {
            if (is_a<numeric>(operand)) continue;
            std::string t = canonicalText(operand);
            if (is_a<add>(operand)) t = "(" + t + ")";
            out += (out.empty() ? "" : "*") + t;
        }
        return out;
    }
    const int lead = canonical(e).sign;
    for (const auto& operand : sortedOperands(e)) {
        const bool negative = canonical(operand).sign != lead;
        const std::string t = canonicalText(operand);
        out += out.empty() ? (negative ? "-" + t : t) : (negative ? " - " : " + ") + t;
    }
    return out;
}
}  // namespace

std::string toText(const ex& e) {
    const std::string text = canonicalText(e);
    if (canonical(e).sign > 0) return text;
    return is_a<add>(e) ? "-(" + text + ")" : "-" + text;
}

}  // namespace lfrc::cas
