// libFuzzer harness of the export writers: the input is a model's name (any bytes). The MATLAB
// script written for an LFR of a model so named must hold the name in its first comment line only
// (no line more than for a plain name, no control character), each escape must read back as the
// name (MATLAB literal) or hold no control character and no Graphviz escape (labels), and what
// cairo draws must be UTF-8. A violation aborts; so do a crash and a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lfrc/realize/export/escape.hpp"
#include "lfrc/realize/export/export.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& name) {
    std::fprintf(stderr, "export writer: %s for a name of %zu bytes\n", what, name.size());
    std::abort();
}

bool hasControl(const std::string& text, bool newlineAllowed) {
    for (char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if ((u < 0x20 || u == 0x7f) && !(newlineAllowed && c == '\n')) return true;
    }
    return false;
}

// The text a MATLAB literal as matlabString writes it stands for: 'a''b' or ['a' char(10) 'b'].
bool readMatlabString(const std::string& literal, std::string& out) {
    std::size_t at = 0;
    const bool pieces = !literal.empty() && literal[0] == '[';
    if (pieces) ++at;
    while (at < literal.size()) {
        if (literal[at] == '\'') {
            for (++at;; ++at) {
                if (at >= literal.size()) return false;
                if (literal[at] != '\'') out += literal[at];
                else if (at + 1 < literal.size() && literal[at + 1] == '\'') out += literal[++at];
                else break;
            }
            ++at;
        } else if (literal.compare(at, 6, " char(") == 0) {
            const std::size_t close = literal.find(')', at);
            if (close == std::string::npos) return false;
            out += static_cast<char>(std::stoi(literal.substr(at + 6, close - at - 6)));
            at = close + 1;
            if (at < literal.size() && literal[at] == ' ') ++at;
        } else if (pieces && literal[at] == ']' && at + 1 == literal.size()) {
            return true;
        } else {
            return false;
        }
    }
    return !pieces;
}

bool validUtf8(const std::string& text) {
    for (std::size_t at = 0; at < text.size();) {
        const auto lead = static_cast<unsigned char>(text[at]);
        const std::size_t length = lead < 0x80           ? 1
                                   : (lead >> 5) == 0x6  ? 2
                                   : (lead >> 4) == 0xE  ? 3
                                   : (lead >> 3) == 0x1E ? 4
                                                         : 0;
        if (length == 0 || at + length > text.size()) return false;
        for (std::size_t k = 1; k < length; ++k)
            if ((static_cast<unsigned char>(text[at + k]) >> 6) != 0x2) return false;
        at += length;
    }
    return true;
}

std::size_t lines(const std::string& text) {
    std::size_t count = 0;
    for (char c : text) count += c == '\n';
    return count;
}

lfrc::realize::ExportedLfr exported(const std::string& name) {
    using namespace lfrc::realize;
    ExportedLfr e;
    e.model = name;
    e.method = "horner";
    e.lfr = Lfr(Eigen::MatrixXd::Identity(2, 2), {{0, 1}}, 1, 1);
    e.blockNames = {"x"};
    e.parameters = {{"x", 1, 2, 1.5, {}}};
    return e;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace lfrc::realize;
    const std::string name(reinterpret_cast<const char*>(data), size);
    static const std::size_t plainLines = lines(matlabFunction(exported("plain"), "lfr_fuzz"));
    const std::string script = matlabFunction(exported(name), "lfr_fuzz");
    if (lines(script) != plainLines) fail("the script's line count changed", name);
    if (hasControl(script, true)) fail("a control character in the script", name);
    const std::string literal = matlabString(name);
    std::string back;
    if (hasControl(literal, false) || !readMatlabString(literal, back) || back != name)
        fail("the MATLAB literal does not read back as the name", name);
    if (hasControl(printable(name), false)) fail("a control character left by printable", name);
    const std::string label = graphvizLabel(name);
    if (hasControl(label, false)) fail("a control character in a Graphviz label", name);
    for (std::size_t k = 0; k < label.size(); ++k)
        if (label[k] == '\\' && (k + 1 == label.size() || label[++k] != '\\')) fail("a Graphviz escape left", name);
    const std::string drawn = drawableText(name);
    if (!validUtf8(drawn) || hasControl(drawn, false)) fail("cairo text that is not clean UTF-8", name);
    return 0;
}
