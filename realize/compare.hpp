// `lfrc compare`: every method on one model, side by side (Table 5.8): order and blocks, n-D
// reduced order and blocks, error, time; the best row marked; the lower bound underneath.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "realize/bound.hpp"
#include "realize/pipeline.hpp"

namespace lfrc {

struct ComparisonRow {
    std::string method;
    bool tryHard = false;
    std::optional<RealizeResult> result;  // empty when the method failed
    double unreducedError = 0;            // of the LFR before reduction
    std::string failure;
};

struct Comparison {
    std::vector<ComparisonRow> rows;
    int best = -1;                       // index of the best row (lowest reduced order, then order)
    std::optional<OrderBound> bound;     // matrix models
    std::string boundNote;
};

struct CompareOptions {
    bool quick = false;      // no try-hard searches
    std::string reduce = "nd";  // the reduced column: nd, 1d, approx:TOL or none
    int samples = 200;
    std::string descriptor = "invertible";
    TryHardOptions tryHard;
};

Comparison compareMethods(const cas::Model& model, const CompareOptions& options);

}  // namespace lfrc
