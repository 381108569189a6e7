#include "lfrc/realize/check/verify.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/realize/lfr/normalize.hpp"

namespace lfrc::realize {

using cas::scientific;

void checkVerifyOptions(const VerifyOptions& options) {
    if (options.samples < 1 || options.samples > kMostSamples)
        throw OptionError("{samples} must be 1 to " + std::to_string(kMostSamples) + ", not " +
                          std::to_string(options.samples));
    if (!(options.tolerance > 0 && options.tolerance < 1))
        throw OptionError("{tolerance} must be a number in (0, 1), not " + scientific(options.tolerance));
}

namespace {

// Points tried per point asked for before the check gives up on finding finite model values.
constexpr int kAttemptsPerSample = 20;

}  // namespace

namespace {
// The point of the physical box at box coordinates t in [-1, 1]^k (affine: lo at -1, hi at 1), the
// model's values there and the LFR's coordinates (t = map^-1(delta) if normalized). The box is
// sampled itself, never the image of the map, so a map that does not cover it cannot verify.
void placePoint(const cas::Model& model, const std::vector<NormalizationMap>& maps, const std::vector<double>& t,
                SamplePoint& point) {
    const auto& parameters = model.parameters();
    point.values.clear();
    point.lfrValues.clear();
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const double lo = parameters[i].min.to_double(), hi = parameters[i].max.to_double();
        const double s = (t[i] + 1) / 2;  // lo (1 - s) + hi s: no overflow for ranges near the double limit
        const double value = lo * (1 - s) + hi * s;
        point.values.push_back(value);
        point.lfrValues.push_back(maps.empty() ? value : maps[i].inverse(value));
    }
}
}  // namespace

SampleSet samplePoints(const cas::Model& model, const Reference& reference, bool normalized, bool dynamic, int count,
                       std::uint64_t seed) {
    const auto& parameters = model.parameters();
    const auto maps = coordinateMaps(model, normalized);
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0), laplace(0.5, 5.0);
    SampleSet set;
    const long attempts = static_cast<long>(kAttemptsPerSample) * count;
    for (long attempt = 0; attempt < attempts && static_cast<int>(set.points.size()) < count; ++attempt) {
        SamplePoint point;
        std::vector<double> t(parameters.size());
        for (auto& x : t) x = uniform(gen);
        placePoint(model, maps, t, point);
        if (dynamic) {
            const double magnitude = laplace(gen);
            const bool imaginary = attempt % 2 == 1;
            point.inverseS = 1.0 / (imaginary ? std::complex<double>(0, magnitude) : std::complex<double>(magnitude));
        }
        point.model = reference(point.values, point.inverseS);
        if (!point.model.allFinite()) {
            ++set.replaced;
            continue;
        }
        set.points.push_back(std::move(point));
    }
    return set;
}

Eigen::MatrixXcd evaluateAtSample(const Evaluator& lfr, bool dynamic, const SamplePoint& point) {
    auto parameter = [&](int p) { return point.lfrValues.at(p); };
    if (dynamic) return lfr.at(parameter, point.inverseS, Conditioning::Unchecked);
    return lfr.at(parameter, Conditioning::Unchecked).cast<std::complex<double>>();
}

Eigen::MatrixXcd evaluateAtSample(const Lfr& lfr, const SamplePoint& point) {
    return evaluateAtSample(Evaluator(lfr), lfr.integratorSize() > 0, point);
}

Eigen::MatrixXcd evaluateAtValues(const Lfr& lfr, const std::vector<NormalizationMap>& maps,
                                  const std::vector<double>& values, std::optional<std::complex<double>> s) {
    auto coordinate = [&](int p) { return maps.empty() ? values.at(p) : maps.at(p).inverse(values.at(p)); };
    const std::complex<double> inverseS = integratorValue(lfr, s);
    if (!s) return evaluate(lfr, coordinate).cast<std::complex<double>>();
    return evaluate(lfr, coordinate, inverseS);
}

namespace {
double norm2(const Eigen::MatrixXcd& m) {
    return m.size() == 0 ? 0.0 : Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues()(0);
}
// The 2-norm of model - value relative to max(1, |model|); infinite where the value is not finite.
std::pair<double, double> errors(const Eigen::MatrixXcd& model, const Eigen::MatrixXcd& value) {
    const double absolute = value.allFinite() ? norm2(model - value) : INFINITY;
    const double checked = std::isfinite(absolute) ? absolute : INFINITY;
    return {checked, checked / std::max(1.0, norm2(model))};
}
double relativeError(const Eigen::MatrixXcd& model, const Eigen::MatrixXcd& value) {
    return errors(model, value).second;
}
// The error of the LFR at a point, absolute and relative (infinite where it cannot be evaluated).
std::pair<double, double> errorAt(const Evaluator& evaluator, bool dynamic, const SamplePoint& point) {
    try {
        return errors(point.model, evaluateAtSample(evaluator, dynamic, point));
    } catch (const NumericalError&) {
        return {INFINITY, INFINITY};
    }
}

// The box coordinates of a sample point (the t that placePoint maps to it).
std::vector<double> boxCoordinatesOf(const cas::Model& model, const SamplePoint& point) {
    std::vector<double> t;
    for (std::size_t i = 0; i < model.parameters().size(); ++i) {
        const double lo = model.parameters()[i].min.to_double(), hi = model.parameters()[i].max.to_double();
        t.push_back(2 * (static_cast<double>(point.values[i]) - lo) / (hi - lo) - 1);
    }
    return t;
}
}  // namespace

