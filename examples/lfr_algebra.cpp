// LFR objects combined with the algebra of realize/lfr [Hecker, Lemma 2.1, Corollaries 2.2-2.4]:
// G = [d0 + 1/d1, d0 * d1] built from elementary LFRs, then evaluated and checked against direct
// arithmetic.
#include <cmath>
#include <iostream>

#include "lfrc/realize/lfr/lfr.hpp"

int main() {
    namespace lfr = lfrc::realize;
    const lfr::Lfr d0 = lfr::elementary(0), d1 = lfr::elementary(1);
    const lfr::Lfr g = lfr::mergeBlocks(lfr::columns({lfr::add(d0, lfr::inverse(d1)), lfr::multiply(d0, d1)}));

    const double values[] = {0.3, 1.7};
    const Eigen::MatrixXd G = lfr::evaluate(g, [&](int p) { return values[p]; });
    const double expected[] = {values[0] + 1 / values[1], values[0] * values[1]};
    const double error = std::max(std::abs(G(0, 0) - expected[0]), std::abs(G(0, 1) - expected[1]));

    std::cout << "order " << g.order() << " {d0 " << g.parameterSize(0) << ", d1 " << g.parameterSize(1)
              << "}, constant block " << g.constantSize() << ", G = [" << G(0, 0) << ", " << G(0, 1) << "], error "
              << error << "\n";
    return error < 1e-12 ? 0 : 1;
}
