// Recursive-descent reader (GiNaC's own parser turns decimals into floats, reads x^-2*y as
// x^(-2*y), knows I/Pi/beta as built-ins and reports no positions).
#include "lfrc/cas/parser.hpp"

#include <cctype>
#include <cstdio>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/suggest.hpp"

namespace lfrc::cas {
using namespace GiNaC;

namespace {

constexpr int kMaxNesting = 200;
constexpr long kMaxNumberBits = 200000;         // a literal or constant power beyond this is refused
constexpr std::size_t kMaxLiteralLength = 400;  // characters of one number literal

struct Parsed {
    ex value;
    std::size_t begin;  // 0-based offsets into the text, [begin, end)
    std::size_t end;
};

class Reader {
public:
    Reader(const std::string& text, const NameTable& names) : text_(text), names_(names) {}

    ex run() {
        if (text_.size() > kMaxExpressionLength)
            fail("expression of " + std::to_string(text_.size()) + " characters is too long (at most " +
                     std::to_string(kMaxExpressionLength) + ")",
                 0);
        skipSpace();
        if (pos_ == text_.size()) fail("empty expression", pos_);
        Parsed result = sum();
        skipSpace();
        if (pos_ != text_.size()) fail("unexpected " + characterAt(pos_), pos_);
        return result.value;
    }

private:
    [[noreturn]] void fail(const std::string& why, std::size_t at) const { throw ParseError(why, at + 1); }
    std::string snippet(const Parsed& p) const { return text_.substr(p.begin, p.end - p.begin); }

    void skipSpace() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    bool accept(char c) {
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }

    // Guards every operation that can blow up or divide by zero, reporting the operator's column.
    template <class F>
    ex guarded(F&& op, std::size_t at) const {
        try {
            return op();
        } catch (const std::domain_error&) {  // GiNaC's pole_error is one
            fail("division by zero", at);
        }
    }
    void checkSize(const ex& value, const Parsed& where) const {
        if (degreeBound(value) > kMaxDegree)
            fail("degree of '" + snippet(where) + "' exceeds " + std::to_string(kMaxDegree), where.begin);
        if (is_a<numeric>(value)) {
            const numeric& n = ex_to<numeric>(value);
            if (n.numer().int_length() + n.denom().int_length() > kMaxNumberBits)
                fail("number '" + snippet(where) + "' is too large", where.begin);
        }
    }

    Parsed sum() {
        skipSpace();
        Parsed left = product();
        for (;;) {
            skipSpace();
            if (pos_ >= text_.size() || (text_[pos_] != '+' && text_[pos_] != '-')) return left;
            char op = text_[pos_++];
            Parsed right = product();
            left.value = op == '+' ? left.value + right.value : left.value - right.value;
            left.end = right.end;
        }
    }

    Parsed product() {
        skipSpace();
        Parsed left = unary();
        for (;;) {
            skipSpace();
            if (pos_ >= text_.size() || (text_[pos_] != '*' && text_[pos_] != '/')) return left;
            std::size_t at = pos_;
            char op = text_[pos_++];
            Parsed right = unary();
            if (op == '/' && right.value.is_zero())
                fail("division by zero: '" + snippet(right) + "' is 0", right.begin);
            left.value = guarded([&] { return op == '*' ? left.value * right.value : left.value / right.value; }, at);
            left.end = right.end;
            checkSize(left.value, left);
        }
    }

    // Signs in a loop, not by recursion: 200,000 of them must not overflow the stack.
    Parsed unary() {
        skipSpace();
        const std::size_t begin = pos_;
        bool negative = false;
        while (pos_ < text_.size() && (text_[pos_] == '-' || text_[pos_] == '+')) {
            negative ^= text_[pos_] == '-';
            ++pos_;
            skipSpace();
        }
        const bool anySign = pos_ != begin;
        Parsed operand = powerExpr();
        if (!anySign) return operand;
        return {negative ? -operand.value : operand.value, begin, operand.end};
    }

    // base ^ exponent, where the exponent is a signed primary: x^-2*y = x^(-2) * y, -x^2 = -(x^2).
    Parsed powerExpr() {
        Parsed base = primary();
        skipSpace();
        if (pos_ >= text_.size() || text_[pos_] != '^') return base;
        std::size_t caret = pos_++;
        skipSpace();
        std::size_t expBegin = pos_;
        bool negative = false;
        while (pos_ < text_.size() && (text_[pos_] == '-' || text_[pos_] == '+')) {
            negative ^= text_[pos_] == '-';
            ++pos_;
            skipSpace();
        }
        Parsed exponent = primary();
        exponent.begin = expBegin;
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == '^') fail("'a^b^c' is ambiguous: write (a^b)^c or a^(b^c)", pos_);
        ex k = negative ? -exponent.value : exponent.value;
        if (!is_a<numeric>(k)) {
            std::string why = "exponent '" + snippet(exponent) + "' is not a constant";
            if (is_a<numeric>(base.value) || !k.info(info_flags::polynomial))
                fail(why + ": a parameter in an exponent is not rational", exponent.begin);
            fail(why + ": only integer powers are rational", exponent.begin);
        }
        const numeric& kn = ex_to<numeric>(k);
        if (!kn.is_integer())
            fail("exponent '" + snippet(exponent) + "' is not an integer: only integer powers are rational",
                 exponent.begin);
        if (abs(kn) > kMaxExponent)
            fail("exponent '" + snippet(exponent) + "' is too large (at most " + std::to_string(kMaxExponent) + ")",
                 exponent.begin);
        if (base.value.is_zero() && kn < 0) fail("division by zero: 0 to a negative power", caret);
        // Refused here, not by GiNaC: its exception out of pow() leaks the half-built power.
        if (base.value.is_zero() && kn.is_zero()) fail("0^0 is undefined", caret);
        Parsed result{guarded([&] { return pow(base.value, k); }, caret), base.begin, exponent.end};
        checkSize(result.value, result);
        return result;
    }

