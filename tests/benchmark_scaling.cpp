// lfrc-bench --scaling: synthetic model families that grow one dimension at a time (matrix size,
// number of parameters, degree, realization order), the time of each stage and the peak memory per
// size, and the growth exponent of each stage fitted over the family (least squares of log time
// against log size, over the points that take at least a millisecond).
#include "tests/benchmark_scaling.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/check/reference.hpp"
#include "lfrc/realize/check/verify.hpp"
#include "lfrc/realize/driver/methods.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/normalize.hpp"
#include "lfrc/realize/lfr/realize_form.hpp"

namespace lfrc::bench {

namespace {

using realize::Index;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr const char* kStages[] = {"read", "rewrite", "realize", "normalize", "nd", "verify", "bound"};
constexpr int kStageCount = 7;

// A random polynomial: `terms` monomials of total degree 1..degree in the first `parameters`
// parameters, integer coefficients; `constant` adds a constant term.
std::string randomPolynomial(std::mt19937& gen, int parameters, int degree, int terms, bool constant = true) {
    std::uniform_int_distribution<int> coefficient(1, 9), sign(0, 1), parameter(0, parameters - 1), total(1, degree);
    std::string out = constant ? std::to_string(coefficient(gen)) : "";
    for (int t = 0; t < terms; ++t) {
        std::vector<int> exponent(parameters, 0);
        for (int d = total(gen); d > 0; --d) ++exponent[parameter(gen)];
        std::string monomial = std::to_string(coefficient(gen));
        for (int p = 0; p < parameters; ++p)
            if (exponent[p] > 0)
                monomial += "*p" + std::to_string(p) + (exponent[p] > 1 ? "^" + std::to_string(exponent[p]) : "");
        out += (out.empty() ? (sign(gen) ? "-" : "") : (sign(gen) ? " - " : " + ")) + monomial;
    }
    return out.empty() ? "0" : out;
}

std::string modelJson(const std::string& name, int parameters, const std::vector<std::vector<std::string>>& entries) {
    std::string out = "{\"name\": \"" + name + "\", \"parameters\": [";
    for (int p = 0; p < parameters; ++p)
        out += (p ? ", " : "") + ("{\"name\": \"p" + std::to_string(p) + "\", \"min\": -1, \"max\": 1}");
    out += "], \"matrix\": [";
    for (std::size_t i = 0; i < entries.size(); ++i) {
        out += i ? ", [" : "[";
        for (std::size_t j = 0; j < entries[i].size(); ++j) out += (j ? ", \"" : "\"") + entries[i][j] + "\"";
        out += "]";
    }
    return out + "]}";
}

struct Family {
    const char* name;
    const char* variable;  // what grows
    const char* method;
    std::vector<int> values;
    std::function<std::string(int)> model;  // its JSON text at that value
};

std::vector<Family> families() {
    std::vector<Family> out;
    out.push_back({"matrix size", "n (n x n)", "etd", {2, 4, 8, 16, 32, 64}, [](int n) {
                       std::mt19937 gen(n);
                       std::uniform_int_distribution<int> column(0, n - 1);
                       std::vector<std::vector<std::string>> m(n, std::vector<std::string>(n, "0"));
                       for (int i = 0; i < n; ++i)
                           for (int k = 0; k < 2; ++k) m[i][column(gen)] = randomPolynomial(gen, 3, 2, 2);
                       return modelJson("size", 3, m);
                   }});
    out.push_back({"parameters", "k", "etd", {2, 4, 6, 8, 10, 12}, [](int k) {
                       std::mt19937 gen(100 + k);
                       std::vector<std::vector<std::string>> m(4, std::vector<std::string>(4));
                       for (auto& row : m)
                           for (auto& e : row) e = randomPolynomial(gen, k, 2, 2);
                       return modelJson("parameters", k, m);
                   }});
    out.push_back({"degree", "d", "etd", {1, 2, 4, 6, 8, 12}, [](int d) {
                       std::mt19937 gen(200 + d);
                       std::vector<std::vector<std::string>> m(4, std::vector<std::string>(4));
                       for (auto& row : m)
                           for (auto& e : row) e = randomPolynomial(gen, 3, d, 2);
                       return modelJson("degree", 3, m);
                   }});
    // Realization order: method none on an 8 x 8 matrix of cubic polynomials in six parameters,
    // r/128 monomials of degree 1..3 (2 on average) per entry.
    out.push_back({"realization order", "r (order of none)", "none", {125, 250, 500, 1000, 2000}, [](int r) {
                       std::mt19937 gen(300 + r);
                       std::vector<std::vector<std::string>> m(8, std::vector<std::string>(8));
                       for (auto& row : m)
                           for (auto& e : row) e = randomPolynomial(gen, 6, 3, (r + 127) / 128);
                       return modelJson("order", 6, m);
                   }});
    return out;
}

struct Point {
    double seconds[kStageCount] = {};
    long order = 0, minimized = 0, bound = 0;
    double peakMegabytes = 0;
    bool verified = false;
    bool failed = true;
};

// All stages on one model, in this process.
Point measure(const std::string& json, const char* method) {
    Point p;
    auto t0 = Clock::now();
    const cas::Model model = cas::readModelText(json, "synthetic");
    p.seconds[0] = since(t0);
    realize::RealizeOptions options;
    options.method = method;
    t0 = Clock::now();
    const GiNaC::matrix m = realize::methodMatrix(model, options);
    const reduce::Rewritten rewritten = realize::findMethod(method).rewrite(m, realize::passOptions(model, options));
    p.seconds[1] = since(t0);
    t0 = Clock::now();
    const realize::Lfr lfr = realize::realizeForm(rewritten.form, model.symbols(), realize::kLargestMaxOrder);
    p.seconds[2] = since(t0);
    p.order = lfr.order();
    t0 = Clock::now();
    const realize::Lfr normalized = realize::normalize(lfr, realize::normalizationMaps(model));
    p.seconds[3] = since(t0);
    t0 = Clock::now();
    const realize::Lfr minimized = realize::minimizeNd(normalized);
    p.seconds[4] = since(t0);
    p.minimized = minimized.order();
    t0 = Clock::now();
    p.verified =
        realize::verify(normalized, model, realize::modelReference(model), true, realize::VerifyOptions{}).passed;
    p.seconds[5] = since(t0);
    t0 = Clock::now();
    p.bound = realize::orderBound(model).lowerBound;
    p.seconds[6] = since(t0);
    p.failed = false;
    return p;
}

Point measureApart(const std::string& json, const char* method) {
    const auto run = inProcessOfItsOwn<Point>([&] { return measure(json, method); });
    if (!run) return {};
    Point p = run->first;
    p.peakMegabytes = run->second;
    return p;
}

}  // namespace

double growthExponent(const std::vector<double>& x, const std::vector<double>& y) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (y[k] < 1e-3) continue;
        const double lx = std::log(x[k]), ly = std::log(y[k]);
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++n;
    }
    if (n < 2 || n * sxx - sx * sx <= 0) return NAN;
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

