#include "realize/check/verify.hpp"

#include <cmath>
#include <random>

#include "cas/error.hpp"
#include "realize/lfr/normalize.hpp"

namespace lfrc::realize {

namespace {
std::string scientific(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2e", x);
    return buf;
}
}  // namespace

void checkVerifyOptions(const VerifyOptions& options) {
    if (options.samples < 1) throw InputError("--samples must be at least 1, not " + std::to_string(options.samples));
    if (!(options.tolerance > 0 && options.tolerance < 1))
        throw InputError("--tolerance must be a number in (0, 1), not " + scientific(options.tolerance));
}

namespace {

// Points tried per point asked for before the check gives up on finding finite model values.
constexpr int kAttemptsPerSample = 20;

}  // namespace

Verification verify(const Lfr& lfr, const cas::Model& model, const Reference& reference, bool normalized,
                    const VerifyOptions& options) {
    checkVerifyOptions(options);
    Verification result;
    result.tolerance = options.tolerance;
    if (!lfr.M().allFinite()) {
        result.maxAbsoluteError = result.maxRelativeError = INFINITY;
        result.failure = "M has entries that are not finite (the model's numbers exceed double precision)";
        return result;
    }
    const auto& parameters = model.parameters();
    const auto maps = normalizationMaps(model);
    std::mt19937_64 gen(options.seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0), laplace(0.5, 5.0);
    const bool dynamic = lfr.blockSize(kIntegratorBlock) > 0;
    std::vector<long double> delta(parameters.size());
    std::vector<double> lfrValues(parameters.size());
    const long attempts = static_cast<long>(kAttemptsPerSample) * options.samples;
    for (long attempt = 0; attempt < attempts && result.samples < options.samples; ++attempt) {
        for (std::size_t i = 0; i < parameters.size(); ++i) {
            const double t = uniform(gen);
            const double lo = parameters[i].min.to_double(), hi = parameters[i].max.to_double();
            const double s = (t + 1) / 2;  // lo (1 - s) + hi s: no overflow for ranges near the double limit
            delta[i] = normalized ? maps[i](t) : lo * (1 - s) + hi * s;
            lfrValues[i] = normalized ? t : static_cast<double>(delta[i]);
        }
        const double inverseS = dynamic ? 1 / laplace(gen) : 0;
        const MatrixXd G = reference(delta, inverseS);
        if (!G.allFinite()) {
            ++result.replaced;
            continue;
        }
        ++result.samples;
        double absolute = INFINITY;
        try {
            const MatrixXd F = evaluate(
                lfr, [&](int p) { return p == kIntegratorBlock ? inverseS : lfrValues.at(p); },
                Conditioning::Unchecked);
            absolute = Eigen::JacobiSVD<MatrixXd>(G - F).singularValues()(0);
        } catch (const NumericalError&) {
        }
        if (!std::isfinite(absolute)) absolute = INFINITY;
        const double scale = std::max(1.0, Eigen::JacobiSVD<MatrixXd>(G).singularValues()(0));
        result.maxAbsoluteError = std::max(result.maxAbsoluteError, absolute);
        result.maxRelativeError = std::max(result.maxRelativeError, absolute / scale);
    }
    if (result.samples < options.samples)
        result.failure = "only " + std::to_string(result.samples) + " of " + std::to_string(options.samples) +
                         " sample points have a finite model value (" + std::to_string(result.replaced) +
                         " points where the model is not finite, at a pole or by overflow, were replaced)";
    else if (!(result.maxRelativeError <= options.tolerance))
        result.failure = "relative error " + scientific(result.maxRelativeError) + " above the tolerance " +
                         scientific(options.tolerance);
    result.passed = result.failure.empty();
    return result;
}

}  // namespace lfrc::realize
