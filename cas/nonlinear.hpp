// Nonlinear models [Marcos et al., §3]: the state-space matrix of Eq. (11) and the symbolic
// linearization at a general equilibrium. Symbolic only; the LFT route of Lemma 1 is in realize/.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "lfrc/cas/model.hpp"

namespace lfrc::cas {

// Eq. (11): f = f1 x + f2 u + f3 u_f, one row per equation. Every term of an equation (numerators
// distributed, denominators kept with their term) goes to one column: an input's when it is linear in exactly that
// input and the denominator holds no input (f2(x) u, the paper's structural assumption); else the first state it has a
// positive power of (f1(x) x); else the fictitious input u_f = 1 (f3). The coefficients keep the rest, so states and
// inputs may remain in them: those are the signal parameters.
struct AffineSplit {
    GiNaC::matrix matrix;          // rows: equations; columns: states, inputs, then u_f if needed
    bool fictitiousInput = false;  // some f3 or g3 is not zero
};
AffineSplit affineSplit(const GiNaC::exvector& equations, const std::vector<GiNaC::symbol>& states,
                        const std::vector<GiNaC::symbol>& inputs);

// The Jacobian [df/dx df/du; dg/dx dg/du] of a nonlinear model as a matrix model of its own: its
// parameters are the model's parameters (substitutions kept) and the equilibrium values x_eq, u_eq
// (named "<state>_eq", with the states' and inputs' ranges and nominal values); trimmed variables
// are replaced by their trim expressions, and those in `fixed` (by name, x or x_eq) by the number.
struct Linearization {
    Model model;
    // An expression of the nonlinear model at the equilibrium, in `model`'s symbols.
    GiNaC::ex atEquilibrium(const GiNaC::ex& e) const;
    GiNaC::exmap trimmed, fixed, renamed;
    // Where a trimmed state or input leaves its declared range (the equilibrium family is still
    // linearized: the range is the user's statement, the trim the model's).
    std::vector<std::string> notes;
};
Linearization linearization(const Model& nonlinear,
                            const std::vector<std::pair<std::string, GiNaC::numeric>>& fixed = {});

// The name of a state's or input's equilibrium value in the linearization model.
std::string equilibriumName(const std::string& variable);

}  // namespace lfrc::cas
