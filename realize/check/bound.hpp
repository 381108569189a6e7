// Lower bounds of the LFR order [Hecker, §3.6].
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"

namespace lfrc::realize {

struct OrderBound {
    long lowerBound = 0;       // sum of the one-parameter minimal orders
    std::vector<long> blocks;  // per parameter
    long simpleBound = 0;      // sum over parameters of the largest degree of an entry
    std::vector<long> simpleBlocks;
    std::string note;  // when interrupted: how many parameters were done
};

// The Hankel ranks modulo large primes (fast; each is a lower bound of the rank over Q, so the
// result is always a valid bound, and equal to the exact one unless the primes divide all maximal
// minors), or exactly over Q (slow for high degrees; kept to cross-check the modular one).
enum class BoundArithmetic { Modular, Rational };

// For each parameter, the others are fixed at random rational points of the box (a descriptor
// system also at a rational frequency s0) and the minimal order of the one-parameter matrix
// G_i(delta_i) is computed exactly: its McMillan degree, the rank
// of the block Hankel matrix of its Taylor coefficients at a regular rational point.
OrderBound orderBound(const cas::Model& model, std::uint64_t seed = 1,
                      BoundArithmetic arithmetic = BoundArithmetic::Modular);

}  // namespace lfrc::realize
