// lfrc-bench: prints the time to read and realize each example model (not a unit test; the
// targets of the issues are met here). Usage: lfrc-bench [EXAMPLES_DIR] [REPEATS], or
// lfrc-bench --scaling for the synthetic families of tests/benchmark_scaling.cpp.
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interconnection.hpp"
#include "lfrc/cas/model.hpp"
#include "lfrc/cas/workers.hpp"
#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/realize/driver/interconnection.hpp"
#include "lfrc/realize/driver/linearize.hpp"
#include "lfrc/realize/driver/methods.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/normalize.hpp"
#include "lfrc/realize/lfr/system.hpp"
#include "tests/benchmark_scaling.hpp"

using Clock = std::chrono::steady_clock;

namespace {
double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// Realizes the model `repeats` times; the best time and the order.
std::pair<double, long> timedRealization(const lfrc::cas::Model& model, const std::string& method, bool tryHard,
                                         int repeats) {
    double best = 1e9;
    long order = 0;
    for (int r = 0; r < repeats; ++r) {
        lfrc::realize::RealizeOptions options;
        options.method = method;
        options.tryHard = tryHard;
        options.search.progress = false;
        options.verify.samples = 1;
        auto t0 = Clock::now();
        order = lfrc::realize::realizeModel(model, options).lfr.order();
        best = std::min(best, seconds(t0));
    }
    return {best, order};
}
}  // namespace

constexpr const char* kUsage =
    "usage: lfrc-bench [EXAMPLES_DIR [REPEATS]], lfrc-bench --scaling, lfrc-bench --parameters, or lfrc-bench "
    "--write-models DIR (the --parameters models as files)";