namespace {
// The check at the sample points: the set, the relative error at each of its points, and the result
// (maxima, counts) before it is judged; only a failure when M is not finite.
struct SampleCheck {
    Verification result;
    SampleSet set;
    std::vector<double> relativeErrors;
};
SampleCheck checkAtSamples(const Lfr& lfr, const cas::Model& model, const Reference& reference, bool normalized,
                           const VerifyOptions& options, DenseCheck dense = DenseCheck::Checked) {
    checkVerifyOptions(options);
    SampleCheck check;
    Verification& result = check.result;
    result.tolerance = options.tolerance;
    if (!lfr.M().allFinite()) {
        result.maxAbsoluteError = result.maxRelativeError = INFINITY;
        result.failure = "M has entries that are not finite (the model's numbers exceed double precision)";
        return check;
    }
    check.set = samplePoints(model, reference, normalized, lfr.integratorSize() > 0, options.samples, options.seed);
    result.replaced = check.set.replaced;
    const int denseSamples = dense == DenseCheck::Skipped       ? 0
                             : lfr.n() <= kDenseSolveEveryPoint ? options.samples
                             : lfr.n() <= kDenseSolveOrder      ? kDenseSolveSamples
                                                                : 0;
    const Evaluator evaluator(lfr);
    const bool dynamic = lfr.integratorSize() > 0;
    for (const auto& point : check.set.points) {
        ++result.samples;
        const auto [absolute, relative] = errorAt(evaluator, dynamic, point);
        check.relativeErrors.push_back(relative);
        result.maxAbsoluteError = std::max(result.maxAbsoluteError, absolute);
        result.maxRelativeError = std::max(result.maxRelativeError, relative);
        if (result.denseSamples < denseSamples) {
            const DenseSolve solved = evaluateByDenseSolve(
                lfr, [&](int p) { return point.lfrValues.at(p); }, point.inverseS);
            ++result.denseSamples;
            result.worstCondition = std::max(result.worstCondition, solved.condition);
            result.denseSolveError = std::max(result.denseSolveError, relativeError(point.model, solved.value));
        }
    }
    return check;
}
}  // namespace

Verification verify(const Lfr& lfr, const cas::Model& model, const Reference& reference, bool normalized,
                    const VerifyOptions& options, DenseCheck dense) {
    Verification result = checkAtSamples(lfr, model, reference, normalized, options, dense).result;
    if (result.failure.empty()) judge(result, options);
    return result;
}

void judge(Verification& result, const VerifyOptions& options) {
    if (result.samples < options.samples)
        result.failure = "only " + std::to_string(result.samples) + " of " + std::to_string(options.samples) +
                         " sample points have a finite model value (" + std::to_string(result.replaced) +
                         " points where the model is not finite, at a pole or by overflow, were replaced)";
    else if (!(result.maxRelativeError <= options.tolerance))
        result.failure = "relative error " + scientific(result.maxRelativeError) + " above the tolerance " +
                         scientific(options.tolerance);
    else if (!(result.denseSolveError <= options.tolerance))
        result.failure =
            "ill-conditioned in the box: I - A Delta has condition up to " + scientific(result.worstCondition, 1) +
            ", and a dense solve (LAPACK's LU with partial pivoting, " +
            "as NumPy's solve and Octave's backslash) gives relative error " + scientific(result.denseSolveError, 1) +
            " (lfrc's equilibrated solve: " + scientific(result.maxRelativeError, 1) +
            "); normalize (--normalize), reduce (--minimize nd) or try another method";
    result.passed = result.failure.empty();
}

Verification worstError(const Lfr& lfr, const cas::Model& model, const Reference& reference, bool normalized,
                        const VerifyOptions& options, int starts) {
    SampleCheck check = checkAtSamples(lfr, model, reference, normalized, options);
    Verification& result = check.result;
    if (!result.failure.empty()) return result;  // M not finite
    const SampleSet& set = check.set;
    // The worst sample points first.
    std::vector<std::pair<double, std::size_t>> ranked;
    for (std::size_t k = 0; k < set.points.size(); ++k) ranked.push_back({check.relativeErrors[k], k});
    std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    const auto maps = coordinateMaps(model, normalized);
    const Evaluator evaluator(lfr);
    const bool dynamic = lfr.integratorSize() > 0;
    for (int start = 0; start < std::min<int>(starts, static_cast<int>(ranked.size())); ++start) {
        SamplePoint point = set.points[ranked[start].second];
        std::vector<double> t = boxCoordinatesOf(model, point);
        double best = ranked[start].first;
        // Pattern search: a step along each coordinate both ways, halved when nothing improves.
        for (double step = 0.25; step >= 1.0 / 1024; step /= 2) {
            for (bool improved = true; improved;) {
                improved = false;
                for (std::size_t i = 0; i < t.size(); ++i)
                    for (double direction : {1.0, -1.0}) {
                        std::vector<double> trial = t;
                        trial[i] = std::clamp(trial[i] + direction * step, -1.0, 1.0);
                        if (trial[i] == t[i]) continue;
                        SamplePoint candidate = point;
                        placePoint(model, maps, trial, candidate);
                        candidate.model = reference(candidate.values, candidate.inverseS);
                        ++result.localEvaluations;
                        if (!candidate.model.allFinite()) continue;
                        const auto [absolute, relative] = errorAt(evaluator, dynamic, candidate);
                        result.maxAbsoluteError = std::max(result.maxAbsoluteError, absolute);
                        if (relative > best) {
                            best = relative;
                            t = std::move(trial);
                            point = std::move(candidate);
                            improved = true;
                        }
                    }
            }
        }
        result.maxRelativeError = std::max(result.maxRelativeError, best);
        ++result.localStarts;
    }
    judge(result, options);
    return result;
}

}  // namespace lfrc::realize
