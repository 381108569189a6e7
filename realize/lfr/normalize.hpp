// Normalization of the parameters to [-1, 1] [Hecker, §2.3.4]: delta = (gamma + alpha t)/(1 + beta t)
// of (2.31), applied to the LFR as its last step [Hecker, Lemma 2.8] or to the expressions first.
#pragma once
#include <complex>
#include "lfrc/cas/model.hpp"
#include "lfrc/realize/lfr/lfr.hpp"

namespace lfrc::realize {

struct NormalizationMap {
    double gamma, alpha, beta;
    // delta of t, and t of delta; in real numbers, or in complex ones (a complex parameter's disc):
    // one formula each.
    double operator()(double t) const { return map(t); }
    std::complex<double> operator()(std::complex<double> t) const { return map(t); }
    double inverse(double delta) const { return inverseMap(delta); }
    std::complex<double> inverse(std::complex<double> delta) const { return inverseMap(delta); }

private:
    template <class T>
    T map(T t) const {
        return (gamma + alpha * t) / (1.0 + beta * t);
    }
    template <class T>
    T inverseMap(T delta) const {
        return (delta - gamma) / (alpha - beta * delta);
    }
};

struct ExactNormalizationMap {
    GiNaC::numeric gamma, alpha, beta;
};

// (2.31): gamma = nominal, alpha and beta from min, max, nominal; refuses a nominal at an end of its
// range (cas::checkNominalInside).
ExactNormalizationMap exactNormalizationMap(const cas::Parameter& p);
std::vector<NormalizationMap> normalizationMaps(const cas::Model& model);
// The maps of an LFR's coordinates: the model's if the LFR is normalized, none if it holds the
// parameters themselves.
std::vector<NormalizationMap> coordinateMaps(const cas::Model& model, bool normalized);

// [Hecker, Lemma 2.8] with E = I (special form): the constant block disappears, the parameter blocks become
// the normalized t_i; an integrator block is kept as it is. Throws lfrc::Error on a pole at the
// nominal point (I - A Delta_nom singular).
Lfr normalize(const Lfr& a, const std::vector<NormalizationMap>& maps);
// The same in exact arithmetic (--exact), with the maps of exactNormalizationMap.
ExactLfr normalize(const ExactLfr& a, const std::vector<ExactNormalizationMap>& maps);

// Each parameter p's coordinates shifted to delta = centres[p] + t (the map gamma = centres[p], alpha
// 1, beta 0 in complex numbers): a complex parameter's disc centred at 0 for mu analysis.
ComplexLfr centred(const ComplexLfr& a, const std::vector<std::complex<double>>& centres);

// Normalizing first: every parameter p replaced by (gamma + alpha p)/(1 + beta p), exactly.
GiNaC::matrix normalizeExpressions(const GiNaC::matrix& m, const cas::Model& model);

}  // namespace lfrc::realize
