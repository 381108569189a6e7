// A proof, not a sample: for an exact LFR (--exact), Fu(M, Delta) = G(delta) established in exact
// arithmetic on a tensor grid of rational points.
//
// The argument. Let p = det(I - A Delta), a polynomial with p(0) = 1 and degree at most r_i in
// delta_i (r_i: the size of delta_i's blocks); p Fu is a polynomial matrix of the same degree
// bounds (each entry of C Delta adj(I - A Delta) B takes delta_i from at most r_i columns). An
// entry of G is N/q in lowest terms (a Laurent polynomial over its monomial), with
// max(deg_i N, deg_i q) = f_i, the entry's floor (reduce::entryOrderFloors). So P = (p Fu) q - N p
// is a polynomial of degree at most D_i = r_i + f_i in delta_i. Where p and q do not vanish,
// Fu = G is P = 0. A polynomial of degree at most D_i in each variable that vanishes on a grid
// S_1 x ... x S_k with |S_i| = D_i + 1 is zero (induction on k: the coefficients of the powers of
// delta_k vanish at every point of the smaller grid). So if Fu and G agree exactly at every point
// of such a grid at which neither p nor q vanishes, they are equal as rational functions.
// A descriptor LFR's integrator block holds w = 1/s, one more variable of the same argument: G is
// then D + C w (E - A w)^-1 B (realize/lfr/descriptor.hpp), its floor in w at most the number of states.
#pragma once
#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/lfr/lfr.hpp"

namespace lfrc::realize {

// Grids whose walk (proof.cpp) would take more rational operations than this are not tried: about
// 40 s on small entries (generic's order 42, 11 million: 0.44 s).
constexpr double kProofWork = 1e9;

struct Proof {
    bool proved = false;
    bool refuted = false;         // Fu and G differ at a grid point: the LFR is wrong
    long points = 0;              // of the grid (with proved: every one of them checked)
    std::vector<long> gridSizes;  // D_i + 1 per parameter
    std::string failure;          // why not proved: a mismatch (the LFR is wrong), or the grid's size
    long largestBits = 0;         // of the entries of M (numerator or denominator)
    double seconds = 0;
};

// Fu(lfr) against the matrix `expected` in the LFR's coordinates (the model's matrix, normalized by
// normalizeExpressions when the LFR is normalized); parameters: the symbols of the coordinates, and
// for an LFR with an integrator block one more, last: the symbol of 1/s in `expected`.
Proof proveEqual(const ExactLfr& lfr, const GiNaC::matrix& expected, const std::vector<GiNaC::symbol>& parameters,
                 double maxWork = kProofWork);

}  // namespace lfrc::realize