int run(int argc, char** argv) {
    lfrc::cas::tuneProgramForWorkers();  // as the program runs
    if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
        std::printf("%s\n", kUsage);
        return 0;
    }
    if (argc > 1 && std::string(argv[1]) == "--scaling") return lfrc::bench::runScaling();
    if (argc > 1 && std::string(argv[1]) == "--parameters") return lfrc::bench::runParameters();
    if (argc > 2 && std::string(argv[1]) == "--write-models") return lfrc::bench::writeParameterModels(argv[2]);
    std::string dir = argc > 1 ? argv[1] : LFRC_EXAMPLES;
    int repeats = 5;
    if (argc > 2) {
        const std::string text = argv[2];
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), repeats);
        if (error != std::errc() || end != text.data() + text.size() || repeats < 1 || repeats > 1000)
            throw std::invalid_argument("REPEATS must be a whole number from 1 to 1000, not '" + text + "'");
    }
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    std::printf("%-32s %-8s %6s %10s %12s %12s %10s\n", "model", "method", "order", "read [s]", "realize [s]",
                "normalize [s]", "rel.error");
    for (const auto& file : files) {
        for (const char* method : {"none", "written"}) {
            double best[3] = {1e9, 1e9, 1e9};
            long order = -1;
            double error = 0;
            try {
                for (int r = 0; r < repeats; ++r) {
                    auto t0 = Clock::now();
                    lfrc::cas::Model model = lfrc::cas::readModelFile(file);
                    best[0] = std::min(best[0], seconds(t0));
                    lfrc::realize::RealizeOptions options;
                    options.method = method;
                    options.verify.samples = r == 0 ? 200 : 1;
                    auto result = lfrc::realize::realizeModel(model, options);
                    best[1] = std::min(best[1], result.seconds);
                    options.normalize = true;
                    auto normalized = lfrc::realize::realizeModel(model, options);
                    best[2] = std::min(best[2], normalized.seconds);
                    order = result.lfr.order();
                    if (r == 0) error = std::max(result.check.maxRelativeError, normalized.check.maxRelativeError);
                }
            } catch (const lfrc::Error& e) {
                std::printf("%-32s %-8s skipped: %s\n", std::filesystem::path(file).stem().c_str(), method, e.what());
                break;
            }
            std::printf("%-32s %-8s %6ld %10.5f %12.5f %12.5f %10.1e\n", std::filesystem::path(file).stem().c_str(),
                        method, order, best[0], best[1], best[2], error);
        }
    }
    // compare as a user runs it (its default budget; issue 24: every example under 2 s, a29 and the roll
    // dynamics under 1 s, the thesis' RCAM S under 20 s): the time, the best row and its order against
    // the lower bound, and each try-hard row's candidates scored of those in its space (counted, not
    // timed: the same on every run); then the default method of realize on every model.
    std::vector<std::string> compared = files;
    compared.push_back(LFRC_MODELS "/hecker_rcam_s.json");
    std::printf("\n%-32s %8s %-26s %6s %6s  %s\n", "compare (default budget)", "seconds", "best row", "order", "bound",
                "try-hard rows: scored/candidates");
    for (const auto& file : compared) {
        const lfrc::cas::Model model = lfrc::cas::readModelFile(file);
        auto options = lfrc::realize::compareDefaults();
        options.search.progress = false;
        const auto t0 = Clock::now();
        const auto table = lfrc::realize::compareMethods(model, options);
        const double time = seconds(t0);
        std::string counts;
        for (const auto& row : table.rows)
            if (row.result && row.result->search)
                counts += " " + row.method + " " + std::to_string(row.result->search->evaluated) + "/" +
                          std::to_string(row.result->search->candidates);
        const auto& best = table.best >= 0 ? table.rows[table.best] : table.rows.front();
        std::printf("%-32s %8.3f %-26s %6ld %6s %s\n", std::filesystem::path(file).stem().c_str(), time,
                    table.best >= 0 ? best.label().c_str() : "(none verified)",
                    table.best >= 0 ? static_cast<long>(best.result->lfr.order()) : -1L,
                    table.bound ? std::to_string(table.bound->lowerBound).c_str() : "-", counts.c_str());
    }
    std::printf("\n%-32s %-8s %6s %10s %10s\n", "default method", "method", "order", "nd order", "seconds");
    for (const auto& file : compared) try {
            const lfrc::cas::Model model = lfrc::cas::readModelFile(file);
            lfrc::realize::RealizeOptions options;
            options.search.progress = false;
            const auto t0 = Clock::now();
            const auto plain = lfrc::realize::realizeModel(model, options);
            const double time = seconds(t0);
            options.minimize = "nd";
            const auto reduced = lfrc::realize::realizeModel(model, options);
            std::printf("%-32s %-8s %6ld %10ld %10.3f%s\n", std::filesystem::path(file).stem().c_str(),
                        lfrc::realize::kDefaultMethod, static_cast<long>(plain.lfr.order()),
                        static_cast<long>(reduced.lfr.order()), time,
                        plain.check.passed && reduced.check.passed ? "" : " FAILED");
        } catch (const lfrc::Error& e) {
            std::printf("%-32s failed: %s\n", std::filesystem::path(file).stem().c_str(), e.what());
        }

    // --exact (issue 25 targets: a29 vs_etd with n-D reduction 11, proved, under 1 s; generic vs_etd
    // 42 proved; RCAM S with the best symbolic method, proved, <= 66, under 60 s; descriptor systems
    // proved in 1/s).
    std::printf("\n%-32s %-15s %6s %6s %9s %7s %10s\n", "exact (--exact)", "method", "order", "bits", "proved",
                "points", "seconds");
    for (const auto& [file, method, tryHard] : std::vector<std::tuple<std::string, const char*, bool>>{
             {dir + "/hecker_rcam_a29.json", "vs_etd", false},
             {dir + "/belcastro_generic.json", "vs_etd", false},
             {dir + "/belcastro_f16.json", "vs_etd", false},
             {dir + "/belcastro_generic.json", "horner", false},
             {dir + "/belcastro_generic.json", "none", false},
             {dir + "/hecker_roll_descriptor.json", "vs_etd", false},
             {LFRC_MODELS "/hecker_rcam_s.json", "vs_etd", false},
             {LFRC_MODELS "/hecker_rcam_s.json", "vs_etd", true}})
        try {
            const lfrc::cas::Model model = lfrc::cas::readModelFile(file);
            lfrc::realize::RealizeOptions options;
            options.method = method;
            options.tryHard = tryHard;
            options.minimize = "nd";
            options.normalize = true;
            options.exact = true;
            options.search.progress = false;
            const auto t0 = Clock::now();
            const auto r = lfrc::realize::realizeModel(model, options);
            std::printf("%-32s %-15s %6ld %6ld %9s %7ld %10.3f\n", std::filesystem::path(file).stem().c_str(),
                        (std::string(method) + (tryHard ? " --tryhard" : "")).c_str(), static_cast<long>(r.lfr.order()),
                        r.proof->largestBits, r.proof->proved ? "yes" : "no", r.proof->points, seconds(t0));
        } catch (const lfrc::Error& e) {
            std::printf("%-32s failed: %s\n", std::filesystem::path(file).stem().c_str(), e.what());
        }

    // Scalar passes on a29 (issue targets: Horner try-hard, 24 orderings, under 1 s).
    const std::string a29 = dir + "/hecker_rcam_a29.json";
    std::printf("\n%-10s %-9s %6s %12s\n", "pass(a29)", "search", "order", "seconds");
    lfrc::cas::Model model = lfrc::cas::readModelFile(a29);
    for (const char* method : {"horner", "parfrac", "confrac"}) {
        for (bool tryHard : {false, true}) {
            auto [best, order] = timedRealization(model, method, tryHard, repeats);
            std::printf("%-10s %-9s %6ld %12.4f\n", method, tryHard ? "try-hard" : "default", order, best);
        }
    }

    // Numerical reduction (issue targets: n-D of the a29 `none` realization under 20 ms; a synthetic
    // order-400 LFR with four parameters under 0.5 s).
    std::printf("\n%-34s %6s %8s %12s\n", "reduction", "from", "to", "seconds");
    {
        lfrc::realize::RealizeOptions options;
        options.method = "none";
        options.verify.samples = 1;
        options.normalize = true;
        lfrc::realize::Lfr none = lfrc::realize::realizeModel(model, options).lfr;
        for (const char* how : {"nd", "1d"}) {
            double best = 1e9;
            long to = 0;
            for (int r = 0; r < repeats; ++r) {
                auto t0 = Clock::now();
                lfrc::realize::Lfr reduced =
                    std::string(how) == "nd" ? lfrc::realize::minimizeNd(none) : lfrc::realize::minimize1d(none);
                best = std::min(best, seconds(t0));
                to = reduced.order();
            }
            std::printf("%-34s %6ld %8ld %12.4f\n", (std::string("a29 none normalized, ") + how).c_str(),
                        (long)none.order(), to, best);
        }
        // Order 400, four parameters, 100 of them redundant: a random core of order 300 in a sum with
        // an uncontrollable random part.
        lfrc::realize::Lfr core = lfrc::realize::randomLfr({{0, 75}, {1, 75}, {2, 75}, {3, 75}}, 4, 4, 11);
        lfrc::realize::Lfr hidden = lfrc::realize::multiply(
            lfrc::realize::multiply(lfrc::realize::constantLfr(lfrc::realize::MatrixXd::Zero(4, 4)),
                                    lfrc::realize::randomLfr({{0, 25}, {1, 25}, {2, 25}, {3, 25}}, 4, 4, 12)),
            lfrc::realize::constantLfr(lfrc::realize::MatrixXd::Identity(4, 4)));
        lfrc::realize::Lfr synthetic = lfrc::realize::mergeBlocks(lfrc::realize::add(core, hidden));
        double best = 1e9;
        long to = 0;
        for (int r = 0; r < repeats; ++r) {
            auto t0 = Clock::now();
            to = lfrc::realize::minimizeNd(synthetic).order();
            best = std::min(best, seconds(t0));
        }
        std::printf("%-34s %6ld %8ld %12.4f\n", "synthetic 4 parameters, nd", (long)synthetic.order(), to, best);
    }

    // Matrix decompositions (targets: compare on a29 under 3 s; vs_etd try-hard on a29 under 1 s).
    std::printf("\n%-34s %6s %12s\n", "decomposition (a29)", "order", "seconds");
    for (const char* method : {"td", "etd", "vs_etd"}) {
        for (bool tryHard : {false, true}) {
            if (tryHard && std::string(method) != "vs_etd") continue;
            auto [best, order] = timedRealization(model, method, tryHard, repeats);
            std::printf("%-34s %6ld %12.4f\n", (std::string(method) + (tryHard ? " try-hard" : "")).c_str(), order,
                        best);
        }
    }
    {
        double best = 1e9;
        for (int r = 0; r < repeats; ++r) {
            auto options = lfrc::realize::compareDefaults();
            options.search.progress = false;
            auto t0 = Clock::now();
            lfrc::realize::compareMethods(model, options);
            best = std::min(best, seconds(t0));
        }
        std::printf("%-34s %6s %12.4f\n", "compare (all methods, try-hard)", "", best);
    }

    // The numerical method against [Belcastro et al., Table 1] (target: generic under 0.1 s) and the
    // Logic-Horner-Tree against [Marcos et al., Tables 1, 2] (target: one lht pass on generic under 0.2 s).
    std::printf("\n%-34s %-9s %6s %-14s %12s  %s\n", "method on model", "reduction", "order", "blocks", "seconds",
                "published");
    struct PublishedRow {
        const char* method;
        const char* model;
        std::vector<std::string> order;
        const char* minimize;
        bool tryHard;
        const char* published;
    };
    const PublishedRow publishedRows[] = {
        {"nasa", "belcastro_generic", {}, "none", false, "94 {9,64,21}"},
        {"nasa", "belcastro_generic", {}, "nasa1d", false, "45 {9,24,12}"},
        {"nasa", "belcastro_generic", {}, "nd", false, "45 {9,24,12} (ONERA n-D)"},
        {"nasa", "belcastro_generic", {}, "nd", true, ""},
        {"nasa", "belcastro_missile", {}, "none", false, "12 {4,8}"},
        {"nasa", "belcastro_missile", {"M", "alpha"}, "none", false, ""},
        {"nasa", "belcastro_missile", {"M", "alpha"}, "nasa1d", false, "10 {4,6}"},
        {"nasa", "belcastro_missile", {"M", "alpha"}, "nd", false, "9 {4,5} (ONERA n-D)"},
        {"nasa", "belcastro_f16", {}, "none", false, "86 {31,55}"},
        {"nasa", "belcastro_f16", {}, "nasa1d", false, "67 {27,40}"},
        {"nasa", "belcastro_f16", {}, "nd", false, "55 {22,33} (ONERA n-D)"},
        {"nasa", "belcastro_f16", {"s2", "s1"}, "nd", false, "54 {22,32} (reversed, ONERA n-D)"},
        {"nasa", "hecker_rcam_a29", {}, "nd", true, ""},
        {"lht", "belcastro_generic", {}, "none", false, "LHT 46 {18,15,13}"},
        {"vs_lht", "belcastro_generic", {}, "none", false, "LHT 46 {18,15,13}"},
        {"vs_lht", "belcastro_generic", {}, "nd", false, "LHT 45 {18,15,12}"},
        {"vs_lht", "belcastro_missile", {}, "none", false, "LHT 9 {4,5}"},
        {"lht", "belcastro_missile", {}, "nd", false, "LHT 8 {4,4}"},
        {"vs_lht", "belcastro_f16", {}, "none", false, "LHT 57 {24,33}"},
        {"vs_lht", "belcastro_f16", {}, "nd", false, "LHT 56 {23,33}"},
        {"lht", "marcos_lht_ex1", {}, "none", false, "8"},
        {"lht", "marcos_lht_ex2", {}, "none", false, "10"},
        {"lht", "marcos_lht_ex3", {}, "none", false, "8"},
    };
    for (const auto& row : publishedRows) {
        const lfrc::cas::Model m = lfrc::cas::readModelFile(dir + "/" + row.model + ".json");
        double best = 1e9;
        lfrc::realize::RealizeResult result;
        for (int r = 0; r < repeats; ++r) {
            lfrc::realize::RealizeOptions options;
            options.method = row.method;
            options.ordering = row.order;
            options.minimize = row.minimize;
            options.tryHard = row.tryHard;
            options.search.progress = false;
            options.verify.samples = r == 0 ? 200 : 1;
            auto t0 = Clock::now();
            auto next = lfrc::realize::realizeModel(m, options);
            best = std::min(best, seconds(t0));
            if (r == 0) result = std::move(next);
        }
        std::string blocks = "{";
        for (std::size_t p = 0; p < m.parameters().size(); ++p)
            blocks += (p ? "," : "") + std::to_string(result.lfr.parameterSize(static_cast<int>(p)));
        blocks += result.check.passed ? "}" : "} FAILED";
        std::string name = std::string(row.method) + " " + row.model + (row.tryHard ? " try-hard" : "");
        if (!row.order.empty()) name += " order " + row.order[0] + ",..";
        std::printf("%-34s %-9s %6ld %-14s %12.4f  %s\n", name.c_str(), row.minimize, (long)result.lfr.order(),
                    blocks.c_str(), best, row.published);
    }

    // The deep search (method best --tryhard, issue 13): starting points, how many were scored, the order
    // after n-D reduction against the lower bound, and the time (target: compare on a29 under 5 s on
    // 2 cores). The models differ in parameters k and entries: the time follows the number of starting
    // points (splits and chains grow like 2^k and k!) times the cost of one realization and reduction.
    std::printf("\n%-26s %3s %7s %10s %10s %6s %6s %10s\n", "deep search (best)", "k", "entries", "starts", "scored",
                "order", "bound", "seconds");
    for (const char* name : {"hecker_rcam_a29", "belcastro_generic", "belcastro_missile", "belcastro_f16",
                             "marcos_lht_ex3", "hecker_ex3_11", "hecker_roll_descriptor", "hecker_single_track_std"}) {
        const lfrc::cas::Model m = lfrc::cas::readModelFile(dir + "/" + name + ".json");
        lfrc::realize::RealizeOptions options;
        options.method = "best";
        options.tryHard = true;
        options.normalize = true;
        options.minimize = "nd";
        options.search.progress = false;
        auto t0 = Clock::now();
        const auto r = lfrc::realize::realizeModel(m, options);
        const double time = seconds(t0);
        const long bound = lfrc::realize::orderBound(m).lowerBound;
        const auto matrix = lfrc::realize::methodMatrix(m, options);
        std::printf("%-26s %3zu %7zu %10ld %10ld %6ld %6ld %10.3f%s\n", name, m.parameters().size(), matrix.nops(),
                    r.search->candidates, r.search->evaluated, (long)r.lfr.order(), bound, time,
                    r.check.passed ? "" : " FAILED");
    }

    // The ETD's exhaustive search (--exhaustive, issue 13): written order greedy -> exhaustive, the
    // orders after n-D reduction, the sub-matrices searched and the branches cut by the lower bound.
    std::printf("\n%-26s %8s %8s %8s %8s %9s %7s %9s %10s\n", "etd --exhaustive", "greedy", "exh.", "greedy nd",
                "exh. nd", "searched", "cut", "complete", "seconds");
    for (const char* name : {"hecker_rcam_a29", "belcastro_generic", "belcastro_missile", "belcastro_f16",
                             "marcos_lht_ex3", "short_period_missile", "hecker_roll_descriptor"}) {
        const lfrc::cas::Model m = lfrc::cas::readModelFile(dir + "/" + name + ".json");
        lfrc::realize::RealizeOptions options;
        options.method = "etd";
        options.normalize = true;
        auto orders = [&](bool exhaustive) {
            options.exhaustive = exhaustive;
            options.minimize = "none";
            const auto written = lfrc::realize::realizeModel(m, options);
            options.minimize = "nd";
            return std::pair{written, lfrc::realize::realizeModel(m, options)};
        };
        const auto [greedy, greedyNd] = orders(false);
        auto t0 = Clock::now();
        const auto [exhaustive, exhaustiveNd] = orders(true);
        const double time = seconds(t0) / 2;
        const auto& searched = exhaustive.choices.exhaustive;
        std::printf("%-26s %8ld %8ld %8ld %8ld %9ld %7ld %9s %10.3f%s\n", name, (long)greedy.lfr.order(),
                    (long)exhaustive.lfr.order(), (long)greedyNd.lfr.order(), (long)exhaustiveNd.lfr.order(),
                    searched.nodes, searched.cut, searched.complete ? "yes" : "no", time,
                    exhaustive.check.passed && exhaustiveNd.check.passed ? "" : " FAILED");
    }

    // Reduction during realization (--reduce-nodes): the realization as written against the one with
    // every node n-D reduced (no --minimize), and both after a final n-D reduction.
    std::printf("\n%-34s %8s %8s %8s %8s %8s %10s\n", "--reduce-nodes", "written", "nodes", "nd", "nodes+nd", "reduced",
                "seconds");
    for (const char* name : {"hecker_rcam_a29", "belcastro_generic", "belcastro_f16", "belcastro_missile"})
        for (const char* method : {"none", "horner", "etd", "lht"}) {
            const lfrc::cas::Model m = lfrc::cas::readModelFile(dir + "/" + name + ".json");
            lfrc::realize::RealizeOptions options;
            options.method = method;
            options.normalize = true;
            auto run = [&](bool nodes, const char* minimize) {
                options.reduceNodes = nodes;
                options.minimize = minimize;
                return lfrc::realize::realizeModel(m, options);
            };
            const auto written = run(false, "none"), nd = run(false, "nd"), nodesNd = run(true, "nd");
            auto t0 = Clock::now();
            const auto nodes = run(true, "none");
            const double time = seconds(t0);
            const std::string label = std::string(name) + " " + method;
            std::printf("%-34s %8ld %8ld %8ld %8ld %8ld %10.3f%s\n", label.c_str(), (long)written.lfr.order(),
                        (long)nodes.lfr.order(), (long)nd.lfr.order(), (long)nodesNd.lfr.order(),
                        nodes.nodeReduction.reduced, time, nodes.check.passed && nodesNd.check.passed ? "" : " FAILED");
        }

    // Linearization [Marcos et al., Lemma 1]: both routes on the nonlinear examples, normalized and
    // n-D reduced; the lft route's steps (nonlinear LFT, L, M_bar) beside the result.
    std::printf("\n%-34s %-9s %6s %-18s %12s  %s\n", "linearize", "route", "order", "blocks", "seconds",
                "lft steps: nonlinear LFT, L, M_bar");
    for (const char* name : {"marcos_cstr", "short_period_missile"})
        for (const char* method : {"lht", "etd", "vs_etd"})
            for (auto route : {lfrc::realize::LinearizationRoute::Symbolic, lfrc::realize::LinearizationRoute::Lft}) {
                const auto m = lfrc::cas::readModelFile(dir + "/" + name + ".json");
                lfrc::realize::RealizeOptions options;
                options.method = method;
                options.normalize = true;
                options.minimize = "nd";
                double best = 1e9;
                std::optional<lfrc::realize::LinearizeResult> result;
                for (int r = 0; r < repeats; ++r) {
                    options.verify.samples = r == 0 ? 200 : 1;
                    auto t0 = Clock::now();
                    auto next = lfrc::realize::linearizeModel(m, route, {}, options);
                    best = std::min(best, seconds(t0));
                    if (r == 0) result = std::move(next);
                }
                const auto& lfr = result->result.lfr;
                std::string blocks = "{";
                for (std::size_t p = 0; p < result->linearization.model.parameters().size(); ++p)
                    blocks += (p ? "," : "") + std::to_string(lfr.parameterSize(static_cast<int>(p)));
                blocks += result->result.check.passed ? "}" : "} FAILED";
                std::string steps;
                if (result->assembled)
                    steps = std::to_string(result->nonlinearLft->lfr.order()) + ", " +
                            std::to_string(result->deltaPart ? result->deltaPart->lfr.order() : 0) + ", " +
                            std::to_string(result->assembled->order());
                std::printf("%-34s %-9s %6ld %-18s %12.4f  %s\n", (std::string(method) + " " + name).c_str(),
                            lfrc::realize::routeName(route), (long)lfr.order(), blocks.c_str(), best, steps.c_str());
            }

    // Large sparse realizations (target: generic `none`, order 1091, normalized in under 50 ms).
    std::printf("\n%-34s %6s %12s\n", "sparse paths", "order", "seconds");
    {
        const lfrc::cas::Model generic = lfrc::cas::readModelFile(dir + "/belcastro_generic.json");
        lfrc::realize::RealizeOptions options;
        options.method = "none";
        options.verify.samples = 1;
        const lfrc::realize::Lfr none = lfrc::realize::realizeModel(generic, options).lfr;
        const auto maps = lfrc::realize::normalizationMaps(generic);
        double best = 1e9;
        for (int r = 0; r < repeats; ++r) {
            auto t0 = Clock::now();
            lfrc::realize::normalize(none, maps);
            best = std::min(best, seconds(t0));
        }
        std::printf("%-34s %6ld %12.4f\n", "normalize generic none", (long)none.order(), best);
        best = 1e9;
        for (int r = 0; r < repeats; ++r) {
            auto t0 = Clock::now();
            lfrc::realize::evaluate(none, [](int p) { return p < 0 ? 1.0 : 0.5; });
            best = std::min(best, seconds(t0));
        }
        std::printf("%-34s %6ld %12.4f\n", "evaluate generic none at a point", (long)none.order(), best);
    }

    // Hostile sizes (the reliability issue): each must end within its limit with a result.
    std::printf("\n%-34s %6s %12s\n", "limits", "order", "seconds");
    {
        lfrc::cas::Model chain("chain");
        chain.addParameter("x", 1, 10);
        chain.setMatrix({{"x^1000"}});
        auto t0 = Clock::now();
        lfrc::realize::RealizeOptions options;
        options.method = "none";
        const long order = lfrc::realize::realizeModel(chain, options).lfr.order();
        std::printf("%-34s %6ld %12.4f\n", "realize x^1000 (verified)", order, seconds(t0));
        lfrc::cas::Model power("power");
        power.addParameter("d1");
        power.addParameter("d2");
        power.setMatrix({{"(d1 + d2)^1000"}});
        t0 = Clock::now();
        const long bound = lfrc::realize::orderBound(power).lowerBound;
        std::printf("%-34s %6ld %12.4f\n", "bound (d1+d2)^1000 (modular)", bound, seconds(t0));
        t0 = Clock::now();
        const long a29Bound = lfrc::realize::orderBound(model).lowerBound;
        std::printf("%-34s %6ld %12.4f\n", "bound a29 (modular)", a29Bound, seconds(t0));
    }

    // The worked interconnection (issue 26): read, realized part by part, connected, reduced, checked
    // at 200 points; normalized and mussv's N at s = j.
    std::printf("\n%-34s %9s %6s %10s %10s %12s\n", "interconnection", "connected", "order", "error", "mu N",
                "seconds");
    for (bool normalize : {false, true}) {
        const auto t0 = Clock::now();
        const auto x = lfrc::cas::readInterconnectionFile(dir + "/systems/uncertain_loop.json");
        lfrc::realize::RealizeOptions options;
        options.normalize = normalize;
        const auto r = lfrc::realize::realizeInterconnection(x, options);
        const auto N =
            normalize ? lfrc::realize::muProblem(r.system, std::complex<double>(0, 1)).N : Eigen::MatrixXcd();
        const std::string mu = normalize ? std::to_string(N.rows()) + " x " + std::to_string(N.cols()) : "-";
        std::printf("%-34s %9ld %6ld %10.1e %10s %12.4f\n", normalize ? "uncertain_loop --normalize" : "uncertain_loop",
                    static_cast<long>(r.connectedOrder), static_cast<long>(r.system.order()), r.check.maxRelativeError,
                    mu.c_str(), seconds(t0));
    }
    return 0;
}

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {  // a directory that is not there, a REPEATS that is not a number
        std::fprintf(stderr, "lfrc-bench: %s\n%s\n", e.what(), kUsage);
        return 2;
    }
}
