#include "realize/cli/report.hpp"

#include <cstdio>
#include <sstream>

#include "realize/lfr/normalize.hpp"

namespace lfrc::cli {
using namespace lfrc::realize;
using Json = nlohmann::ordered_json;

std::string blockName(const cas::Model& model, int param) {
    if (param == kConstantBlock) return "1";
    if (param == kIntegratorBlock) return "1/s";
    return model.parameters().at(param).name;
}

std::string formatError(double e) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2e", e);
    return buf;
}

Json blocksJson(const cas::Model& model, const Lfr& lfr, bool normalized) {
    const auto maps = normalizationMaps(model);
    Json blocks = Json::array();
    for (const auto& b : lfr.blocks()) {
        Json block{{"name", blockName(model, b.param)}, {"size", b.size}};
        if (normalized && b.param >= 0) {
            block["gamma"] = maps[b.param].gamma;
            block["alpha"] = maps[b.param].alpha;
            block["beta"] = maps[b.param].beta;
        }
        blocks.push_back(block);
    }
    return blocks;
}

Json resultJson(const cas::Model& model, const RealizeResult& result, const ReportOptions& options) {
    const Lfr& lfr = result.lfr;
    Json M = Json::array();
    for (Index i = 0; i < lfr.M().rows(); ++i) {
        Json row = Json::array();
        for (Index j = 0; j < lfr.M().cols(); ++j) row.push_back(lfr.M()(i, j));
        M.push_back(row);
    }
    Json out{{"model", model.name()},
             {"method", result.method},
             {"normalized", result.normalized},
             {"order", lfr.order()},
             {"blocks", blocksJson(model, lfr, result.normalized)},
             {"rows", lfr.rows()},
             {"cols", lfr.cols()},
             {"convention", "G = D + C*Delta*(I - A*Delta)^-1*B, M = [A B; C D]"},
             {"M", M},
             {"unreduced_order", result.unminimized.order()},
             {"max_error", result.check.maxAbsoluteError},
             {"max_relative_error", result.check.maxRelativeError},
             {"samples", result.check.samples},
             {"tolerance", result.check.tolerance},
             {"verified", result.check.passed}};
    if (!result.check.passed) out["failure"] = result.check.failure;
    if (!result.minimizationNote.empty()) out["minimization"] = result.minimizationNote;
    if (!result.methodNote.empty()) out["numerics"] = result.methodNote;
    out["poles"] = result.wellPosedness.empty() ? "not checked (--allow-poles)" : result.wellPosedness;
    out["seconds"] = options.timing ? Json(result.seconds) : Json(nullptr);
    const auto& choices = result.choices;
    if (!choices.split.empty()) {
        out["split"] =
            Json{{"split", choices.split}, {"searched", choices.splitsSearched}, {"skipped", choices.splitsSkipped}};
        if (!choices.stopped.empty()) out["split"]["interrupted"] = choices.stopped;
    }
    if (!choices.parameterOrder.empty()) {
        Json names = Json::array();
        for (const auto& p : choices.parameterOrder) names.push_back(p.get_name());
        out["parameter_order"] = names;
    }
    if (result.search) {
        Json orderings = Json::array();
        for (const auto& e : choices.orderings) {
            Json names = Json::array();
            for (const auto& s : e.ordering) names.push_back(s.get_name());
            orderings.push_back(Json{{"row", e.row + 1}, {"col", e.col + 1}, {"ordering", names}, {"order", e.order}});
        }
        out["tryhard"] =
            Json{{"candidates", result.search->candidates},
                 {"evaluated", result.search->evaluated},
                 {"skipped", result.search->skipped},
                 {"interrupted", result.search->stopped.empty() ? Json(false) : Json(result.search->stopped)},
                 {"orderings", orderings}};
    }
    if (options.showForm && result.form) out["form"] = reduce::describe(*result.form);
    return out;
}

