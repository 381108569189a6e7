// Accuracy check of every printed LFR: G and Fu(M, Delta) evaluated at random points of the
// parameter box; the maximum 2-norm of the difference, absolute and relative to max(1, |G|).
// The check cannot pass empty: it needs `samples` points where the model is finite (a point at a
// pole of the model is replaced by another), a finite M, and an error within the tolerance.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "lfrc/cas/model.hpp"
#include "lfrc/cas/tolerances.hpp"
#include "lfrc/realize/check/reference.hpp"
#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/realize/lfr/normalize.hpp"

namespace lfrc::realize {

constexpr int kMostSamples = 1000000;
struct VerifyOptions {
    int samples = cas::kVerifySamples;  // 1 to kMostSamples
    std::uint64_t seed = 1;
    double tolerance = cas::kVerifyTolerance;  // relative, in (0, 1)
};
// InputError naming the option when a value would make the check vacuous.
void checkVerifyOptions(const VerifyOptions& options);

// Points of the check also evaluated as a user's dense solve would: every point up to order
// kDenseSolveEveryPoint, kDenseSolveSamples of them up to kDenseSolveOrder (the two dense LUs of
// order 1000 take about 0.1 s; LFRs that large are not final ones), none beyond. (Every point up to
// 128 was a tenth of compare's time on belcastro_generic: three LUs per point where the check needs one.)
constexpr Index kDenseSolveEveryPoint = 32;
constexpr int kDenseSolveSamples = 10;
constexpr Index kDenseSolveOrder = 1000;
// Beyond this condition number of I - A Delta (rows and columns equilibrated) an LFR is flagged
// ill-conditioned: rounding can cost all digits at points the check did not try.
constexpr double kIllConditioned = 1e15;

struct Verification {
    double maxAbsoluteError = 0;
    double maxRelativeError = 0;
    int samples = 0;   // points checked (the model finite there)
    int replaced = 0;  // points at a pole of the model, replaced by others
    double tolerance = cas::kVerifyTolerance;
    // What a user's solver gets, at denseSamples of the points: the largest relative error of a
    // plain dense solve (evaluateByDenseSolve), which counts in the verdict (an LFR that only lfrc's
    // equilibrated solve evaluates well is not verified), and the worst condition number of
    // I - A Delta there (reported; beyond kIllConditioned, flagged). 0 samples: not measured.
    int denseSamples = 0;
    double denseSolveError = 0;
    double worstCondition = 0;
    bool illConditioned() const { return worstCondition > kIllConditioned; }
    bool passed = false;
    std::string failure;  // why it did not pass
    // With worstError: local maximizations started from the worst sample points, and how many
    // evaluations they took; the maxima above are then the estimate of the worst error in the box.
    int localStarts = 0;
    int localEvaluations = 0;
};

// One point of the check: the LFR's coordinates (t for a normalized LFR, else delta), the model's
// parameter values delta, the Laplace variable as 1/s (0 for static models) and the model's value.
struct SamplePoint {
    std::vector<double> lfrValues;
    std::vector<long double> values;
    std::complex<double> inverseS;
    Eigen::MatrixXcd model;
};
struct SampleSet {
    std::vector<SamplePoint> points;  // where the model is finite
    int replaced = 0;                 // points at a pole of the model, replaced by others
};

// delta uniform in the box [min, max]^k; the LFR's coordinates are delta itself, or t = map^-1(delta)
// for a normalized LFR (the box is sampled, not the image of the map). With an integrator block s alternates between
// the real axis and the imaginary axis: s in [0.5, 5], s = j omega with omega in [0.5, 5]. Fewer than `count` points
// when the model is not finite at 20 random points per point asked for.
SampleSet samplePoints(const cas::Model& model, const Reference& reference, bool normalized, bool dynamic, int count,
                       std::uint64_t seed);

// The LFR at one sample point (complex only through s); `dynamic`: the LFR has an integrator block.
Eigen::MatrixXcd evaluateAtSample(const Lfr& lfr, const SamplePoint& point);
Eigen::MatrixXcd evaluateAtSample(const Evaluator& lfr, bool dynamic, const SamplePoint& point);
// The LFR at physical parameter values (normalized by `maps`, one per parameter: at t = map^-1(delta);
// none: the LFR holds the parameters themselves) and, with an integrator block, at the frequency s
// (InputError when a descriptor LFR has none or s = 0, or a static one has one); lfrc::Error when
// I - A Delta is singular there.
Eigen::MatrixXcd evaluateAtValues(const Lfr& lfr, const std::vector<NormalizationMap>& maps,
                                  const std::vector<double>& values,
                                  std::optional<std::complex<double>> s = std::nullopt);

// Whether the check also evaluates the LFR as a user's dense solve does (at the points and orders
// of kDenseSolveEveryPoint and kDenseSolveOrder): the LFR handed on is, always; one that a
// minimization will replace need not be (its check is completed if it is kept after all).
enum class DenseCheck { Checked, Skipped };
// The LFR against the model at samplePoints(options.samples, options.seed).
Verification verify(const Lfr& lfr, const cas::Model& model, const Reference& reference, bool normalized,
                    const VerifyOptions& options, DenseCheck dense = DenseCheck::Checked);

// Sets passed and failure from the errors found (fewer samples than asked, above the tolerance).
void judge(Verification& result, const VerifyOptions& options);

// An estimate of the worst error over the box, for approximations (which have no error bound): the
// check of `verify`, then a local maximization of the relative error (a pattern search in the
// normalized coordinates t in [-1, 1]^k, s kept fixed) from each of the `starts` worst sample
// points. The result is a lower estimate of the true maximum that sampling alone underrates.
constexpr int kLocalMaximizationStarts = 8;
Verification worstError(const Lfr& lfr, const cas::Model& model, const Reference& reference, bool normalized,
                        const VerifyOptions& options, int starts = kLocalMaximizationStarts);

}  // namespace lfrc::realize