int runScaling() {
    std::printf("Scaling (every point in a process of its own; seconds per stage, peak memory of the process)\n");
    for (const auto& family : families()) {
        std::printf("\n%s: %s, method %s\n", family.name, family.variable, family.method);
        std::printf("%6s %6s %6s %6s", "value", "order", "min.", "bound");
        for (const char* stage : kStages) std::printf(" %9s", stage);
        std::printf(" %9s\n", "peak MB");
        std::vector<double> xs, ys[kStageCount];
        for (int value : family.values) {
            const Point p = measureApart(family.model(value), family.method);
            if (p.failed) {
                std::printf("%6d failed\n", value);
                continue;
            }
            std::printf("%6d %6ld %6ld %6ld", value, p.order, p.minimized, p.bound);
            for (double s : p.seconds) std::printf(" %9.4f", s);
            std::printf(" %9.1f%s\n", p.peakMegabytes, p.verified ? "" : "  (check FAILED)");
            // The realization-order family grows in the order it reaches.
            xs.push_back(std::string(family.method) == "none" ? static_cast<double>(p.order) : value);
            for (int s = 0; s < kStageCount; ++s) ys[s].push_back(p.seconds[s]);
        }
        std::printf("%27s", "growth exponent");
        for (const auto& y : ys) {
            const double e = growthExponent(xs, y);
            if (std::isnan(e)) std::printf(" %9s", "-");
            else std::printf(" %9.2f", e);
        }
        std::printf("\n");
    }

    // n-D reduction of dense random LFRs (target: order 1000 under 1 s): a random core of 3/4 of
    // the order, four parameters, beside a part that is neither controllable nor observable.
    std::printf("\nn-D reduction of a random LFR: order, minimal order, seconds, peak MB\n");
    std::vector<double> xs, ys;
    for (int order : {250, 500, 1000, 2000}) {
        struct Reduction {
            double order, minimal, seconds;
        };
        const auto run = inProcessOfItsOwn<Reduction>([order] {
            const Index core = order / 16 * 3, hidden = order / 16;  // per parameter
            const realize::Lfr a = realize::mergeBlocks(realize::add(
                realize::randomLfr({{0, core}, {1, core}, {2, core}, {3, core}}, 4, 4, 11),
                realize::multiply(
                    realize::multiply(
                        realize::constantLfr(realize::MatrixXd::Zero(4, 4)),
                        realize::randomLfr({{0, hidden}, {1, hidden}, {2, hidden}, {3, hidden}}, 4, 4, 12)),
                    realize::constantLfr(realize::MatrixXd::Identity(4, 4)))));
            auto t0 = Clock::now();
            const double minimal = static_cast<double>(realize::minimizeNd(a).order());
            return Reduction{static_cast<double>(a.order()), minimal, since(t0)};
        });
        if (!run) continue;
        const double result[3] = {run->first.order, run->first.minimal, run->first.seconds};
        std::printf("%6.0f %6.0f %9.4f %9.1f\n", result[0], result[1], result[2], run->second);
        xs.push_back(result[0]);
        ys.push_back(result[2]);
    }
    std::printf("growth exponent %.2f\n", growthExponent(xs, ys));

    // The bound on a model of the thesis' aircraft size (target: under 0.5 s): 27 x 17, four
    // parameters, degrees up to 9 in the first, a few rational entries.
    std::mt19937 gen(27);
    std::vector<std::vector<std::string>> m(27, std::vector<std::string>(17, "0"));
    std::uniform_int_distribution<int> pick(0, 3);
    for (int i = 0; i < 27; ++i)
        for (int j = 0; j < 17; ++j) {
            if (pick(gen) != 0) continue;  // a quarter of the entries
            std::string e = randomPolynomial(gen, 4, 3, 2) + " + " + std::to_string(1 + pick(gen)) + "*p0^" +
                            std::to_string(5 + pick(gen) + (pick(gen) == 0 ? 1 : 0));
            if ((i * 17 + j) % 23 == 0) e = "(" + e + ")/(2 + p1*p2)";
            m[i][j] = e;
        }
    m[0][0] = "p0^9 + p1^2*p3";
    const cas::Model aircraft = cas::readModelText(modelJson("aircraft27x17", 4, m), "synthetic");
    auto t0 = Clock::now();
    const realize::OrderBound b = realize::orderBound(aircraft);
    const double modular = since(t0);
    std::printf("\nbound of a 27 x 17 model (4 parameters, degree 9, rational entries): %ld in %.3f s (modular)\n",
                b.lowerBound, modular);
    return 0;
}

}  // namespace lfrc::bench
