#include "lfrc/realize/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/realize/export/blocks.hpp"
#include "lfrc/realize/export/escape.hpp"
#include "lfrc/realize/lfr/normalize.hpp"
#include "lfrc/reduce/internal/terms.hpp"
#include "lfrc/reduce/lht.hpp"

namespace lfrc::report {

std::string commandLineText(const std::string& optionText) {
    return OptionError::spelled(optionText, [](const std::string& name) { return "--" + name; });
}

std::string jsonText(const nlohmann::ordered_json& json, int indent) {
    return json.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}
using namespace lfrc::realize;
using Json = nlohmann::ordered_json;

namespace {
// One block of Delta: its name, kind and size.
Json blockJson(const std::string& name, const Block& b) {
    return Json{{"name", name}, {"kind", kindInfo(b.kind).word}, {"size", b.size}};
}
// A parameter block's range, and its map where it is normalized: a file read back (eval --lfr, a
// user's own Fu) is checked and evaluated by them.
Json complexJson(std::complex<double> z) { return Json{z.real(), z.imag()}; }

// A complex nominal is [re, im], as the check's values are (and as a model file may give it).
void addRange(Json& block, double min, double max, std::complex<double> nominal,
              const std::optional<NormalizationMap>& map) {
    block["min"] = min;
    block["max"] = max;
    block["nominal"] = nominal.imag() == 0 ? Json(nominal.real()) : complexJson(nominal);
    if (map) {
        block["gamma"] = map->gamma;
        block["alpha"] = map->alpha;
        block["beta"] = map->beta;
    }
}
}  // namespace

Json blocksJson(const cas::Model& model, const Lfr& lfr, bool normalized) {
    const auto maps = coordinateMaps(model, normalized);
    Json blocks = Json::array();
    for (const auto& b : lfr.blocks()) {
        Json block = blockJson(blockName(model, b), b);
        if (b.ofParameter()) block["role"] = cas::toString(model.parameters()[b.param].role);
        if (normalized && b.ofParameter()) {
            const auto& p = model.parameters()[b.param];
            addRange(block, p.min.to_double(), p.max.to_double(), p.nominal.to_double(), maps[b.param]);
        }
        blocks.push_back(block);
    }
    return blocks;
}

namespace {
// mussv's block structure: a row [-r 0] per parameter block.
Json mussvBlocksJson(const Lfr& lfr) {
    const Eigen::MatrixXi blk = mussvBlocks(lfr.blocks());
    Json rows = Json::array();
    for (Index i = 0; i < blk.rows(); ++i) rows.push_back({blk(i, 0), blk(i, 1)});
    return rows;
}

// A try-hard search: candidates, how many were scored, why it stopped.
Json searchJson(const realize::SearchSummary& search) {
    return Json{
        {"candidates", search.candidates},
        {"evaluated", search.evaluated},
        {"skipped", search.skipped},
        {"what", search.what},
        {"beyond_budget", search.beyondBudget},
        {"interrupted", search.stopped.empty() || search.stopped == "budget" ? Json(false) : Json(search.stopped)},
        {"stopped_by", search.skipped           ? std::string("lower bound")
                       : search.stopped.empty() ? std::string("complete")
                                                : search.stopped},
        {"own_result_kept", search.ownResultKept}};
}
}  // namespace

namespace {
// --exact: M's entries as "p/q" beside the doubles of "M", and the proof.
Json exactJson(const ExactLfr& lfr, const Proof& proof, bool timing) {
    Json M = Json::array();
    for (Index i = 0; i < lfr.M().rows(); ++i) {
        Json row = Json::array();
        for (Index j = 0; j < lfr.M().cols(); ++j) row.push_back(cas::text(lfr.M()(i, j)));
        M.push_back(row);
    }
    Json out{{"M", M}, {"largest_bits", proof.largestBits}, {"proved", proof.proved}, {"grid", proof.gridSizes}};
    if (proof.proved) {
        out["points"] = proof.points;
        out["seconds"] = timing ? Json(proof.seconds) : Json(nullptr);
    } else out["failure"] = proof.failure;
    return out;
}

std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", s);
    return text;
}

// timing false (--no-timing): without the proof's seconds, so the line is the same on every run.
std::string exactLine(const Proof& proof, bool timing) {
    std::string grid;
    for (std::size_t i = 0; i < proof.gridSizes.size(); ++i)
        grid += (i ? " x " : "") + std::to_string(proof.gridSizes[i]);
    const std::string bits = "M in rationals (entries up to " + std::to_string(proof.largestBits) + " bits); ";
    if (proof.proved)
        return bits + "proved: Fu(M, Delta) = G exactly at every point of a grid of " + std::to_string(proof.points) +
               " (" + (grid.empty() ? "1" : grid) + ") rational points, which their degrees make a proof" +
               (timing ? " (" + seconds(proof.seconds) + " s)" : "");
    return bits + "not proved (" + proof.failure + ")";
}
}  // namespace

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
             {"blk", mussvBlocksJson(lfr)},
             {"rows", lfr.rows()},
             {"cols", lfr.cols()},
             {"convention", "G = D + C*Delta*(I - A*Delta)^-1*B, M = [A B; C D]"},
             {"M", M},
             {"unreduced_order", result.unminimized.order()},
             {"max_error", result.check.maxAbsoluteError},
             {"max_relative_error", result.check.maxRelativeError},
             {"samples", result.check.samples},
             {"condition", result.check.worstCondition},
             {"dense_solve_error", result.check.denseSolveError},
             {"ill_conditioned", result.check.illConditioned()},
             {"dense_samples", result.check.denseSamples},
             {"tolerance", result.check.tolerance},
             {"verified", result.check.passed}};
    if (!result.check.passed) out["failure"] = result.check.failure;
    if (result.beforeSubstitution) {
        Json steps = Json::array();
        for (const auto& s : result.substitutions)
            steps.push_back(Json{{"name", model.parameters()[s.parameter].name},
                                 {"definition", cas::toText(model.parameters()[s.parameter].definition)},
                                 {"occurrences", s.occurrences},
                                 {"order", s.by.order()},
                                 {"blocks", blocksJson(model, s.by, false)}});
        out["substitution"] = Json{{"order_before", result.beforeSubstitution->order()},
                                   {"blocks_before", blocksJson(model, *result.beforeSubstitution, false)},
                                   {"substituted", steps},
                                   {"order_after", result.unminimized.order()}};
    }
    if (result.exact && result.proof) out["exact"] = exactJson(*result.exact, *result.proof, options.timing);
    if (!result.minimizationNote.empty()) out["minimization"] = result.minimizationNote;
    if (!result.approximationNote.empty()) out["approximation"] = result.approximationNote;
    if (result.check.localStarts)
        out["worst_error_estimate"] =
            Json{{"local_starts", result.check.localStarts}, {"local_evaluations", result.check.localEvaluations}};
    if (!result.methodNote.empty()) out["numerics"] = result.methodNote;
    out["poles"] = result.wellPosedness.empty() ? "not checked (--allow-poles)" : result.wellPosedness;
    out["seconds"] = options.timing ? Json(result.seconds) : Json(nullptr);
    const auto& choices = result.choices;
    if (!choices.split.empty()) {
        out["split"] =
            Json{{"split", choices.split}, {"searched", choices.splitsSearched}, {"skipped", choices.splitsSkipped}};
        if (!choices.stopped.empty()) out["split"]["interrupted"] = choices.stopped;
        if (!choices.splitSearch.empty()) out["split"]["search"] = choices.splitSearch;
    }
    if (!choices.parameterOrder.empty()) {
        Json names = Json::array();
        for (const auto& p : choices.parameterOrder) names.push_back(p.get_name());
        out["parameter_order"] = names;
    }
    if (!choices.start.empty()) out["start"] = Json{{"start", choices.start}, {"searched", choices.startsSearched}};
    if (result.nodeReduction.ran)
        out["reduce_nodes"] = Json{{"nodes", result.nodeReduction.nodes},
                                   {"reduced", result.nodeReduction.reduced},
                                   {"removed", result.nodeReduction.removed}};
    if (choices.exhaustive.ran)
        out["exhaustive"] = Json{{"sub_matrices", choices.exhaustive.nodes},
                                 {"cut_by_bound", choices.exhaustive.cut},
                                 {"complete", choices.exhaustive.complete}};
    if (result.search) {
        Json orderings = Json::array();
        for (const auto& e : choices.orderings) {
            Json names = Json::array();
            for (const auto& s : e.ordering) names.push_back(s.get_name());
            orderings.push_back(Json{{"row", e.row + 1}, {"col", e.col + 1}, {"ordering", names}, {"order", e.order}});
        }
        out["tryhard"] = searchJson(*result.search);
        out["tryhard"]["orderings"] = orderings;
    }
    if (options.showForm && result.form) out["form"] = reduce::describe(*result.form);
    return out;
}