    Parsed primary() {
        skipSpace();
        if (++depth_ > kMaxNesting) fail("expression nested too deeply", pos_);
        struct Leave {
            int& d;
            ~Leave() { --d; }
        } leave{depth_};
        if (pos_ >= text_.size()) fail("expression ends where a number, a name or '(' was expected", pos_);
        char c = text_[pos_];
        std::size_t begin = pos_;
        if (c == '(') {
            ++pos_;
            Parsed inner = sum();
            if (!accept(')')) fail("missing ')' for the '(' at column " + std::to_string(begin + 1), pos_);
            return {inner.value, begin, pos_};
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
        fail("unexpected " + characterAt(pos_), pos_);
    }

    // The character at `at` as the user sees it: a whole UTF-8 sequence, or a named control byte.
    std::string characterAt(std::size_t at) const {
        const auto byte = static_cast<unsigned char>(text_[at]);
        if (byte == 0) return "NUL byte (\\0)";
        if (byte < 0x20 || byte == 0x7f) {
            char code[32];
            std::snprintf(code, sizeof code, "control byte 0x%02x", byte);
            return code;
        }
        std::size_t length = byte < 0x80           ? 1
                             : (byte >> 5) == 0x6  ? 2
                             : (byte >> 4) == 0xe  ? 3
                             : (byte >> 3) == 0x1e ? 4
                                                   : 1;
        length = std::min(length, text_.size() - at);
        return "'" + text_.substr(at, length) + "'" + (byte >= 0x80 ? " (not an ASCII letter: names are ASCII)" : "");
    }

    Parsed number() {
        std::size_t begin = pos_;
        auto digits = [&] {
            std::size_t start = pos_;
            while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
            return pos_ - start;
        };
        std::size_t count = digits();
        if (pos_ < text_.size() && text_[pos_] == '.') {
            ++pos_;
            count += digits();
        }
        if (count == 0) fail("malformed number", begin);
        if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
            std::size_t save = pos_++;
            if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
            if (digits() == 0) pos_ = save;
        }
        if (pos_ < text_.size() &&
            (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_' || text_[pos_] == '.'))
            fail("malformed number '" + text_.substr(begin, pos_ + 1 - begin) + "'", begin);
        if (pos_ - begin > kMaxLiteralLength)
            fail("number literal of " + std::to_string(pos_ - begin) + " characters is too long (at most " +
                     std::to_string(kMaxLiteralLength) + ")",
                 begin);
        std::string literal = text_.substr(begin, pos_ - begin);
        try {
            return {parseDecimal(literal), begin, pos_};
        } catch (const Error& e) {
            fail(e.what(), begin);
        }
    }

    Parsed name() {
        std::size_t begin = pos_;
        while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
            ++pos_;
        std::string id = text_.substr(begin, pos_ - begin);
        std::size_t after = pos_;
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == '(') {
            int level = 0;
            std::size_t end = pos_;
            for (; end < text_.size(); ++end) {
                if (text_[end] == '(') ++level;
                if (text_[end] == ')' && --level == 0) break;
            }
            fail("function call '" + text_.substr(begin, std::min(end + 1, text_.size()) - begin) +
                     "' is not rational: only + - * / and integer powers are allowed",
                 begin);
        }
        pos_ = after;
        auto found = names_.find(id);
        if (found == names_.end()) {
            std::vector<std::string> known;
            for (const auto& [name, value] : names_) known.push_back(name);
            fail("unknown name '" + id + "'" + didYouMean(id, known), begin);
        }
        return {found->second, begin, pos_};
    }

    const std::string& text_;
    const NameTable& names_;
    std::size_t pos_ = 0;
    int depth_ = 0;
};

}  // namespace

numeric parseDecimal(const std::string& literal) {
    std::size_t pos = 0;
    std::string mantissa;
    long fractionDigits = 0;
    bool inFraction = false;
    for (; pos < literal.size() && literal[pos] != 'e' && literal[pos] != 'E'; ++pos) {
        char c = literal[pos];
        if (c == '.') {
            if (inFraction) throw InputError("malformed number '" + literal + "'");
            inFraction = true;
        } else if (std::isdigit(static_cast<unsigned char>(c))) {
            mantissa += c;
            fractionDigits += inFraction;
        } else {
            throw InputError("malformed number '" + literal + "'");
        }
    }
    if (mantissa.empty()) throw InputError("malformed number '" + literal + "'");
    long exponent = 0;
    if (pos < literal.size()) {
        std::string e = literal.substr(pos + 1);
        if (e.empty() || e.size() > 6) throw InputError("exponent of '" + literal + "' is malformed or too large");
        exponent = std::stol(e);
    }
    long scale = exponent - fractionDigits;
    if (std::labs(scale) > 1000)
        throw InputError("number '" + literal + "' is out of range (decimal exponent beyond 1000)");
    // Strip leading zeros so CLN reads the mantissa as a decimal integer.
    std::size_t nz = mantissa.find_first_not_of('0');
    numeric value = nz == std::string::npos ? numeric(0) : numeric(mantissa.substr(nz).c_str());
    return value * pow(numeric(10), numeric(scale));
}

bool isIdentifier(const std::string& name) {
    if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

ex parseExpression(const std::string& text, const NameTable& names) { return Reader(text, names).run(); }

}  // namespace lfrc::cas
