#include "lfrc/realize/check/reference.hpp"

#include <memory>

#include "lfrc/cas/evaluate.hpp"

namespace lfrc::realize {
using Eigen::MatrixXd;

Reference matrixReference(const cas::Model& model) {
    auto compiled = std::make_shared<cas::CompiledMatrix>(model.matrix(), model.symbols());
    return [compiled](const std::vector<long double>& values, std::complex<double>) {
        auto flat = (*compiled)(values);
        MatrixXd G(compiled->rows(), compiled->cols());
        for (unsigned i = 0; i < compiled->rows(); ++i)
            for (unsigned j = 0; j < compiled->cols(); ++j)
                G(i, j) = static_cast<double>(flat[i * compiled->cols() + j]);
        return Eigen::MatrixXcd(G.cast<std::complex<double>>());
    };
}

Reference descriptorReference(const cas::Model& model) {
    const auto& s = *model.system();
    auto symbols = model.symbols();
    auto E = std::make_shared<cas::CompiledMatrix>(s.E, symbols),
         A = std::make_shared<cas::CompiledMatrix>(s.A, symbols),
         B = std::make_shared<cas::CompiledMatrix>(s.B, symbols),
         C = std::make_shared<cas::CompiledMatrix>(s.C, symbols),
         D = std::make_shared<cas::CompiledMatrix>(s.D, symbols);
    auto numeric = [](const cas::CompiledMatrix& c, const std::vector<long double>& values) {
        auto flat = c(values);
        MatrixXd out(c.rows(), c.cols());
        for (unsigned i = 0; i < c.rows(); ++i)
            for (unsigned j = 0; j < c.cols(); ++j) out(i, j) = static_cast<double>(flat[i * c.cols() + j]);
        return out;
    };
    return [=](const std::vector<long double>& values, std::complex<double> inverseS) {
        using Complex = Eigen::MatrixXcd;
        // D + C (sE - A)^-1 B = D + C (E - A/s)^-1 B / s.
        Complex pencil = numeric(*E, values).cast<std::complex<double>>() - inverseS * numeric(*A, values);
        Complex X = pencil.fullPivLu().solve(numeric(*B, values).cast<std::complex<double>>());
        return Complex(numeric(*D, values).cast<std::complex<double>>() + inverseS * numeric(*C, values) * X);
    };
}

Reference modelReference(const cas::Model& model) {
    return model.hasMatrix() ? matrixReference(model) : descriptorReference(model);
}

}  // namespace lfrc::realize