std::string resultText(const cas::Model& model, const RealizeResult& result, const ReportOptions& options) {
    const Lfr& lfr = result.lfr;
    std::ostringstream os;
    os << "model     " << realize::printable(model.name()) << "\n";
    os << "method    " << result.method << (result.normalized ? " (normalized to [-1, 1])" : "") << "\n";
    os << "order     " << lfr.order() << "  " << blocksText(model, lfr) << "\n";
    if (result.unminimized.n() != lfr.n() || result.unminimized.order() != lfr.order())
        os << "minimized from order " << result.unminimized.order() << "  " << blocksText(model, result.unminimized)
           << "\n";
    if (result.beforeSubstitution) {
        // [Marcos et al., Lemma 2]: each occurrence replaced by the definition's LFR, orders add up.
        os << "substituted from order " << result.beforeSubstitution->order() << "  "
           << blocksText(model, parameterBlockSizes(model, *result.beforeSubstitution), true)
           << " [Marcos et al., Lemma 2]:\n";
        for (const auto& s : result.substitutions)
            os << "  " << model.parameters()[s.parameter].name << " = "
               << cas::toText(model.parameters()[s.parameter].definition) << ": order " << s.by.order() << " "
               << blocksText(model, parameterBlockSizes(model, s.by), true) << " x " << s.occurrences
               << (s.occurrences == 1 ? " occurrence\n" : " occurrences\n");
    }
    os << "size      M is " << lfr.M().rows() << " x " << lfr.M().cols() << ", G is " << lfr.rows() << " x "
       << lfr.cols() << "\n";
    os << "error     " << cas::scientific(result.check.maxAbsoluteError) << " absolute, "
       << cas::scientific(result.check.maxRelativeError) << " relative (max over " << result.check.samples
       << " random points"
       << (result.check.replaced ? ", " + std::to_string(result.check.replaced) + " not finite, replaced" : "")
       << (result.check.localStarts
               ? ", then local maximization from the " + std::to_string(result.check.localStarts) + " worst, " +
                     std::to_string(result.check.localEvaluations) + " more points: an estimate of the worst"
               : "")
       << ")\n";
    if (result.check.denseSamples)
        os << "condition " << cas::scientific(result.check.worstCondition, 1)
           << " at worst for I - A Delta; a dense solve (LAPACK, as NumPy and Octave) gives relative error "
           << cas::scientific(result.check.denseSolveError, 1) << " (at " << result.check.denseSamples
           << " of the points)\n";
    if (result.check.illConditioned())
        os << "warning   I - A Delta is ill-conditioned beyond double precision: rounding can cost every digit "
              "at points the check did not try (normalize, reduce or try another method)\n";
    if (result.check.passed)
        os << "verified  relative error within the tolerance " << cas::scientific(result.check.tolerance) << "\n";
    else os << "FAILED    " << result.check.failure << "\n";
    if (result.proof) os << "exact     " << exactLine(*result.proof, options.timing) << "\n";
    if (!result.minimizationNote.empty()) os << "note      " << result.minimizationNote << "\n";
    if (!result.approximationNote.empty()) os << "approx    " << result.approximationNote << "\n";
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
           << (choices.splitSearch.empty() ? "" : ", " + choices.splitSearch)
           << (choices.stopped.empty() ? "" : ", stopped by the " + choices.stopped) << ")\n";
    if (result.search) {
        os << "try-hard  " << result.search->evaluated << " of " << result.search->candidates << " "
           << result.search->what
           << (result.search->stopped.empty() ? ""
               : result.search->ownResultKept
                   ? " (stopped by " + result.search->stopped + " above the method's own result, which is kept)"
                   : " (stopped by " + result.search->stopped + ": the best so far)")
           << (result.search->skipped ? " (the other " + std::to_string(result.search->skipped) +
                                            " not needed: the best reached the lower bound)"
                                      : "")
           << (result.search->beyondBudget ? "; " + std::to_string(result.search->beyondBudget) +
                                                 " beyond the budget not scored (a larger --budget, or compare "
                                                 "--deep, may find lower)"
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
    if (!choices.start.empty())
        os << "start     " << choices.start << " (the lowest order after n-D reduction of " << choices.startsSearched
           << " starting points)\n";
    if (result.nodeReduction.ran)
        os << "nodes     n-D reduction at " << result.nodeReduction.nodes
           << " nodes of the form as it was realized: " << result.nodeReduction.reduced << " reduced, order "
           << result.nodeReduction.removed << " removed\n";
    if (choices.exhaustive.ran)
        os << "search    every step of the ETD at " << choices.exhaustive.nodes << " sub-matrices, "
           << choices.exhaustive.cut << " branches cut by the lower bound"
           << (choices.exhaustive.complete ? " (complete: the least written order of the ETD's steps)"
                                           : " (stopped at the node limit: the greedy step beyond it)")
           << "\n";
    if (options.showForm && result.form) os << "form      " << reduce::describe(*result.form) << "\n";
    return os.str();
}

namespace {
// "x: cA, cB; u: q; equilibrium values cA_eq, cB_eq, q_eq; trimmed: q = ..."
std::string variablesText(const cas::Model& nonlinear, const realize::LinearizeResult& r) {
    const auto& system = *nonlinear.nonlinear();
    auto names = [&](const std::vector<int>& list) {
        std::string out;
        for (int k : list) out += (out.empty() ? "" : ", ") + nonlinear.parameters()[k].name;
        return out.empty() ? std::string("none") : out;
    };
    std::string out = "states " + names(system.states) + "; inputs " + names(system.inputs);
    std::string equilibria;
    for (const auto& p : r.linearization.model.parameters())
        if (p.role == cas::Role::Equilibrium) equilibria += (equilibria.empty() ? "" : ", ") + p.name;
    out += "; equilibrium parameters " + (equilibria.empty() ? std::string("none") : equilibria);
    for (const auto& [k, value] : system.trim)
        out += "; trim " + nonlinear.parameters()[k].name + " = " + cas::toText(value);
    for (const auto& [symbol, value] : r.linearization.fixed)
        out += "; " + GiNaC::ex_to<GiNaC::symbol>(symbol).get_name() + " = " + cas::toText(value);
    return out;
}
}  // namespace

std::string linearizationText(const cas::Model& nonlinear, const realize::LinearizeResult& r, bool showJacobian) {
    std::ostringstream os;
    os << "linearize " << nonlinear.name() << ": " << variablesText(nonlinear, r) << "\n";
    for (const auto& note : r.linearization.notes) os << "warning   " << note << "\n";
    if (r.route == realize::LinearizationRoute::Symbolic) {
        os << "route     symbolic: the exact Jacobian, realized by " << r.result.method << "\n";
    } else {
        os << "route     lft [Marcos et al., Lemma 1]: the nonlinear LFT of Eq. (11), order "
           << r.nonlinearLft->lfr.order() << " " << blocksText(nonlinear, r.nonlinearLft->lfr)
           << "; L = dw/dv of its Delta part, order " << (r.deltaPart ? r.deltaPart->lfr.order() : 0) << " "
           << (r.deltaPart ? blocksText(r.linearization.model, r.deltaPart->lfr) : std::string("{}"))
           << "; M_bar of Eq. (3), order " << r.assembled->order() << "\n";
    }
    if (showJacobian) {
        const auto& J = r.linearization.model.matrix();
        for (unsigned i = 0; i < J.rows(); ++i) {
            os << "jacobian  row " << i + 1 << ":";
            for (unsigned j = 0; j < J.cols(); ++j) os << (j ? ",  " : "  ") << cas::toText(J(i, j));
            os << "\n";
        }
    }
    return os.str();
}

Json linearizationJson(const cas::Model& nonlinear, const realize::LinearizeResult& r, const ReportOptions& options) {
    Json out = resultJson(r.linearization.model, r.result, options);
    out["route"] = realize::routeName(r.route);
    out["linearized"] = variablesText(nonlinear, r);
    if (!r.linearization.notes.empty()) out["linearization_notes"] = r.linearization.notes;
    Json jacobian = Json::array();
    const auto& J = r.linearization.model.matrix();
    for (unsigned i = 0; i < J.rows(); ++i) {
        Json row = Json::array();
        for (unsigned j = 0; j < J.cols(); ++j) row.push_back(cas::toText(J(i, j)));
        jacobian.push_back(row);
    }
    out["jacobian"] = jacobian;
    if (r.nonlinearLft)
        out["nonlinear_lft"] =
            Json{{"order", r.nonlinearLft->lfr.order()}, {"blocks", blocksJson(nonlinear, r.nonlinearLft->lfr, false)}};
    if (r.assembled) out["lemma1_order"] = r.assembled->order();
    if (r.deltaPart)
        out["delta_part"] = Json{{"order", r.deltaPart->lfr.order()},
                                 {"blocks", blocksJson(r.linearization.model, r.deltaPart->lfr, false)}};
    return out;
}

Json blockListJson(const cas::Model& model, const std::vector<long>& sizes) {
    Json out = Json::array();
    // An interrupted bound has sizes for the parameters done so far only.
    for (std::size_t i = 0; i < std::min(sizes.size(), model.parameters().size()); ++i)
        out.push_back(Json{{"name", model.parameters()[i].name}, {"size", sizes[i]}});
    return out;
}

Json boundJson(const cas::Model& model, const OrderBound& bound) {
    Json out{{"model", model.name()},
             {"lower_bound", bound.lowerBound},
             {"blocks", blockListJson(model, bound.blocks)},
             {"simple_bound", bound.simpleBound},
             {"simple_blocks", blockListJson(model, bound.simpleBlocks)}};
    if (!bound.note.empty()) out["interrupted"] = bound.note;
    return out;
}

std::string boundText(const cas::Model& model, const OrderBound& bound) {
    return "model        " + realize::printable(model.name()) + "\nlower bound  " + std::to_string(bound.lowerBound) +
           "  " + blocksText(model, bound.blocks) + "\nsimple bound " + std::to_string(bound.simpleBound) + "  " +
           blocksText(model, bound.simpleBlocks) + "  (largest degree per parameter)\n" +
           (bound.note.empty() ? "" : "note         " + bound.note + "\n");
}

std::string comparisonText(const cas::Model& given, const Comparison& c, bool timing, const std::string& reduction) {
    const cas::Model& model = c.compared(given);
    std::ostringstream os;
    os << "model " << realize::printable(model.name()) << ", normalized, minimized: --minimize " << reduction
       << (c.objective == "order" ? "" : ", best by --objective " + c.objective) << "\n";
    // The block columns as wide as the widest entry, in the one notation of blocksText.
    std::size_t blocksWidth = std::string("minimized blocks").size();
    for (const auto& row : c.rows)
        if (row.result)
            for (const Lfr* l : {&row.result->unminimized, &row.result->lfr})
                blocksWidth = std::max(blocksWidth, blocksText(model, parameterBlockSizes(model, *l)).size());
    const int w = static_cast<int>(blocksWidth);
    int nameWidth = 19;
    for (const auto& row : c.rows) nameWidth = std::max(nameWidth, static_cast<int>(row.label().size()));
    char line[2048];
    std::snprintf(line, sizeof line, "  %-*s %6s %-*s %9s %-*s %10s %9s\n", nameWidth,
                  c.linearization ? "method / route" : "method", "order", w, "blocks", "minimized", w,
                  "minimized blocks", "max error", "seconds");
    os << line;
    for (std::size_t k = 0; k < c.rows.size(); ++k) {
        const auto& row = c.rows[k];
        const std::string name = row.label();
        if (!row.result) {
            os << "  " << name << ": failed: " << commandLineText(row.failure) << "\n";
            continue;
        }
        const auto& r = *row.result;
        const double error = std::max(r.check.maxRelativeError, r.unminimizedCheck.maxRelativeError);
        const std::string blocks = blocksText(model, parameterBlockSizes(model, r.unminimized));
        if (!row.verified()) {  // never minimized, ranked or starred
            std::snprintf(line, sizeof line, "  %-*s %6ld %-*s %9s %-*s %10s   failed: %s\n", nameWidth, name.c_str(),
                          static_cast<long>(r.unminimized.order()), w, blocks.c_str(), "-", w, "",
                          cas::scientific(error).c_str(), r.check.failure.c_str());
            os << line;
            continue;
        }
        std::string seconds = timing ? [&] {
            char b[32];
            std::snprintf(b, sizeof b, "%.3f", r.seconds);
            return std::string(b);
        }() : "-";
        std::snprintf(line, sizeof line, "%s %-*s %6ld %-*s %9ld %-*s %10s %9s\n",
                      static_cast<int>(k) == c.best ? "*" : " ", nameWidth, name.c_str(),
                      static_cast<long>(r.unminimized.order()), w, blocks.c_str(), static_cast<long>(r.lfr.order()), w,
                      blocksText(model, parameterBlockSizes(model, r.lfr)).c_str(), cas::scientific(error).c_str(),
                      seconds.c_str());
        std::string text = line;
        if (!row.failure.empty()) text.insert(text.size() - 1, "   " + row.failure + ": the best so far");
        os << text;
    }
    if (c.bound) {
        os << "lower bound " << c.bound->lowerBound << " " << blocksText(model, c.bound->blocks)
           << " [Hecker, §3.6]; simple bound " << c.bound->simpleBound << " "
           << blocksText(model, c.bound->simpleBlocks) << "\n";
        if (c.best >= 0) {
            const long gap = c.rows[c.best].result->lfr.order() - c.bound->lowerBound;
            os << "gap of the best row to the lower bound: " << gap
               << (gap < 0 ? " (an approximation: the bound is of exact LFRs)" : "") << "\n";
        }
    } else if (!c.boundNote.empty()) {
        os << "lower bound: " << c.boundNote << "\n";
    }
    if (given.nonlinear() && !c.linearization)
        os << "(a nonlinear model: these are LFRs of its matrix of Eq. (11); compare --linearize compares its "
              "Jacobian by both routes)\n";
    std::string cut;
    for (const auto& row : c.rows)
        if (row.result && row.result->search && row.result->search->beyondBudget > 0)
            cut += (cut.empty() ? "" : ", ") + row.label("") + " " + std::to_string(row.result->search->evaluated) +
                   " of " + std::to_string(row.result->search->candidates);
    if (!cut.empty())
        os << "searches cut by the budget (scored of all): " << cut << "; --deep or a larger --budget may find lower\n";
    if (c.interrupted) os << "interrupted (Ctrl-C): the rows not started were not run\n";
    if (c.best < 0) os << "no method gave a verified LFR\n";
    return os.str();
}

Json comparisonJson(const cas::Model& given, const Comparison& c, bool timing) {
    const cas::Model& model = c.compared(given);
    Json rows = Json::array();
    for (std::size_t k = 0; k < c.rows.size(); ++k) {
        const auto& row = c.rows[k];
        Json j{{"method", row.method}, {"tryhard", row.tryHard}, {"best", static_cast<int>(k) == c.best}};
        if (row.route) j["route"] = routeName(*row.route);
        if (!row.result) {
            j["failure"] = commandLineText(row.failure);
        } else {
            const auto& r = *row.result;
            j["verified"] = row.verified();
            j["order"] = r.unminimized.order();
            j["blocks"] = blockListJson(model, parameterBlockSizes(model, r.unminimized));
            if (row.verified()) {
                j["reduced_order"] = r.lfr.order();
                j["reduced_blocks"] = blockListJson(model, parameterBlockSizes(model, r.lfr));
            } else {
                j["failure"] = r.check.failure;
            }
            j["max_error"] = std::max(r.check.maxRelativeError, r.unminimizedCheck.maxRelativeError);
            if (r.search) j["search"] = searchJson(*r.search);
            j["seconds"] = timing ? Json(r.seconds) : Json(nullptr);
        }
        rows.push_back(j);
    }
    Json out{{"model", model.name()}, {"objective", c.objective}, {"rows", rows}};
    if (c.bound) out["lower_bound"] = boundJson(model, *c.bound);
    if (c.bound && c.best >= 0) out["gap"] = c.rows[c.best].result->lfr.order() - c.bound->lowerBound;
    out["interrupted"] = c.interrupted;
    return out;
}

}  // namespace lfrc::report

namespace lfrc::report {

std::string matrixText(const cas::Model& model, const Lfr& lfr) {
    std::vector<std::string> rowLabels, colLabels;
    for (const auto& b : lfr.blocks())
        for (Index k = 0; k < b.size; ++k) {
            rowLabels.push_back(blockName(model, b));
            colLabels.push_back(blockName(model, b));
        }
    for (Index i = 0; i < lfr.rows(); ++i) rowLabels.push_back("y" + std::to_string(i + 1));
    for (Index j = 0; j < lfr.cols(); ++j) colLabels.push_back("u" + std::to_string(j + 1));
    std::size_t labelWidth = 2;
    for (const auto& l : rowLabels) labelWidth = std::max(labelWidth, l.size());
    std::ostringstream os;
    os << "M         rows: the Delta coordinates by block, then the outputs y; columns: Delta, then the inputs u\n";
    char cell[64];
    os << std::string(labelWidth, ' ');
    for (const auto& l : colLabels) {
        std::snprintf(cell, sizeof cell, " %11s", l.c_str());
        os << cell;
    }
    os << "\n";
    for (Index i = 0; i < lfr.M().rows(); ++i) {
        os << rowLabels[i] << std::string(labelWidth - rowLabels[i].size(), ' ');
        for (Index j = 0; j < lfr.M().cols(); ++j) {
            std::snprintf(cell, sizeof cell, " %11.4g", lfr.M()(i, j));
            os << cell;
        }
        os << "\n";
    }
    return os.str();
}

namespace {
// A normalized block's map delta = (gamma + alpha t)/(1 + beta t), checked: a bijection of [-1, 1]
// (|beta| < 1, alpha != gamma beta) onto the block's stated range, t = 0 at its nominal value.
NormalizationMap checkedMap(const Json& block, const std::string& name,
                            const std::function<std::string(const std::string&)>& where) {
    const NormalizationMap map{block.at("gamma").get<double>(), block.at("alpha").get<double>(),
                               block.at("beta").get<double>()};
    const std::string what = "block '" + name + "': ";
    if (!std::isfinite(map.gamma) || !std::isfinite(map.alpha) || !(std::abs(map.beta) < 1) ||
        !(std::abs(map.alpha - map.gamma * map.beta) > 0))
        throw InputError(where(what + "gamma, alpha, beta are not a map of [-1, 1] onto a range"));
    if (!block.contains("min")) return map;  // a file of an earlier lfrc: no range to check against
    const double lo = block.at("min").get<double>(), hi = block.at("max").get<double>(),
                 nominal = block.at("nominal").get<double>();
    if (!(lo < nominal && nominal < hi))
        throw InputError(where(what + "its nominal value is not inside its range [min, max]"));
    const double scale = std::max({std::abs(lo), std::abs(hi), hi - lo});
    for (auto [t, value] : {std::pair{-1.0, lo}, {0.0, nominal}, {1.0, hi}})
        if (!(std::abs(map(t) - value) <= 1e-9 * scale))
            throw InputError(where(what + "its map (gamma, alpha, beta) gives " + cas::scientific(map(t), 6) +
                                   " at t = " + std::to_string(static_cast<int>(t)) + ", not " +
                                   cas::scientific(value, 6) + " (its min, nominal, max): the file was altered"));
    return map;
}
}  // namespace

LoadedLfr readLfrFile(const std::string& path, const cas::Model& model) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError("--lfr: cannot read '" + path + "'");
    std::stringstream text;
    text << file.rdbuf();
    Json j;
    try {
        j = Json::parse(text.str());
    } catch (const Json::parse_error& e) {
        throw InputError("--lfr '" + path + "': not JSON (" + std::string(e.what()) + ")");
    }
    const auto where = [&](const std::string& what) { return "--lfr '" + path + "': " + what; };
    // Sizes are whole numbers, never a 2.5 read as 2.
    const auto count = [&](const Json& value, const std::string& what) {
        if (!value.is_number_integer() || value.get<long>() < 0)
            throw InputError(where(what + " must be a whole number >= 0, not " + value.dump()));
        return value.get<long>();
    };
    try {
        LoadedLfr out;
        out.normalized = j.at("normalized").get<bool>();
        out.method = j.at("method").get<std::string>();
        if (j.at("model").get<std::string>() != model.name())
            throw InputError(where("the LFR is of the model '" + j.at("model").get<std::string>() + "', not '" +
                                   model.name() + "'"));
        std::vector<Block> blocks;
        Index n = 0;
        const std::size_t parameters = model.parameters().size();
        if (out.normalized) out.maps.assign(parameters, NormalizationMap{0, 1, 0});
        out.ranges.assign(parameters, std::nullopt);
        std::vector<bool> mapRead(parameters, false);
        for (const auto& b : j.at("blocks")) {
            const auto name = b.at("name").get<std::string>();
            const long size = count(b.at("size"), "the size of block '" + name + "'");
            const std::optional<BlockKind> fixed = fixedBlockKindOfName(name);
            const int param = fixed ? -1 : model.parameterIndex(name);
            if (!fixed && param == -1) throw InputError(where("block '" + name + "' is not a parameter of the model"));
            blocks.emplace_back(fixed ? BlockLabel{*fixed, -1} : BlockLabel::real(param), size);
            // "kind" must agree with the name (files written before blocks had kinds have none).
            if (b.contains("kind") && b.at("kind") != kindInfo(blocks.back().kind).word)
                throw InputError(where("block '" + name + "' is of kind " + kindInfo(blocks.back().kind).word +
                                       ", not " + b.at("kind").dump()));
            n += size;
            if (!blocks.back().ofParameter()) continue;
            if (b.contains("min") || b.contains("max"))
                out.ranges[param] = std::pair{b.at("min").get<double>(), b.at("max").get<double>()};
            if (!out.normalized) continue;
            const NormalizationMap map = checkedMap(b, name, where);
            if (mapRead[param] && (map.gamma != out.maps[param].gamma || map.alpha != out.maps[param].alpha ||
                                   map.beta != out.maps[param].beta))
                throw InputError(where("the blocks of '" + name + "' have different maps"));
            out.maps[param] = map;
            mapRead[param] = true;
        }
        const Index rows = count(j.at("rows"), "rows"), cols = count(j.at("cols"), "cols");
        const auto& M = j.at("M");
        if (static_cast<Index>(M.size()) != n + rows)
            throw InputError(where("M has " + std::to_string(M.size()) + " rows, the blocks and rows say " +
                                   std::to_string(n + rows)));
        MatrixXd matrix(n + rows, n + cols);
        for (Index i = 0; i < matrix.rows(); ++i) {
            if (static_cast<Index>(M[i].size()) != n + cols)
                throw InputError(where("row " + std::to_string(i + 1) + " of M does not have " +
                                       std::to_string(n + cols) + " numbers"));
            for (Index k = 0; k < matrix.cols(); ++k) matrix(i, k) = M[i][k].get<double>();
        }
        out.lfr = Lfr(std::move(matrix), std::move(blocks), rows, cols);
        return out;
    } catch (const Json::exception& e) {
        throw InputError(where("not an LFR written by lfrc realize --json (" + std::string(e.what()) + ")"));
    }
}

namespace {
std::string complexText(std::complex<double> z) {
    z += std::complex<double>(0.0, 0.0);  // no -0
    char buf[64];
    if (z.imag() == 0) std::snprintf(buf, sizeof buf, "%.10g", z.real());
    else std::snprintf(buf, sizeof buf, "%.10g%+.10gj", z.real(), z.imag());
    return buf;
}
Json complexMatrixJson(const Eigen::MatrixXcd& m, bool imaginary) {
    Json out = Json::array();
    for (Index i = 0; i < m.rows(); ++i) {
        Json row = Json::array();
        for (Index k = 0; k < m.cols(); ++k)
            row.push_back(imaginary ? Json{m(i, k).real(), m(i, k).imag()} : Json(m(i, k).real()));
        out.push_back(row);
    }
    return out;
}
double largestSingularValue(const Eigen::MatrixXcd& m) {
    return m.size() == 0 ? 0 : Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues()(0);
}
}  // namespace

Json evaluationJson(const cas::Model& model, const std::vector<long double>& values, std::complex<double> inverseS,
                    const Eigen::MatrixXcd& modelValue, const Eigen::MatrixXcd& lfrValue, const LoadedLfr& lfr,
                    const std::vector<std::string>& notes) {
    Json at = Json::array();
    for (std::size_t i = 0; i < values.size(); ++i)
        at.push_back(Json{{"name", model.parameters()[i].name}, {"value", static_cast<double>(values[i])}});
    const bool dynamic = inverseS != 0.0;
    const double absolute = largestSingularValue(modelValue - lfrValue);
    Json out{{"model", model.name()}, {"method", lfr.method}, {"normalized", lfr.normalized}, {"at", at}};
    if (dynamic) out["s"] = Json{(1.0 / inverseS).real(), (1.0 / inverseS).imag()};
    out["complex"] = dynamic ? "entries are [real, imaginary]" : "no";
    out["model_value"] = complexMatrixJson(modelValue, dynamic);
    out["lfr_value"] = complexMatrixJson(lfrValue, dynamic);
    out["error"] = absolute;
    out["relative_error"] = absolute / std::max(1.0, largestSingularValue(modelValue));
    out["notes"] = notes;
    return out;
}

std::string evaluationText(const cas::Model& model, const std::vector<long double>& values,
                           std::complex<double> inverseS, const Eigen::MatrixXcd& modelValue,
                           const Eigen::MatrixXcd& lfrValue, const LoadedLfr& lfr,
                           const std::vector<std::string>& notes) {
    std::ostringstream os;
    os << "model     " << realize::printable(model.name()) << "\n";
    os << "LFR       " << lfr.method << (lfr.normalized ? " (normalized)" : "") << ", order " << lfr.lfr.order() << "  "
       << blocksText(model, lfr.lfr) << "\n";
    os << "at        ";
    for (std::size_t i = 0; i < values.size(); ++i)
        os << (i ? ", " : "") << model.parameters()[i].name << " = " << complexText(static_cast<double>(values[i]));
    if (inverseS != 0.0) os << (values.empty() ? "" : ", ") << "s = " << complexText(1.0 / inverseS);
    os << "\n";
    for (const auto& n : notes) os << "note      " << n << "\n";
    char line[160];
    std::snprintf(line, sizeof line, "%-9s %-31s %s\n", "entry", "model", "LFR");
    os << line;
    for (Index i = 0; i < modelValue.rows(); ++i)
        for (Index k = 0; k < modelValue.cols(); ++k) {
            const std::string entry = "(" + std::to_string(i + 1) + "," + std::to_string(k + 1) + ")";
            std::snprintf(line, sizeof line, "%-9s %-31s %s\n", entry.c_str(), complexText(modelValue(i, k)).c_str(),
                          complexText(lfrValue(i, k)).c_str());
            os << line;
        }
    const double absolute = largestSingularValue(modelValue - lfrValue);
    os << "error     " << cas::scientific(absolute) << " absolute, "
       << cas::scientific(absolute / std::max(1.0, largestSingularValue(modelValue))) << " relative (2-norm)\n";
    return os.str();
}

namespace {
Json pointJson(const InterconnectionPoint& point) {
    Json values = Json::object(), full = Json::object();
    for (const auto& [name, value] : point.values) values[name] = complexJson(value);
    for (const auto& [name, value] : point.full) full[name] = complexMatrixJson(value, true);
    return Json{{"values", values},
                {"full", full},
                {"s", point.s ? complexJson(*point.s) : Json(nullptr)},
                {"G", complexMatrixJson(point.expected, true)}};
}
}  // namespace

Json interconnectionJson(const cas::Interconnection& x, const InterconnectionResult& r, const ReportOptions& options) {
    const System& system = r.system;
    Json blocks = Json::array();
    for (const auto& b : system.lfr.blocks()) {
        if (!b.ofParameter()) {
            blocks.push_back(blockJson(kindInfo(b.kind).name, b));
            continue;
        }
        const auto& p = system.parameters.at(b.param);
        Json block = blockJson(p.name, b);
        addRange(block, p.min, p.max, p.complexNominal(), p.normalization);
        blocks.push_back(block);
    }
    Json parts = Json::array();
    for (const auto& [name, part] : r.parts)
        parts.push_back(Json{{"name", name},
                             {"method", part.method},
                             {"order", part.lfr.order()},
                             {"max_relative_error", part.check.maxRelativeError}});
    Json points = Json::array();
    for (const auto& point : r.check.points) points.push_back(pointJson(point));
    return Json{{"interconnection", x.name},
                {"normalized", std::all_of(system.parameters.begin(), system.parameters.end(),
                                           [](const auto& p) { return p.normalization.has_value(); })},
                {"order", system.order()},
                {"connected_order", r.connectedOrder},
                {"blocks", blocks},
                {"blk", mussvBlocksJson(system.lfr)},
                {"inputs", system.inputs},
                {"outputs", system.outputs},
                {"rows", system.lfr.rows()},
                {"cols", system.lfr.cols()},
                {"convention", "G = D + C*Delta*(I - A*Delta)^-1*B, M = [A B; C D]"},
                {"M", complexMatrixJson(system.lfr.M().cast<std::complex<double>>(), false)},
                {"parts", parts},
                {"max_relative_error", r.check.maxRelativeError},
                {"samples", r.check.samples},
                {"frequencies", r.check.frequencies},
                {"tolerance", r.check.tolerance},
                {"verified", r.check.passed},
                {"seconds", options.timing ? Json(r.seconds) : Json(nullptr)},
                {"check", points}};
}

std::string interconnectionText(const cas::Interconnection& x, const InterconnectionResult& r,
                                const ReportOptions& options) {
    const System& system = r.system;
    // " 1 x 2" for a full block that is not square (it sits in a square one).
    const auto fullShape = [&](const Block& b) {
        const auto& p = system.parameters.at(b.param);
        return b.kind == BlockKind::Full && p.rows != p.cols
                   ? " " + std::to_string(p.rows) + " x " + std::to_string(p.cols)
                   : std::string();
    };
    std::ostringstream os;
    os << "interconnection " << x.name << ": " << x.subsystems.size() << " subsystems\n";
    for (const auto& [name, part] : r.parts)
        os << "  " << name << ": order " << part.lfr.order() << " by " << part.method << ", relative error "
           << cas::scientific(part.check.maxRelativeError) << "\n";
    std::string blocks;
    for (const auto& b : system.lfr.blocks())
        if (b.ofParameter())
            blocks += (blocks.empty() ? "" : ", ") + system.parameters.at(b.param).name + " " + std::to_string(b.size) +
                      (b.kind == BlockKind::Real ? "" : std::string(" (") + kindInfo(b.kind).word + fullShape(b) + ")");
    os << "order     " << system.order() << "  {" << blocks << "}";
    if (system.dynamic()) os << " + integrator block 1/s of size " << system.lfr.integratorSize();
    if (system.lfr.constantSize() > 0) os << " + constant block 1 of size " << system.lfr.constantSize();
    os << "\nconnected order " << r.connectedOrder << ", after the n-D reduction " << system.order() << "\n";
    const auto list = [](const std::vector<std::string>& names) {
        std::string out;
        for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
        return out;
    };
    os << "inputs    " << list(system.inputs) << "; outputs " << list(system.outputs) << "\n";
    for (const auto& p : system.parameters) os << "parameter " << p.name << " " << rangeText(p) << "\n";
    os << "check     " << r.check.samples << " points";
    if (r.check.frequencies > 0) os << " (" << r.check.frequencies << " at s = j omega)";
    os << " against the connected models: relative error " << cas::scientific(r.check.maxRelativeError) << "\n";
    if (r.check.passed)
        os << "verified  relative error within the tolerance " << cas::scientific(r.check.tolerance) << "\n";
    else os << "FAILED    " << r.check.failure << "\n";
    if (options.timing) os << "time      " << seconds(r.seconds) << " s\n";
    return os.str();
}

}  // namespace lfrc::report

