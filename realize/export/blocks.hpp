// The one notation of an LFR's blocks, used by every command and export: a block is named by its
// parameter, `1` (the constant block) or `1/s` (the integrator); sizes print as {m 2, V 3}, in the
// model's parameter order.
#pragma once
#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/lfr/lfr.hpp"

namespace lfrc::realize {

std::string blockName(const cas::Model& model, const BlockLabel& label);
// The total block size of each parameter of the model, in its order.
std::vector<long> parameterBlockSizes(const cas::Model& model, const Lfr& lfr);
// "{m 2, V 3}" from the sizes per parameter (fewer sizes than parameters: those only); with
// nonZeroOnly the parameters of size 0 are left out ("{}" when all are). Signals (states, inputs)
// are marked "(state)", "(input)"; they and substituted parameters are left out where of size 0.
std::string blocksText(const cas::Model& model, const std::vector<long>& sizes, bool nonZeroOnly = false);
// The same with the integrator and constant blocks after it:
// "{m 2, V 3} + integrator block 1/s of size 4 + constant block 1 of size 18".
std::string blocksText(const cas::Model& model, const Lfr& lfr);

}  // namespace lfrc::realize
