#include "lfrc/realize/check/interconnection_check.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/realize/check/reference.hpp"

namespace lfrc::realize {

namespace {

// A random complex matrix of norm up to `bound` (uniform in norm, the direction of a Gaussian matrix).
Eigen::MatrixXcd randomFullBlock(Index rows, Index cols, double bound, std::mt19937_64& gen) {
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::MatrixXcd Z(rows, cols);
    for (Index i = 0; i < Z.size(); ++i) Z(i) = {normal(gen), normal(gen)};
    const double norm = Eigen::JacobiSVD<Eigen::MatrixXcd>(Z).singularValues()(0);
    return Z * (bound * unit(gen) / norm);
}

double norm2(const Eigen::MatrixXcd& m) {
    return m.size() == 0 ? 0.0 : Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues()(0);
}

}  // namespace

InterconnectionCheck checkInterconnection(const cas::Interconnection& x, const System& system, int samples,
                                          std::uint64_t seed, double tolerance) {
    InterconnectionCheck check;
    check.tolerance = tolerance;
    std::vector<std::string> partInputs, partOutputs;
    std::vector<Reference> references;
    for (const auto& part : x.subsystems) {
        partInputs.insert(partInputs.end(), part.inputs.begin(), part.inputs.end());
        partOutputs.insert(partOutputs.end(), part.outputs.begin(), part.outputs.end());
        references.push_back(part.model ? modelReference(*part.model) : Reference());
    }
    const Wiring wiring = connectionWiring(partInputs, partOutputs, x.inputs, x.outputs);
    const Index m = static_cast<Index>(partInputs.size()), p = static_cast<Index>(partOutputs.size());
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0), laplace(0.5, 5.0);
    for (int sample = 0; sample < samples; ++sample) {
        // The point: every parameter of the system, by name.
        ParameterValues values;
        FullBlockValues full;
        for (const auto& q : system.parameters) {
            if (q.kind == BlockKind::Full) full[q.name] = randomFullBlock(q.rows, q.cols, q.max, gen);
            else if (q.kind == BlockKind::Complex)
                values[q.name] =
                    q.complexNominal() + std::polar(q.radius() * std::sqrt(unit(gen)), 2 * M_PI * unit(gen));
            else values[q.name] = q.min + (q.max - q.min) * unit(gen);
        }
        std::optional<std::complex<double>> s;
        if (system.dynamic()) {
            const bool imaginary = sample % 2 == 1;
            s = imaginary ? std::complex<double>(0, laplace(gen)) : std::complex<double>(laplace(gen));
            check.frequencies += imaginary;
        }
        // The parts' values side by side, connected as connect does: y = P (F y + E r).
        Eigen::MatrixXcd P = Eigen::MatrixXcd::Zero(p, m);
        Index row = 0, col = 0;
        for (std::size_t k = 0; k < x.subsystems.size(); ++k) {
            const auto& part = x.subsystems[k];
            const Index rows = static_cast<Index>(part.outputs.size()), cols = static_cast<Index>(part.inputs.size());
            Eigen::MatrixXcd value;
            if (part.model) {
                std::vector<long double> at;
                for (const auto& q : part.model->parameters()) at.push_back(values.at(q.name).real());
                value = references[k](at, s ? 1.0 / *s : 0.0);
            } else {
                const cas::UncertaintyDeclaration* u = x.uncertainty(part.uncertainty);
                LFRC_ASSERT(u != nullptr, "the reader checked the uncertainty's name");
                value = u->kind == "full" ? full.at(u->name) : Eigen::MatrixXcd::Constant(1, 1, values.at(u->name));
            }
            LFRC_ASSERT(value.rows() == rows && value.cols() == cols, "a part's value has its signals' sizes");
            P.block(row, col, rows, cols) = value;
            row += rows;
            col += cols;
        }
        const Eigen::MatrixXcd F = wiring.F.cast<std::complex<double>>();
        const Eigen::MatrixXcd y = (Eigen::MatrixXcd::Identity(p, p) - P * F).lu().solve(P * wiring.E);
        const Eigen::MatrixXcd expected = wiring.select * y;
        double error = INFINITY;
        try {
            const Eigen::MatrixXcd G = evaluate(system, values, s, full);
            if (G.allFinite() && expected.allFinite()) error = norm2(G - expected) / std::max(1.0, norm2(expected));
        } catch (const Error&) {
        }
        check.maxRelativeError = std::max(check.maxRelativeError, error);
        ++check.samples;
        // A point's full blocks padded to their square blocks, as the exports' Delta holds them.
        for (auto& [name, value] : full) {
            const Index k = system.parameters.at(static_cast<std::size_t>(system.parameterIndex(name))).size;
            Eigen::MatrixXcd padded = Eigen::MatrixXcd::Zero(k, k);
            padded.topLeftCorner(value.rows(), value.cols()) = value;
            value = std::move(padded);
        }
        check.points.push_back({std::move(values), std::move(full), s, expected});
    }
    check.passed = check.samples > 0 && check.maxRelativeError <= tolerance;
    if (!check.passed)
        check.failure = check.samples == 0 ? "no point was checked"
                                           : "the largest relative error " + cas::shortest(check.maxRelativeError) +
                                                 " is above the tolerance " + cas::shortest(tolerance);
    return check;
}

}  // namespace lfrc::realize
