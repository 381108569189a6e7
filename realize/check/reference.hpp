// What every LFR of a model is checked against: the model's matrix at a parameter point, or
// G(s, delta) = D + C (sE - A)^-1 B of its descriptor system [Hecker, §2.4].
#pragma once
#include <Eigen/Dense>
#include <complex>
#include <functional>
#include <vector>

#include "lfrc/cas/model.hpp"

namespace lfrc::realize {

// The model at a parameter point (one value per parameter); for descriptor models at the Laplace
// variable s, real or on the imaginary axis, given as inverseS = 1/s (the value of the integrator block).
using Reference =
    std::function<Eigen::MatrixXcd(const std::vector<long double>& values, std::complex<double> inverseS)>;

Reference matrixReference(const cas::Model& model);
Reference descriptorReference(const cas::Model& model);
Reference modelReference(const cas::Model& model);  // whichever the model is

}  // namespace lfrc::realize
