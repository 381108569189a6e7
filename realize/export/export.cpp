#include "lfrc/realize/export/export.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/check/reference.hpp"
#include "lfrc/realize/export/blocks.hpp"

namespace lfrc::realize {

ExportedLfr exportedLfr(const cas::Model& model, const Lfr& lfr, bool normalized, const std::string& method,
                        double maxRelativeError, const VerifyOptions& verify, int samples) {
    ExportedLfr out;
    out.model = model.name();
    out.method = method;
    out.normalized = normalized;
    out.lfr = lfr;
    out.maxRelativeError = maxRelativeError;
    for (const auto& b : lfr.blocks()) out.blockNames.push_back(blockName(model, b));
    // An LFR in the parameters themselves has the identity map t = p (gamma 0, alpha 1, beta 0).
    const auto maps =
        normalized ? normalizationMaps(model) : std::vector<NormalizationMap>(model.parameters().size(), {0, 1, 0});
    for (std::size_t i = 0; i < model.parameters().size(); ++i) {
        const auto& p = model.parameters()[i];
        out.parameters.push_back({p.name, p.min.to_double(), p.max.to_double(), p.nominal.to_double(), maps[i]});
    }
    out.samples =
        samplePoints(model, modelReference(model), normalized, lfr.integratorSize() > 0, samples, verify.seed).points;
    return out;
}

ExportFormat exportFormat(const std::string& path, const std::string& format) {
    auto endsWith = [&](const std::string& suffix) {
        return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    const std::string f = !format.empty()     ? format
                          : endsWith(".json") ? "json"
                          : endsWith(".m")    ? "m"
                          : endsWith(".mat")  ? "mat"
                                              : "";
    if (f == "json") return ExportFormat::Json;
    if (f == "m") {
        matlabFunctionName(path);  // refused now, before the work, when the file cannot be a function
        return ExportFormat::Matlab;
    }
    if (f == "mat") return ExportFormat::Mat5;
    if (f == "mat73") return ExportFormat::Mat73;
    if (format.empty())
        throw InputError("output file '" + path + "': no format from its extension (.json, .m, .mat); give --format");
    throw OptionError("{format} '" + format + "': not json, m, mat or mat73");
}

}  // namespace lfrc::realize