std::string resultText(const cas::Model& model, const RealizeResult& result, const ReportOptions& options) {
    const Lfr& lfr = result.lfr;
    std::ostringstream os;
    os << "model     " << model.name() << "\n";
    os << "method    " << result.method << (result.normalized ? " (normalized to [-1, 1])" : "") << "\n";
    os << "order     " << lfr.order() << "  {";
    bool first = true;
    for (std::size_t i = 0; i < model.parameters().size(); ++i) {
        os << (first ? "" : ", ") << model.parameters()[i].name << " " << lfr.blockSize(static_cast<int>(i));
        first = false;
    }
    os << "}";
    if (lfr.constantSize() > 0) os << "  + constant block 1 of size " << lfr.constantSize();
    if (lfr.blockSize(kIntegratorBlock) > 0)
        os << "  + integrator block 1/s of size " << lfr.blockSize(kIntegratorBlock);
    os << "\n";
    if (result.unminimized.n() != lfr.n() || result.unminimized.order() != lfr.order()) {
        os << "minimized from order " << result.unminimized.order() << "  {";
        for (std::size_t i = 0; i < model.parameters().size(); ++i)
            os << (i ? ", " : "") << model.parameters()[i].name << " "
               << result.unminimized.blockSize(static_cast<int>(i));
        os << "}\n";
    }
    os << "size      M is " << lfr.M().rows() << " x " << lfr.M().cols() << ", G is " << lfr.rows() << " x "
       << lfr.cols() << "\n";
    os << "error     " << formatError(result.check.maxAbsoluteError) << " absolute, "
       << formatError(result.check.maxRelativeError) << " relative (max over " << result.check.samples
       << " random points"
       << (result.check.replaced ? ", " + std::to_string(result.check.replaced) + " not finite, replaced" : "")
       << ")\n";
    if (result.check.passed)
        os << "verified  relative error within the tolerance " << formatError(result.check.tolerance) << "\n";
    else os << "FAILED    " << result.check.failure << "\n";
    if (!result.minimizationNote.empty()) os << "note      " << result.minimizationNote << "\n";
    if (!result.methodNote.empty()) os << "numerics  " << result.methodNote << "\n";
    os << "poles     " << (result.wellPosedness.empty() ? "not checked (--allow-poles)" : result.wellPosedness) << "\n";
    if (options.timing) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.4f", result.seconds);
        os << "time      " << buf << " s\n";
    }
    const auto& choices = result.choices;
    if (!choices.split.empty())
        os << "split     " << choices.split << " (best of " << choices.splitsSearched << " searched"
           << (choices.splitsSkipped ? ", " + std::to_string(choices.splitsSkipped) +
                                           " skipped: they move only variables that do not occur"
                                     : "")
           << (choices.stopped.empty() ? "" : ", stopped by the " + choices.stopped) << ")\n";
    if (result.search) {
        os << "try-hard  " << result.search->evaluated << " of " << result.search->candidates
           << (!choices.split.empty()           ? " splits"
               : choices.parameterOrder.empty() ? " orderings"
                                                : " parameter orders")
           << (result.search->stopped.empty() ? "" : " (stopped by " + result.search->stopped + ": the best so far)")
           << (result.search->skipped ? " (the other " + std::to_string(result.search->skipped) +
                                            " not needed: the best reached the lower bound)"
                                      : "")
           << "\n";
        if (!choices.parameterOrder.empty()) {
            os << "  parameter order ";
            for (std::size_t k = 0; k < choices.parameterOrder.size(); ++k)
                os << (k ? "," : "") << choices.parameterOrder[k].get_name();
            os << "\n";
        }
        for (const auto& e : choices.orderings) {
            if (e.ordering.size() < 2) continue;
            os << "  entry (" << e.row + 1 << "," << e.col + 1 << "): order " << e.order << ", ordering ";
            for (std::size_t k = 0; k < e.ordering.size(); ++k) os << (k ? "," : "") << e.ordering[k].get_name();
            os << "\n";
        }
    }
    if (options.showForm && result.form) os << "form      " << reduce::describe(*result.form) << "\n";
    return os.str();
}

namespace {
Json perParameter(const cas::Model& model, const std::vector<long>& sizes) {
    Json out = Json::object();
    // An interrupted bound has sizes for the parameters done so far only.
    for (std::size_t i = 0; i < std::min(sizes.size(), model.parameters().size()); ++i)
        out[model.parameters()[i].name] = sizes[i];
    return out;
}
}  // namespace

Json boundJson(const cas::Model& model, const OrderBound& bound) {
    Json out{{"model", model.name()},
             {"lower_bound", bound.lowerBound},
             {"blocks", perParameter(model, bound.blocks)},
             {"simple_bound", bound.simpleBound},
             {"simple_blocks", perParameter(model, bound.simpleBlocks)}};
    if (!bound.note.empty()) out["interrupted"] = bound.note;
    return out;
}

std::string boundText(const cas::Model& model, const OrderBound& bound) {
    return "model        " + model.name() + "\nlower bound  " + std::to_string(bound.lowerBound) + "  " +
           perParameter(model, bound.blocks).dump() + "\nsimple bound " + std::to_string(bound.simpleBound) + "  " +
           perParameter(model, bound.simpleBlocks).dump() + "  (largest degree per parameter)\n" +
           (bound.note.empty() ? "" : "note         " + bound.note + "\n");
}

namespace {
std::string sizesText(const std::vector<long>& sizes) {
    std::string out = "{";
    for (std::size_t i = 0; i < sizes.size(); ++i) out += (i ? "," : "") + std::to_string(sizes[i]);
    return out + "}";
}
std::vector<long> blockSizes(const cas::Model& model, const Lfr& lfr) {
    std::vector<long> sizes;
    for (std::size_t i = 0; i < model.parameters().size(); ++i) sizes.push_back(lfr.blockSize(static_cast<int>(i)));
    return sizes;
}
}  // namespace

