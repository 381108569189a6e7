// Output of results: a readable summary and the JSON contract of `lfrc realize --json`.
#pragma once
#include <complex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/realize/driver/interconnection.hpp"
#include "lfrc/realize/driver/linearize.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/normalize.hpp"

namespace lfrc::report {

struct ReportOptions {
    bool timing = true;  // false: "seconds" is null, so the output is the same on every run
    bool showForm = false;
};

// A message of the library with its options ({name}, OptionError) written as the command line has them: --name.
std::string commandLineText(const std::string& optionText);

// An interconnection realized: the system's M, blocks (name, kind, size; parameters with range,
// nominal and map), blk, the parts and the check with every point (physical values, full blocks,
// s, the models' connected value; complex numbers as [re, im]): what Octave and SciPy need to
// evaluate Fu(M, Delta) themselves.
nlohmann::ordered_json interconnectionJson(const cas::Interconnection& x, const realize::InterconnectionResult& r,
                                           const ReportOptions& options);
std::string interconnectionText(const cas::Interconnection& x, const realize::InterconnectionResult& r,
                                const ReportOptions& options);
// The text of a JSON document; a string that is not UTF-8 (a model's name given from C++) has its
// invalid bytes replaced by U+FFFD rather than failing the write.
std::string jsonText(const nlohmann::ordered_json& json, int indent = 2);

// Blocks in JSON, one schema everywhere: a list of {"name", "size", ...} (Delta order, or the
// model's parameter order for sizes per parameter).
nlohmann::ordered_json blocksJson(const cas::Model& model, const realize::Lfr& lfr, bool normalized);
nlohmann::ordered_json blockListJson(const cas::Model& model, const std::vector<long>& sizes);
nlohmann::ordered_json resultJson(const cas::Model& model, const realize::RealizeResult& result,
                                  const ReportOptions& options);
std::string resultText(const cas::Model& model, const realize::RealizeResult& result, const ReportOptions& options);

// `linearize`: the route and its steps (the nonlinear LFT, the LFR of L), then the result as above;
// with showJacobian the exact Jacobian row by row.
std::string linearizationText(const cas::Model& nonlinear, const realize::LinearizeResult& r, bool showJacobian);
nlohmann::ordered_json linearizationJson(const cas::Model& nonlinear, const realize::LinearizeResult& r,
                                         const ReportOptions& options);

// `lfrc bound`: lower_bound, blocks, simple_bound, simple_blocks.
nlohmann::ordered_json boundJson(const cas::Model& model, const realize::OrderBound& bound);
std::string boundText(const cas::Model& model, const realize::OrderBound& bound);

// `lfrc compare`: one table like [Hecker, Table 5.8] (best row marked with *), or the same as JSON.
std::string comparisonText(const cas::Model& model, const realize::Comparison& comparison, bool timing,
                           const std::string& reduction);
nlohmann::ordered_json comparisonJson(const cas::Model& model, const realize::Comparison& comparison, bool timing);

// `lfrc metrics` [Marcos et al., §2.1, Metrics]: per variable sigma (and the order metric of
// [Hecker, §3.2]), red and red_pos summed along rows and along columns, the lines (`by`: row,
// column or all) and the decomposition list the Information Manager starts from.
std::string metricsText(const cas::Model& model, const GiNaC::matrix& m, const std::string& by);
nlohmann::ordered_json metricsJson(const cas::Model& model, const GiNaC::matrix& m);

// `realize --print-matrix`: M with each row and column labelled by its block (then y_i, u_j).
std::string matrixText(const cas::Model& model, const realize::Lfr& lfr);

// An LFR read back from realize --json / -o FILE.json, its blocks matched to the model's parameters.
// A normalized file's own maps (and ranges, where it states them) are used, not the model's: the
// LFR stands for the box it was made for.
struct LoadedLfr {
    realize::Lfr lfr;
    bool normalized = false;
    std::string method;
    std::vector<realize::NormalizationMap> maps;                   // one per model parameter if normalized, else none
    std::vector<std::optional<std::pair<double, double>>> ranges;  // per model parameter, as the file states
};
LoadedLfr readLfrFile(const std::string& path, const cas::Model& model);

// `lfrc eval`: the model and the LFR at one point.
nlohmann::ordered_json evaluationJson(const cas::Model& model, const std::vector<long double>& values,
                                      std::complex<double> inverseS, const Eigen::MatrixXcd& modelValue,
                                      const Eigen::MatrixXcd& lfrValue, const LoadedLfr& lfr,
                                      const std::vector<std::string>& notes);
std::string evaluationText(const cas::Model& model, const std::vector<long double>& values,
                           std::complex<double> inverseS, const Eigen::MatrixXcd& modelValue,
                           const Eigen::MatrixXcd& lfrValue, const LoadedLfr& lfr,
                           const std::vector<std::string>& notes);

}  // namespace lfrc::report
