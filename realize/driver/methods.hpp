// The one list of methods. Everything that names a method iterates it: `realize --method`,
// `compare`, `--help`, the README check and the conformance tests. Adding a method is its own
// files plus one entry in methods.cpp.
#pragma once
#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/reduce/pass.hpp"

namespace lfrc::realize {

struct RealizeOptions;

// The options only some methods take; a method lists the ones it takes, the options table
// (options.hpp) names them.
enum MethodOption : unsigned {
    kTakesTryHard = 1u << 0,       // --tryhard
    kTakesSplit = 1u << 1,         // --split
    kTakesOrder = 1u << 2,         // --order
    kTakesCoefficients = 1u << 3,  // --coefficients
    kTakesBeam = 1u << 4,          // --beam
    kTakesExhaustive = 1u << 5,    // --exhaustive
};

// A numerical method: the model's matrix (the descriptor matrix for systems) straight to an LFR,
// without a symbolic form; --order is its parameter order, --tryhard searches the `search` space,
// whose winner gives PassChoices::parameterOrder.
using NumericalMethod = NumericalRealization (*)(const GiNaC::matrix& m, const reduce::PassOptions& options);

struct Method {
    const char* name;
    const char* summary;                     // one line, for --help and the README
    unsigned takes;                          // MethodOption bits
    bool neverWorseThanNone;                 // a promise the conformance suite checks
    reduce::MatrixPass rewrite = nullptr;    // symbolic: matrix -> form
    reduce::SearchSpaceOf search = nullptr;  // its --tryhard search space
    NumericalMethod numerical = nullptr;     // numerical: matrix -> LFR
    bool entrywise = false;                  // its form is entry by entry (row blocks would give the same)
    // Its starts are the other methods' forms and searches (best): compare's row of it takes the
    // lowest of its own further starts and the other rows.
    bool multiStart = false;
    // Its pass only reads the entries as they stand (microseconds): compare computes its form before
    // the rows, and a row whose form an earlier one's equals takes that row's result.
    bool readsEntries = false;
    bool accepts(MethodOption option) const { return (takes & option) != 0; }
};

const std::vector<Method>& methods();
// The method realize, linearize, eval and Python use when none is named: variable splitting with the
// ETD gives the lowest order after n-D reduction of the methods that take well under a second on
// every example (a29 11, the generic model 42, F-16 56, roll dynamics 11; lfrc-bench prints them
// beside the others).
constexpr const char* kDefaultMethod = "vs_etd";
// The method of that name (kDefaultMethod for an empty name); InputError listing the known ones otherwise.
const Method& findMethod(const std::string& name);
// "horner, parfrac, confrac": the methods that take an option, for messages.
std::string methodsTaking(MethodOption option);
// "none|written|...": the names, joined.
std::string methodNames(const std::string& separator);

}  // namespace lfrc::realize