std::string comparisonText(const cas::Model& model, const Comparison& c, bool timing, const std::string& reduction) {
    std::ostringstream os;
    std::string names;
    for (const auto& p : model.parameters()) names += (names.empty() ? "" : ",") + p.name;
    os << "model " << model.name() << ", blocks in the order {" << names << "}, normalized, minimized: --minimize "
       << reduction << "\n";
    char line[512];
    std::snprintf(line, sizeof line, "  %-19s %6s %-22s %9s %-21s %10s %9s\n", "method", "order", "blocks", "minimized",
                  "minimized blocks", "max error", "seconds");
    os << line;
    for (std::size_t k = 0; k < c.rows.size(); ++k) {
        const auto& row = c.rows[k];
        std::string name = row.method + (row.tryHard ? " (try-hard)" : "");
        if (!row.result) {
            os << "  " << name << ": failed: " << row.failure << "\n";
            continue;
        }
        const auto& r = *row.result;
        const double error = std::max(r.check.maxRelativeError, r.unminimizedCheck.maxRelativeError);
        if (!row.verified()) {  // never minimized, ranked or starred
            std::snprintf(line, sizeof line, "  %-19s %6ld %-22s %9s %-21s %10s   failed: %s\n", name.c_str(),
                          static_cast<long>(r.unminimized.order()), sizesText(blockSizes(model, r.unminimized)).c_str(),
                          "-", "", formatError(error).c_str(), r.check.failure.c_str());
            os << line;
            continue;
        }
        std::string seconds = timing ? [&] {
            char b[32];
            std::snprintf(b, sizeof b, "%.3f", r.seconds);
            return std::string(b);
        }() : "-";
        std::snprintf(line, sizeof line, "%s %-19s %6ld %-22s %9ld %-21s %10s %9s\n",
                      static_cast<int>(k) == c.best ? "*" : " ", name.c_str(), static_cast<long>(r.unminimized.order()),
                      sizesText(blockSizes(model, r.unminimized)).c_str(), static_cast<long>(r.lfr.order()),
                      sizesText(blockSizes(model, r.lfr)).c_str(), formatError(error).c_str(), seconds.c_str());
        std::string text = line;
        if (!row.failure.empty()) text.insert(text.size() - 1, "   " + row.failure + ": the best so far");
        os << text;
    }
    if (c.bound) {
        os << "lower bound " << c.bound->lowerBound << " " << sizesText(c.bound->blocks)
           << " [Hecker, §3.6]; simple bound " << c.bound->simpleBound << " " << sizesText(c.bound->simpleBlocks)
           << "\n";
        if (c.best >= 0)
            os << "gap of the best row to the lower bound: " << c.rows[c.best].result->lfr.order() - c.bound->lowerBound
               << "\n";
    } else if (!c.boundNote.empty()) {
        os << "lower bound: " << c.boundNote << "\n";
    }
    if (c.interrupted) os << "interrupted (Ctrl-C): the rows after the interrupted one were not run\n";
    if (c.best < 0) os << "no method gave a verified LFR\n";
    return os.str();
}

Json comparisonJson(const cas::Model& model, const Comparison& c, bool timing) {
    Json rows = Json::array();
    for (std::size_t k = 0; k < c.rows.size(); ++k) {
        const auto& row = c.rows[k];
        Json j{{"method", row.method}, {"tryhard", row.tryHard}, {"best", static_cast<int>(k) == c.best}};
        if (!row.result) {
            j["failure"] = row.failure;
        } else {
            const auto& r = *row.result;
            j["verified"] = row.verified();
            j["order"] = r.unminimized.order();
            j["blocks"] = perParameter(model, blockSizes(model, r.unminimized));
            if (row.verified()) {
                j["reduced_order"] = r.lfr.order();
                j["reduced_blocks"] = perParameter(model, blockSizes(model, r.lfr));
            } else {
                j["failure"] = r.check.failure;
            }
            j["max_error"] = std::max(r.check.maxRelativeError, r.unminimizedCheck.maxRelativeError);
            j["seconds"] = timing ? Json(r.seconds) : Json(nullptr);
        }
        rows.push_back(j);
    }
    Json out{{"model", model.name()}, {"rows", rows}};
    if (c.bound) out["lower_bound"] = boundJson(model, *c.bound);
    if (c.bound && c.best >= 0) out["gap"] = c.rows[c.best].result->lfr.order() - c.bound->lowerBound;
    out["interrupted"] = c.interrupted;
    return out;
}

}  // namespace lfrc::cli
