// An interconnection file (cas/interconnection.hpp) realized: each model subsystem by the options
// given (the method, normalization), each uncertainty as its elementary system (ucomplex, ultidyn),
// connected by signal names and reduced in one call (realize/lfr/system.hpp), then checked against
// the same connection of the models' own values at random points (and frequencies).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "lfrc/cas/interconnection.hpp"
#include "lfrc/realize/check/interconnection_check.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/system.hpp"

namespace lfrc::realize {

struct InterconnectionResult {
    System system;                                             // connected and minimal
    Index connectedOrder = 0;                                  // before the reduction
    std::vector<std::pair<std::string, RealizeResult>> parts;  // the model subsystems, realized
    InterconnectionCheck check;
    double seconds = 0;
};

// The subsystems realized and connected; InputError naming the subsystem when one fails.
InterconnectionResult realizeInterconnection(const cas::Interconnection& x, const RealizeOptions& options);

}  // namespace lfrc::realize
