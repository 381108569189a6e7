// The check of an interconnection's system (realize/driver/interconnection): at random points (and
// frequencies) the system against the same connection of the models' own values.
#pragma once
#include <complex>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lfrc/cas/interconnection.hpp"
#include "lfrc/cas/tolerances.hpp"
#include "lfrc/realize/lfr/system.hpp"

namespace lfrc::realize {

// One point of the check: the parameters (physical values by name), the full blocks, s, and the
// connection of the models' values there (what an exported LFR must reproduce).
struct InterconnectionPoint {
    ParameterValues values;
    FullBlockValues full;
    std::optional<std::complex<double>> s;
    Eigen::MatrixXcd expected;
};

struct InterconnectionCheck {
    std::vector<InterconnectionPoint> points;
    double maxRelativeError = 0;  // 2-norm of the difference relative to max(1, |G|)
    int samples = 0;              // points (each with its s where the system is dynamic)
    int frequencies = 0;          // of them, on the imaginary axis
    double tolerance = cas::kVerifyTolerance;
    bool passed = false;
    std::string failure;
};

// The system against the models' values: real parameters uniform in their ranges, complex ones in
// their discs, full blocks random of norm up to their bound; s alternately real in [0.5, 5] and
// j omega with omega in [0.5, 5] where the system is dynamic.
InterconnectionCheck checkInterconnection(const cas::Interconnection& x, const System& system, int samples,
                                          std::uint64_t seed, double tolerance = cas::kVerifyTolerance);

}  // namespace lfrc::realize
