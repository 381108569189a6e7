// The three-step procedure for one model: rewrite (reduce/), realize, normalize last, verify.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cas/model.hpp"
#include "realize/lfr.hpp"
#include "realize/realize.hpp"
#include "realize/tryhard.hpp"
#include "realize/verify.hpp"
#include "reduce/form.hpp"
#include "reduce/matrix.hpp"

namespace lfrc {

struct RealizeOptions {
    std::string method = "none";
    bool normalize = false;       // Lemma 2.8 as the last step
    bool normalizeFirst = false;  // substitute normalized parameters symbolically, then realize
    int samples = 200;
    std::uint64_t seed = 1;
    long maxOrder = kDefaultMaxOrder;
    std::vector<std::string> ordering;  // --order: parameter ordering of the scalar passes
    std::string reduce = "none";        // --reduce none|1d|nd|approx:TOL, after --normalize when given
    double rankTolerance = 1e-10;       // rank decisions of the exact reductions
    std::string descriptor = "invertible";  // --descriptor general|invertible (section 2.4)
    std::vector<std::string> coefficients;  // --coefficients: Morton's c_i(delta), as expressions
    double svdTolerance = reduce::kDefaultMortonTolerance;  // --svd-tol: rank of Morton's G_i
    std::string split;                  // --split: vs_etd's split, e.g. "m,V/Xcg,Zcg"
    bool tryHard = false;               // --tryhard: all orderings per entry, or all splits
    TryHardOptions tryHardOptions;
};

struct RealizeResult {
    std::string method;
    reduce::Form form;
    Lfr lfr;
    Lfr unreduced;  // the realization before --reduce (the same as lfr without it)
    bool normalized = false;
    Verification check;
    double seconds = 0;  // rewriting, realization and normalization (not the verification)
    std::optional<TryHardResult> tryHard;  // with --tryhard: the ordering chosen per entry
    std::string split;                     // vs_etd: the split used
    long splitsSearched = 0;
};

// Methods available to --method.
const std::vector<std::string>& methodNames();

RealizeResult realizeModel(const cas::Model& model, const RealizeOptions& options);

// What every LFR of the model is checked against: its matrix, or G(s, delta) of its descriptor system.
Reference modelReference(const cas::Model& model);

}  // namespace lfrc
