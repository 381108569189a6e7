// libFuzzer harness of the C++ Model builders: the bytes are a program of builder calls (parameters,
// constants, definitions, substitutions, states, inputs, matrices, descriptor systems, dynamics,
// trims) with names, numbers and expressions drawn from small vocabularies that hold the hostile
// cases (empty and reserved names, NaN and huge numbers, ragged rows, ^1000000, 1e400, a division
// by zero), then the checks a realization starts with and the symbolic linearization.
//
// Properties: a call either succeeds or throws lfrc::Error (never another exception, a crash or a
// sanitizer report); a call that throws leaves the model as it was (a builder that failed half-way
// is the C++ form of an interrupted call: the calls after it must see a consistent model).
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/model.hpp"
#include "lfrc/cas/nonlinear.hpp"

namespace {

using lfrc::cas::Model;

const char* const kNames[] = {"m",    "x",    "y",   "u",        "m",    "",       "1x", "a b", "pi", "I",
                              "sqrt", "x_eq", "m\n", "\xce\xb1", "\xff", "Digits", "e",  "_",   "xx", "q"};
const char* const kTokens[] = {"m",       "x",      "y",   "u",     "q",    "1",     "2",  "0",        "0.061601",
                               "1e400",   "1e-400", "+",   "-",     "*",    "/",     "^",  "^1000000", "^-3",
                               "(",       ")",      "/0",  "sqrt(", "abs(", ",",     " ",  "3/7",      "x^2",
                               "1/(x-1)", "(m+1)",  "nan", "inf",   "\x01", "m^2*x", "u*x"};
const char* const kOperators[] = {"+", "-", "*", "/", "*", "+"};
const char* const kNumberTexts[] = {"0",        "1",     "-1",     "0.5",    "1/3",
                                    "0.061601", "1e400", "-1e400", "1e-400", "nan",
                                    "inf",      "",      "x",      "2^1000", "99999999999999999999999999999",
                                    "1/0",      " 3 ",   "0x10"};

std::string pick(FuzzedDataProvider& in, const char* const* list, std::size_t n) {
    return list[in.ConsumeIntegralInRange<std::size_t>(0, n - 1)];
}
template <std::size_t N>
std::string pick(FuzzedDataProvider& in, const char* const (&list)[N]) {
    return pick(in, list, N);
}

std::string name(FuzzedDataProvider& in) {
    return in.ConsumeBool() ? pick(in, kNames) : in.ConsumeRandomLengthString(8);
}

// A term of the grammar (a name, a number, a power, a parenthesized sum), or a hostile token.
std::string term(FuzzedDataProvider& in, int depth) {
    switch (in.ConsumeIntegralInRange(0, depth > 2 ? 2 : 4)) {
        case 0: return pick(in, kTokens);
        case 1: return pick(in, kNames, 5);  // m, x, y, u, m: names the skeletons declare
        case 2: return pick(in, kNumberTexts, 6);
        case 3: return pick(in, kNames, 5) + "^" + std::to_string(in.ConsumeIntegralInRange(-3, 4));
        default: {
            std::string sum = "(" + term(in, depth + 1);
            for (int k = in.ConsumeIntegralInRange(0, 2); k > 0; --k) sum += pick(in, kOperators) + term(in, depth + 1);
            return sum + ")";
        }
    }
}

std::string expression(FuzzedDataProvider& in) {
    if (in.ConsumeIntegralInRange(0, 7) == 0) return in.ConsumeRandomLengthString(24);
    std::string text = term(in, 0);
    for (int k = in.ConsumeIntegralInRange(0, 4); k > 0; --k) text += pick(in, kOperators) + term(in, 0);
    return text;
}

// Exact numbers of every size: small integers and fractions, 10^k up to k = 400, and their negatives.
GiNaC::numeric number(FuzzedDataProvider& in) {
    switch (in.ConsumeIntegralInRange(0, 3)) {
        case 0: return in.ConsumeIntegralInRange(-3, 3);
        case 1: return GiNaC::numeric(in.ConsumeIntegralInRange(-9, 9), in.ConsumeIntegralInRange(1, 9));
        case 2:
            return GiNaC::numeric(in.ConsumeBool() ? 1 : -1) *
                   GiNaC::numeric(10).power(in.ConsumeIntegralInRange(0, 400));
        default: return GiNaC::numeric(in.ConsumeIntegralInRange(-1000, 1000), 1000);
    }
}

std::vector<std::vector<std::string>> rows(FuzzedDataProvider& in) {
    std::vector<std::vector<std::string>> m(in.ConsumeIntegralInRange(0, 3));
    const int width = in.ConsumeIntegralInRange(0, 3);
    for (auto& row : m) {
        row.resize(in.ConsumeIntegralInRange(0, 7) == 0 ? in.ConsumeIntegralInRange(0, 3) : width);  // ragged
        for (auto& entry : row) entry = expression(in);
    }
    return m;
}

std::vector<std::pair<std::string, std::string>> equations(FuzzedDataProvider& in) {
    std::vector<std::pair<std::string, std::string>> e(in.ConsumeIntegralInRange(0, 3));
    for (auto& [variable, value] : e) variable = name(in), value = expression(in);
    return e;
}

// One builder call chosen by the next byte.
void call(Model& model, FuzzedDataProvider& in) {
    switch (in.ConsumeIntegralInRange(0, 14)) {
        case 0: model.addParameter(name(in), number(in), number(in)); break;
        case 1: model.addParameter(name(in), number(in), number(in), number(in)); break;
        case 2: model.addConstant(name(in), pick(in, kNumberTexts)); break;
        case 3: model.addConstant(name(in), number(in)); break;
        case 4: model.addDefinition(name(in), expression(in)); break;
        case 5: model.addSubstitution(name(in), expression(in)); break;
        case 6: model.addState(name(in), number(in), number(in), number(in)); break;
        case 7: model.addInput(name(in), number(in), number(in), number(in)); break;
        case 8: model.setMatrix(rows(in)); break;
        case 9: model.setSystem(rows(in), rows(in), rows(in), rows(in), rows(in)); break;
        case 10: model.setDynamics(equations(in), equations(in)); break;
        case 11: model.addTrim(name(in), expression(in)); break;
        case 12: model.parse(expression(in)); break;
        case 13: model.parseNumber(pick(in, kNumberTexts), "fuzz"); break;
        default: model.addEquilibrium(name(in), number(in), number(in), number(in)); break;
    }
}

// What a realization starts with; each may refuse the model.
void checks(const Model& model) {
    model.checkComplete();
    if (model.hasMatrix()) {
        (void)model.matrix();
        (void)model.structuredMatrix();
    }
    model.checkNominalPoint();
    (void)model.checkPolesInBox();
    if (model.nonlinear()) (void)lfrc::cas::linearization(model, {});
}

[[noreturn]] void fail(const char* what, const char* detail) {
    std::fprintf(stderr, "%s: %s\n", what, detail);
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider in(data, size);
    Model model("fuzz");
    try {
        // A skeleton first, so that the calls after it meet a model that can be realized: parameters in
        // good ranges (a matrix model), or a nonlinear one (m; state x, input u), or nothing.
        const int skeleton = in.ConsumeIntegralInRange(0, 2);
        if (skeleton > 0) {
            model.addParameter("m", 1, 2);
            if (skeleton == 1) model.addParameter("x", -1, 1);
            if (skeleton == 2) {
                model.addState("x", -1, 1, 0);
                model.addInput("u", -1, 1, 0);
                try {
                    model.setDynamics({{"x", expression(in)}}, {{"y", expression(in)}});
                } catch (const lfrc::Error&) {
                    // equations the model refuses: the calls below meet it without dynamics
                }
            }
        }
        for (int k = in.ConsumeIntegralInRange(1, 12); k > 0 && in.remaining_bytes() > 0; --k) {
            const auto parameters = model.parameters().size();
            const bool hadMatrix = model.hasMatrix(), hadSystem = model.system().has_value(),
                       hadDynamics = model.nonlinear().has_value();
            try {
                call(model, in);
            } catch (const lfrc::Error&) {
                // refused with a message: the model must be as it was
                if (model.parameters().size() != parameters || model.hasMatrix() != hadMatrix ||
                    model.system().has_value() != hadSystem || model.nonlinear().has_value() != hadDynamics)
                    fail("a builder that threw changed the model", model.name().c_str());
            }
        }
        checks(model);
    } catch (const lfrc::Error&) {
        // a check refused the model with a message: fine
    } catch (const std::exception& e) {
        fail("uncaught exception from the Model builders", e.what());
    }
    return 0;
}
