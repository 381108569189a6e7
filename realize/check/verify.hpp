// Accuracy check of every printed LFR: G and Fu(M, Delta) evaluated at random points of the
// parameter box; the maximum 2-norm of the difference, absolute and relative to max(1, |G|).
// The check cannot pass empty: it needs `samples` points where the model is finite (a point at a
// pole of the model is replaced by another), a finite M, and an error within the tolerance.
#pragma once
#include <cstdint>
#include <string>

#include "cas/model.hpp"
#include "cas/tolerances.hpp"
#include "realize/check/reference.hpp"
#include "realize/lfr/lfr.hpp"

namespace lfrc::realize {

struct VerifyOptions {
    int samples = cas::kVerifySamples;  // >= 1
    std::uint64_t seed = 1;
    double tolerance = cas::kVerifyTolerance;  // relative, in (0, 1)
};
// InputError naming the option when a value would make the check vacuous.
void checkVerifyOptions(const VerifyOptions& options);

struct Verification {
    double maxAbsoluteError = 0;
    double maxRelativeError = 0;
    int samples = 0;   // points checked (the model finite there)
    int replaced = 0;  // points at a pole of the model, replaced by others
    double tolerance = cas::kVerifyTolerance;
    bool passed = false;
    std::string failure;  // why it did not pass
};

// Samples t uniformly in [-1, 1]^k (and, when the LFR has an integrator block, s in [0.5, 5]). For a
// normalized LFR the LFR is evaluated at t and the model at delta = map(t); otherwise both at delta =
// the point of [min, max] that t stands for.
Verification verify(const Lfr& lfr, const cas::Model& model, const Reference& reference, bool normalized,
                    const VerifyOptions& options);

}  // namespace lfrc::realize
