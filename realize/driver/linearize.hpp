// `lfrc linearize`: an LFR of the Jacobian of a nonlinear model at a general equilibrium
// [Marcos et al., §2.2 and §3], by one of two routes that must agree:
//   symbolic  GiNaC's exact Jacobian, realized as any matrix model;
//   lft       the nonlinear LFT of Eq. (11) first, then the symbolic derivative of its Delta part
//             only, then M_bar of Lemma 1 (the paper's route).
// Both are verified against the exact Jacobian at random points of the box.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lfrc/cas/nonlinear.hpp"
#include "lfrc/realize/driver/pipeline.hpp"

namespace lfrc::realize {

enum class LinearizationRoute { Symbolic, Lft };
// "symbolic" or "lft" (InputError otherwise).
LinearizationRoute parseRoute(const std::string& name);
const char* routeName(LinearizationRoute route);

struct LinearizeResult {
    cas::Linearization linearization;  // the Jacobian model every LFR here is checked against
    LinearizationRoute route;
    RealizeResult result;  // the Jacobian's LFR (normalized, minimized and verified as asked)
    // The lft route's steps: the nonlinear LFT (Fig. 5) and the LFR of L = dw/dv (Fig. 6).
    std::optional<RealizeResult> nonlinearLft, deltaPart;
    std::optional<Lfr> assembled;  // the lft route's M_bar of Eq. (3), before normalization and minimization
};

// `fixed`: states or inputs given a value (--at); the rest stay symbolic equilibrium values.
LinearizeResult linearizeModel(const cas::Model& model, LinearizationRoute route,
                               const std::vector<std::pair<std::string, GiNaC::numeric>>& fixed,
                               const RealizeOptions& options);

}  // namespace lfrc::realize
