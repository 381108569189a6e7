// `lfrc compare`: every method on one model, side by side [Hecker, Table 5.8]: order and blocks,
// minimized order and blocks, error, time; the best row marked; the lower bound underneath.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "realize/check/bound.hpp"
#include "realize/driver/pipeline.hpp"

namespace lfrc::realize {

struct ComparisonRow {
    std::string method;
    bool tryHard = false;
    std::optional<RealizeResult> result;  // empty when the method failed
    double unminimizedError = 0;          // of the LFR before minimization
    std::string failure;
};

struct Comparison {
    std::vector<ComparisonRow> rows;
    int best = -1;                    // index of the best row (lowest minimized order, then order)
    std::optional<OrderBound> bound;  // matrix models
    std::string boundNote;
};

struct CompareOptions {
    bool quick = false;           // no try-hard searches
    std::string minimize = "nd";  // the minimized column: nd, 1d, approx:TOL or none
    int samples = 200;
    std::string descriptor = "invertible";
    SearchOptions search;
};

Comparison compareMethods(const cas::Model& model, const CompareOptions& options);

}  // namespace lfrc::realize