namespace lfrc::report {

namespace {
std::string termText(const GiNaC::matrix& m, const reduce::TermIndex& t, const reduce::TermMatrix& terms,
                     const std::vector<GiNaC::symbol>& symbols) {
    const unsigned row = t.entry / m.cols() + 1, col = t.entry % m.cols() + 1;
    std::string out = "(" + std::to_string(row) + "," + std::to_string(col) + ")";
    if (terms.entries[t.entry].size() > 1) {  // a summand of the entry, shown as its monomial
        out += "[" + cas::toText(cas::laurentExpression({terms.entries[t.entry][t.term]}, symbols)) + "]";
    }
    return out;
}
Json lineJson(const reduce::LineMetrics& l, const GiNaC::matrix& m, const reduce::TermMatrix& terms,
              const std::vector<GiNaC::symbol>& symbols) {
    Json factorizable = Json::array(), nonFactorizable = Json::array();
    for (const auto& t : l.factorizable) factorizable.push_back(termText(m, t, terms, symbols));
    for (const auto& t : l.nonFactorizable) nonFactorizable.push_back(termText(m, t, terms, symbols));
    return Json{{"variable", reduce::variableName(l.variable, symbols)},
                {"line", l.row ? "row" : "column"},
                {"index", l.index + 1},
                {"sigma", l.sigma},
                {"fac", l.fac},
                {"red", l.red},
                {"fac_pos", l.facPossible},
                {"red_pos", l.redPossible},
                {"factorizable", factorizable},
                {"non_factorizable", nonFactorizable}};
}
}  // namespace

Json metricsJson(const cas::Model& model, const GiNaC::matrix& m) {
    const auto symbols = model.symbols();
    const auto lines = reduce::matrixMetrics(m, symbols);
    const reduce::TermMatrix terms = reduce::termMatrix(m, symbols);
    const auto metric = cas::orderMetric(m, symbols);
    Json variables = Json::array();
    for (unsigned v = 0; v < 2 * symbols.size(); ++v) {
        const long sigma = reduce::presenceDegree(terms, v);
        if (sigma == 0) continue;
        long red[2] = {0, 0}, redPos[2] = {0, 0};
        for (const auto& l : lines)
            if (l.variable == v) red[l.row ? 0 : 1] += l.red, redPos[l.row ? 0 : 1] += l.redPossible;
        variables.push_back(Json{{"variable", reduce::variableName(v, symbols)},
                                 {"sigma", sigma},
                                 {"order_metric", metric[v / 2]},
                                 {"red_rows", red[0]},
                                 {"red_pos_rows", redPos[0]},
                                 {"red_columns", red[1]},
                                 {"red_pos_columns", redPos[1]}});
    }
    Json lineList = Json::array(), list = Json::array(), entries = Json::array();
    for (const auto& l : lines) lineList.push_back(lineJson(l, m, terms, symbols));
    // An entry's metrics: those of the one-entry matrix (its terms as one line).
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned k = 0; k < m.cols(); ++k) {
            reduce::TermMatrix entry(1, 1);
            entry.at(0, 0) = terms.at(i, k);
            for (const auto& l : reduce::lineMetrics(entry)) {
                if (!l.row) continue;
                Json e = lineJson(l, m, entry, symbols);
                e["line"] = "entry";
                e["index"] = "(" + std::to_string(i + 1) + "," + std::to_string(k + 1) + ")";
                e.erase("factorizable");
                e.erase("non_factorizable");
                entries.push_back(e);
            }
        }
    for (const auto& l : reduce::decompositionList(terms)) list.push_back(lineJson(l, m, terms, symbols));
    return Json{{"model", model.name()},  {"sigma", reduce::presenceDegree(terms)},
                {"variables", variables}, {"lines", lineList},
                {"entries", entries},     {"decomposition_list", list}};
}

