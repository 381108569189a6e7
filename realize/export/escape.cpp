#include "lfrc/realize/export/escape.hpp"

#include <cstdio>

namespace lfrc::realize {

namespace {

bool isControl(unsigned char c) { return c < 0x20 || c == 0x7f; }

std::string hexEscape(unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02X", c);
    return buf;
}

// \n, \t, \r for the common ones, \xHH for the rest.
std::string controlEscape(unsigned char c) {
    switch (c) {
        case '\n': return "\\n";
        case '\t': return "\\t";
        case '\r': return "\\r";
        default: return hexEscape(c);
    }
}

// The length of the UTF-8 sequence that starts at text[at], 0 when it is not valid UTF-8.
std::size_t utf8Length(const std::string& text, std::size_t at) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(at);
    std::size_t length = lead < 0x80           ? 1
                         : (lead >> 5) == 0x6  ? 2
                         : (lead >> 4) == 0xE  ? 3
                         : (lead >> 3) == 0x1E ? 4
                                               : 0;
    if (length == 0 || at + length > text.size()) return 0;
    for (std::size_t k = 1; k < length; ++k)
        if ((byte(at + k) >> 6) != 0x2) return 0;
    return length;
}

}  // namespace

std::string matlabString(const std::string& text) {
    std::string out = "'";
    bool pieces = false;
    for (char c : text) {
        if (isControl(static_cast<unsigned char>(c))) {
            out += "' char(" + std::to_string(static_cast<unsigned char>(c)) + ") '";
            pieces = true;
        } else {
            out += c == '\'' ? std::string("''") : std::string(1, c);
        }
    }
    out += "'";
    return pieces ? "[" + out + "]" : out;
}

std::string printable(const std::string& text) {
    std::string out;
    for (char c : text) out += isControl(static_cast<unsigned char>(c)) ? controlEscape(c) : std::string(1, c);
    return out;
}

std::string graphvizLabel(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\\') out += "\\\\";
        else if (isControl(static_cast<unsigned char>(c))) out += "\\" + controlEscape(c);
        else out += c;
    }
    return out;
}

std::string drawableText(const std::string& text) {
    std::string out;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t length = utf8Length(text, at);
        if (length == 0) {
            out += '?';
            ++at;
            continue;
        }
        const unsigned char c = static_cast<unsigned char>(text[at]);
        out += isControl(c) ? controlEscape(c) : text.substr(at, length);
        at += length;
    }
    return out;
}

}  // namespace lfrc::realize
