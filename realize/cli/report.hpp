// Output of results: a readable summary and the JSON contract of `lfrc realize --json`.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "cas/model.hpp"
#include "realize/check/bound.hpp"
#include "realize/driver/compare.hpp"
#include "realize/driver/pipeline.hpp"

namespace lfrc::cli {

struct ReportOptions {
    bool timing = true;  // false: "seconds" is null, so the output is the same on every run
    bool showForm = false;
};

std::string blockName(const cas::Model& model, int param);
nlohmann::ordered_json blocksJson(const cas::Model& model, const realize::Lfr& lfr, bool normalized);
nlohmann::ordered_json resultJson(const cas::Model& model, const realize::RealizeResult& result,
                                  const ReportOptions& options);
std::string resultText(const cas::Model& model, const realize::RealizeResult& result, const ReportOptions& options);
std::string formatError(double e);

// `lfrc bound`: lower_bound, blocks, simple_bound, simple_blocks (blocks keyed by parameter name).
nlohmann::ordered_json boundJson(const cas::Model& model, const realize::OrderBound& bound);
std::string boundText(const cas::Model& model, const realize::OrderBound& bound);

// `lfrc compare`: one table like [Hecker, Table 5.8] (best row marked with *), or the same as JSON.
std::string comparisonText(const cas::Model& model, const realize::Comparison& comparison, bool timing,
                           const std::string& reduction);
nlohmann::ordered_json comparisonJson(const cas::Model& model, const realize::Comparison& comparison, bool timing);

}  // namespace lfrc::cli