std::string metricsText(const cas::Model& model, const GiNaC::matrix& m, const std::string& by) {
    const Json j = metricsJson(model, m);
    std::ostringstream os;
    os << "model     " << model.name() << ", total presence degree sigma " << j["sigma"].get<long>()
       << " (the order as written) [Marcos et al., §2.1]\n";
    char line[256];
    std::snprintf(line, sizeof line, "%-10s %6s %8s %9s %13s %12s %16s\n", "variable", "sigma", "metric", "red rows",
                  "red_pos rows", "red columns", "red_pos columns");
    os << line;
    for (const auto& v : j["variables"]) {
        std::snprintf(line, sizeof line, "%-10s %6ld %8ld %9ld %13ld %12ld %16ld\n",
                      v["variable"].get<std::string>().c_str(), v["sigma"].get<long>(), v["order_metric"].get<long>(),
                      v["red_rows"].get<long>(), v["red_pos_rows"].get<long>(), v["red_columns"].get<long>(),
                      v["red_pos_columns"].get<long>());
        os << line;
    }
    os << "(metric: the order metric of [Hecker, §3.2], per parameter)\n";
    auto printLines = [&](const Json& lines) {
        for (const auto& l : lines) {
            std::string fact, non;
            if (l.contains("factorizable")) {
                for (const auto& t : l["factorizable"]) fact += (fact.empty() ? "" : " ") + t.get<std::string>();
                for (const auto& t : l["non_factorizable"]) non += (non.empty() ? "" : " ") + t.get<std::string>();
            }
            const std::string index =
                l["index"].is_string() ? l["index"].get<std::string>() : std::to_string(l["index"].get<long>());
            std::snprintf(line, sizeof line, "  %-8s %-6s %5s  sigma %2ld  fac %2ld  red %2ld  red_pos %2ld",
                          l["variable"].get<std::string>().c_str(), l["line"].get<std::string>().c_str(), index.c_str(),
                          l["sigma"].get<long>(), l["fac"].get<long>(), l["red"].get<long>(), l["red_pos"].get<long>());
            os << line;
            if (l["red_pos"].get<long>() > 0 && l.contains("factorizable"))
                os << "  fac_pos " << l["fac_pos"].get<long>() << "  factorizable " << fact
                   << (non.empty() ? std::string() : "  non-factorizable " + non);
            os << "\n";
        }
    };
    if (by == "row" || by == "column" || by == "entry" || by == "all") {
        Json selected = Json::array();
        for (const auto* group : {&j["lines"], &j["entries"]})
            for (const auto& l : *group)
                if (by == "all" || l["line"].get<std::string>() == by) selected.push_back(l);
        os << "lines (" << by << ")\n";
        printLines(selected);
    }
    os << "decomposition list (red_pos, then sigma; the Information Manager's start)\n";
    printLines(j["decomposition_list"]);
    return os.str();
}

}  // namespace lfrc::report
