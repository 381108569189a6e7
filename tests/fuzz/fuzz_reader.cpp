// libFuzzer harness of the readers: the first byte chooses the expression reader (with a small
// name table) or the model reader (JSON: a model or an interconnection, whose model files are
// looked for beside the fuzzer); every other byte is the text. A clear lfrc::Error is
// the expected answer to bad input; any other exception, a crash, a hang or a sanitizer report is
// a bug. Seeded with examples/*.json (see run.sh).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interconnection.hpp"
#include "lfrc/cas/model.hpp"
#include "lfrc/cas/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    try {
        if (data[0] % 2 == 0) {
            static const GiNaC::symbol x("x"), y("y");
            static const lfrc::cas::NameTable names{{"x", x}, {"y", y}, {"c", GiNaC::numeric(3, 7)}};
            lfrc::cas::parseExpression(text, names);
        } else {
            lfrc::cas::readModelOrInterconnectionText(text, "fuzz");
        }
    } catch (const lfrc::Error&) {
        // the reader refused the input with a message: fine
    } catch (const std::exception& e) {
        std::fprintf(stderr, "uncaught exception from the reader: %s\n", e.what());
        std::abort();
    }
    return 0;
}
