// lfrc-bench --parameters: the cost of each command against the number of parameters k (issue 45),
// on the families of tests/benchmark_models.cpp. Each command runs in a process of its own (its
// peak memory its own, a run past kCommandSeconds stopped and printed as such), at its default
// options as a user runs it; the growth exponent of each command's time in k is fitted per family.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "tests/benchmark_models.hpp"
#include "tests/benchmark_scaling.hpp"

namespace lfrc::bench {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A command stopped after this long prints as "> 120" (the targets are 1 to 30 s).
constexpr unsigned kCommandSeconds = 120;

struct Case {
    std::string family;  // rows of one family share a fitted exponent
    int k;               // parameters
    std::string json;
    bool compare;  // compare is run on it (not on the largest, whose target is realize's alone)
};

std::vector<Case> cases() {
    std::vector<Case> out;
    for (int n : {2, 4, 6, 8, 10, 12, 20}) out.push_back({"chain (matrix)", 3 * n, chainModel(n, false), n <= 12});
    for (int n : {2, 4, 6, 8, 10, 12, 20}) out.push_back({"chain (descriptor)", 3 * n, chainModel(n, true), n <= 12});
    for (int k : {5, 10, 20, 30, 40}) out.push_back({"random 6 x 6", k, randomSparseModel(6, k, 1), true});
    for (int k : {5, 10, 20, 30, 40, 60}) out.push_back({"random 12 x 12", k, randomSparseModel(12, k, 1), k <= 40});
    for (int modes : {6, 12}) out.push_back({"flexible aircraft", 15 + modes, flexibleAircraftModel(modes), true});
    return out;
}

// What one command printed: its time, an order (or bound), and whether its result verified.
struct Measured {
    double seconds = -1;  // < 0: did not finish (failed or stopped)
    long order = -1;
    long second = -1;  // realize: etd's order; compare: the bound
    bool verified = false;
    double peakMegabytes = 0;
    bool stopped = false;  // past kCommandSeconds
};

Measured measure(const std::function<Measured()>& work) {
    const auto run = inProcessOfItsOwn<Measured>(work, kCommandSeconds);
    if (!run) {
        Measured m;
        m.stopped = true;
        return m;
    }
    Measured m = run->first;
    m.peakMegabytes = run->second;
    return m;
}

Measured realizeDefault(const std::string& json) {
    return measure([&] {
        const cas::Model model = cas::readModelText(json, "bench");
        realize::RealizeOptions options;
        options.search.progress = false;
        const auto t0 = Clock::now();
        const auto r = realize::realizeModel(model, options);
        Measured m;
        m.seconds = since(t0);
        m.order = r.lfr.order();
        m.verified = r.check.passed;
        options.method = "etd";
        m.second = realize::realizeModel(model, options).lfr.order();
        return m;
    });
}

Measured bound(const std::string& json) {
    return measure([&] {
        const cas::Model model = cas::readModelText(json, "bench");
        const auto t0 = Clock::now();
        const auto b = realize::orderBound(model);
        Measured m;
        m.seconds = since(t0);
        m.order = b.lowerBound;
        m.verified = true;
        return m;
    });
}

Measured compare(const std::string& json) {
    return measure([&] {
        const cas::Model model = cas::readModelText(json, "bench");
        auto options = realize::compareDefaults();
        options.search.progress = false;
        const auto t0 = Clock::now();
        const auto table = realize::compareMethods(model, options);
        Measured m;
        m.seconds = since(t0);
        if (table.best >= 0) {
            m.order = table.rows[table.best].result->lfr.order();
            m.verified = true;
        }
        if (table.bound) m.second = table.bound->lowerBound;
        return m;
    });
}

std::string secondsText(const Measured& m) {
    char buffer[32];
    if (m.stopped) std::snprintf(buffer, sizeof buffer, "> %u", kCommandSeconds);
    else if (m.seconds < 0) std::snprintf(buffer, sizeof buffer, "failed");
    else std::snprintf(buffer, sizeof buffer, "%.3f", m.seconds);
    return buffer;
}

std::string number(long v) { return v < 0 ? "-" : std::to_string(v); }

}  // namespace

int writeParameterModels(const std::string& directory) {
    std::filesystem::create_directories(directory);
    for (const auto& c : cases()) {
        const cas::Model model = cas::readModelText(c.json, "bench");
        std::ofstream(directory + "/" + model.name() + ".json") << c.json;
        std::printf("%s/%s.json (%d parameters)\n", directory.c_str(), model.name().c_str(), c.k);
    }
    return 0;
}

int runParameters() {
    std::printf(
        "Parameters: each command at its default options in a process of its own (seconds; past %u s "
        "stopped), orders, peak memory of the largest of the three (MB)\n",
        kCommandSeconds);
    std::printf("%-20s %4s | %9s %6s %6s | %8s %6s | %9s %6s | %8s\n", "family", "k", "realize", "order", "etd",
                "bound", "bound", "compare", "best", "peak MB");
    std::string family;
    std::vector<double> ks, times[3];
    auto fit = [&] {
        if (family.empty()) return;
        auto exponent = [&](int c) {
            const double e = growthExponent(ks, times[c]);
            char buffer[16];
            std::snprintf(buffer, sizeof buffer, std::isnan(e) ? "-" : "%.2f", e);
            return std::string(buffer);
        };
        std::printf("  %s: time ~ k^e with e = %s (realize), %s (bound), %s (compare)\n", family.c_str(),
                    exponent(0).c_str(), exponent(1).c_str(), exponent(2).c_str());
        ks.clear();
        for (auto& t : times) t.clear();
    };
    for (const auto& c : cases()) {
        if (c.family != family) {
            fit();
            family = c.family;
        }
        const Measured r = realizeDefault(c.json), b = bound(c.json);
        const Measured cmp = c.compare ? compare(c.json) : Measured{};
        std::printf("%-20s %4d | %9s %6s %6s | %8s %6s | %9s %6s | %8.0f%s\n", c.family.c_str(), c.k,
                    secondsText(r).c_str(), number(r.order).c_str(), number(r.second).c_str(), secondsText(b).c_str(),
                    number(b.order).c_str(), c.compare ? secondsText(cmp).c_str() : "", number(cmp.order).c_str(),
                    std::max({r.peakMegabytes, b.peakMegabytes, cmp.peakMegabytes}),
                    (r.seconds >= 0 && !r.verified) ? "  (realize's check FAILED)" : "");
        std::fflush(stdout);
        ks.push_back(c.k);
        // A command stopped counts at its limit (the exponent is then a lower bound of the growth).
        auto time = [](const Measured& m) { return m.stopped ? double(kCommandSeconds) : m.seconds; };
        times[0].push_back(time(r));
        times[1].push_back(time(b));
        times[2].push_back(c.compare ? time(cmp) : 0);
    }
    fit();
    return 0;
}

}  // namespace lfrc::bench
