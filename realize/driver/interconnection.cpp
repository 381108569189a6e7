#include "lfrc/realize/driver/interconnection.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/realize/check/reference.hpp"

namespace lfrc::realize {

namespace {

// The subsystem's uncertainty (the reader checked that it is declared).
const cas::UncertaintyDeclaration& declaration(const cas::Interconnection& x, const std::string& name) {
    const cas::UncertaintyDeclaration* u = x.uncertainty(name);
    LFRC_ASSERT(u != nullptr, "the reader checked the uncertainty's name");
    return *u;
}

System uncertaintySystem(const cas::UncertaintyDeclaration& u, const cas::Subsystem& part) {
    if (u.kind == "full") return uncertainFull(u.name, u.rows, u.cols, u.bound, part.inputs, part.outputs);
    if (part.inputs.size() != 1 || part.outputs.size() != 1)
        throw InputError("a complex parameter is a 1 x 1 system: one input and one output");
    return uncertainComplex(u.name, u.nominal, u.radius, part.inputs[0], part.outputs[0]);
}

template <class Step>
auto inSubsystem(const cas::Subsystem& part, Step step) {
    try {
        return step();
    } catch (const InputError& e) {
        throw InputError("subsystem '" + part.name + "': " + e.what());
    } catch (const NumericalError& e) {
        throw NumericalError("subsystem '" + part.name + "': " + e.what());
    }
}

}  // namespace

InterconnectionResult realizeInterconnection(const cas::Interconnection& x, const RealizeOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    InterconnectionResult out;
    std::vector<System> systems;
    for (const auto& part : x.subsystems)
        systems.push_back(inSubsystem(part, [&] {
            if (!part.model) return uncertaintySystem(declaration(x, part.uncertainty), part);
            RealizeResult r = realizeModel(*part.model, options);
            if (!r.check.passed) throw NumericalError("its LFR failed the accuracy check: " + r.check.failure);
            System s = systemOf(*part.model, r.lfr, r.normalized, part.inputs, part.outputs);
            out.parts.emplace_back(part.name, std::move(r));
            return s;
        }));
    const System connected = connect(systems, x.inputs, x.outputs);
    out.connectedOrder = connected.order();
    out.system = minimal(connected);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.check =
        checkInterconnection(x, out.system, options.verify.samples, options.verify.seed, options.verify.tolerance);
    return out;
}

}  // namespace lfrc::realize
