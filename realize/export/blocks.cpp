#include "lfrc/realize/export/blocks.hpp"

namespace lfrc::realize {

std::string blockName(const cas::Model& model, const BlockLabel& label) {
    if (label.ofParameter()) return model.parameters().at(label.param).name;
    return kindInfo(label.kind).name;
}

std::vector<long> parameterBlockSizes(const cas::Model& model, const Lfr& lfr) {
    std::vector<long> sizes;
    for (std::size_t i = 0; i < model.parameters().size(); ++i) sizes.push_back(lfr.parameterSize(static_cast<int>(i)));
    return sizes;
}

std::string blocksText(const cas::Model& model, const std::vector<long>& sizes, bool nonZeroOnly) {
    std::string out;
    for (std::size_t i = 0; i < std::min(sizes.size(), model.parameters().size()); ++i) {
        const auto& p = model.parameters()[i];
        // Signals and substituted parameters are named only where they occur.
        const bool always = p.role == cas::Role::Parameter || p.role == cas::Role::Equilibrium;
        if ((nonZeroOnly || !always) && sizes[i] == 0) continue;
        out += (out.empty() ? "" : ", ") + p.name + " " + std::to_string(sizes[i]) +
               (p.isSignal() ? std::string(" (") + cas::toString(p.role) + ")" : "");
    }
    return "{" + out + "}";
}

std::string blocksText(const cas::Model& model, const Lfr& lfr) {
    std::string out = blocksText(model, parameterBlockSizes(model, lfr));
    if (lfr.integratorSize() > 0) out += " + integrator block 1/s of size " + std::to_string(lfr.integratorSize());
    if (lfr.constantSize() > 0) out += " + constant block 1 of size " + std::to_string(lfr.constantSize());
    return out;
}

}  // namespace lfrc::realize
