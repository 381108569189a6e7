// Well-posedness over the parameter box: does a denominator of the model vanish somewhere in the
// box? Exactly for denominators in one parameter (Sturm sequences over the rationals); for several,
// interval bounds refined by subdivision, with a sampled fallback that says it is one.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lfrc::cas {

struct Box {
    std::vector<GiNaC::symbol> parameters;
    std::vector<GiNaC::numeric> min, max;
};

struct ZeroSearch {
    enum class Outcome { NoZero, Zero, Undecided } outcome = Outcome::NoZero;
    bool proven = true;                 // false: the answer rests on samples
    std::vector<GiNaC::numeric> point;  // Zero: a point of the box at (or next to) the zero
    std::string how;                    // "Sturm sequence", "interval bounds", "samples"
};

// Searches a zero of the polynomial p (rational coefficients, symbols of the box) in the closed box.
ZeroSearch findZero(const GiNaC::ex& p, const Box& box);

}  // namespace lfrc::cas
