// Accuracy check of every printed LFR: G and Fu(M, Delta) evaluated at random points of the
// parameter box; the maximum 2-norm of the difference, absolute and relative to max(1, |G|).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "cas/model.hpp"
#include "realize/check/reference.hpp"
#include "realize/lfr/lfr.hpp"
#include "realize/lfr/normalize.hpp"

namespace lfrc::realize {

struct Verification {
    double maxAbsoluteError = 0;
    double maxRelativeError = 0;
    int samples = 0;
    int skipped = 0;  // points where the model itself is not finite
};

// Samples t uniformly in [-1, 1]^k (and, when the LFR has an integrator block, s in [0.5, 5]). For a normalized LFR the
// LFR is evaluated at t and the model at delta = map(t); otherwise both at delta = the point of [min, max] that t
// stands for.
Verification verify(const Lfr& lfr, const cas::Model& model, const Reference& reference, bool normalized, int samples,
                    std::uint64_t seed);

}  // namespace lfrc::realize
