#include "realize/check/verify.hpp"

#include <cmath>
#include <random>

#include "cas/error.hpp"

namespace lfrc::realize {

Verification verify(const Lfr& lfr, const cas::Model& model, const Reference& reference, bool normalized, int samples,
                    std::uint64_t seed) {
    const auto& parameters = model.parameters();
    const auto maps = normalizationMaps(model);
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0), laplace(0.5, 5.0);
    const bool dynamic = lfr.blockSize(kIntegratorBlock) > 0;
    Verification result;
    std::vector<long double> delta(parameters.size());
    std::vector<double> lfrValues(parameters.size());
    for (int s = 0; s < samples; ++s) {
        for (std::size_t i = 0; i < parameters.size(); ++i) {
            const double t = uniform(gen);
            const double lo = parameters[i].min.to_double(), hi = parameters[i].max.to_double();
            delta[i] = normalized ? maps[i](t) : lo + (hi - lo) * (t + 1) / 2;
            lfrValues[i] = normalized ? t : static_cast<double>(delta[i]);
        }
        const double inverseS = dynamic ? 1 / laplace(gen) : 0;
        MatrixXd G = reference(delta, inverseS);
        if (!G.allFinite()) {
            ++result.skipped;
            continue;
        }
        ++result.samples;
        double absolute;
        try {
            MatrixXd F = evaluate(lfr, [&](int p) { return p == kIntegratorBlock ? inverseS : lfrValues.at(p); });
            absolute = Eigen::JacobiSVD<MatrixXd>(G - F).singularValues()(0);
        } catch (const Error&) {
            absolute = INFINITY;
        }
        if (!std::isfinite(absolute)) absolute = INFINITY;
        const double scale = std::max(1.0, Eigen::JacobiSVD<MatrixXd>(G).singularValues()(0));
        result.maxAbsoluteError = std::max(result.maxAbsoluteError, absolute);
        result.maxRelativeError = std::max(result.maxRelativeError, absolute / scale);
    }
    return result;
}

}  // namespace lfrc::realize
