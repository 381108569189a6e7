// The many-parameter families of lfrc-bench --parameters, as model files (JSON text), made here
// from a seed so the bench needs no data: chains of masses, random sparse rational matrices and a
// lateral aircraft with flexible modes.
#include "tests/benchmark_models.hpp"

#include <random>
#include <string>
#include <vector>

namespace lfrc::bench {

namespace {

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string parameterJson(const std::string& name, double min, double max) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "{\"name\": \"%s\", \"min\": %.6g, \"max\": %.6g}", name.c_str(), min, max);
    return buffer;
}

std::string rowsJson(const std::vector<std::vector<std::string>>& rows) {
    std::string out = "[";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        out += i ? ",\n    [" : "\n    [";
        for (std::size_t j = 0; j < rows[i].size(); ++j) out += (j ? ", " : "") + quoted(rows[i][j]);
        out += "]";
    }
    return out + "]";
}

std::string parametersJson(const std::vector<std::string>& parameters) {
    std::string out = "[";
    for (std::size_t p = 0; p < parameters.size(); ++p) out += (p ? ",\n    " : "\n    ") + parameters[p];
    return out + "]";
}

// A sum of signed terms as an expression ("0" when empty).
std::string sum(const std::vector<std::string>& terms) {
    std::string out;
    for (const auto& t : terms) {
        if (t.empty()) continue;
        if (out.empty()) out = t;
        else if (t[0] == '-') out += " - " + t.substr(1);
        else out += " + " + t;
    }
    return out.empty() ? "0" : out;
}

using Grid = std::vector<std::vector<std::string>>;
Grid zeros(int rows, int cols) { return Grid(rows, std::vector<std::string>(cols, "0")); }

}  // namespace

std::string chainModel(int masses, bool descriptor) {
    const int n = masses;
    std::vector<std::string> parameters;
    auto name = [](const char* what, int i) { return what + std::to_string(i + 1); };
    for (int i = 0; i < n; ++i) parameters.push_back(parameterJson(name("m", i), 0.8, 1.2));
    for (int i = 0; i < n; ++i) parameters.push_back(parameterJson(name("k", i), 0.5, 1.5));
    for (int i = 0; i < n; ++i) parameters.push_back(parameterJson(name("c", i), 0.05, 0.15));
    // Mass i hangs between spring/damper i (to mass i - 1, the wall for i = 0) and i + 1.
    // force_i = sum_j stiffness(i, j) q_j + damping(i, j) v_j.
    auto coupling = [&](const char* what, int i, int j) {
        std::vector<std::string> terms;
        if (j == i) {
            terms.push_back("-" + name(what, i));
            if (i + 1 < n) terms.push_back("-" + name(what, i + 1));
        } else if (j == i - 1) {
            terms.push_back(name(what, i));
        } else if (j == i + 1) {
            terms.push_back(name(what, i + 1));
        }
        return terms;
    };
    std::string text = "{\"name\": \"chain_" + std::to_string(n) + (descriptor ? "_system" : "") +
                       "\",\n  \"parameters\": " + parametersJson(parameters) + ",\n  ";
    if (!descriptor) {
        // x' = A x with x = (positions, velocities): A = [0 I; -M^-1 K, -M^-1 C].
        Grid A = zeros(2 * n, 2 * n);
        for (int i = 0; i < n; ++i) {
            A[i][n + i] = "1";
            for (int j = std::max(0, i - 1); j <= std::min(n - 1, i + 1); ++j) {
                for (int part = 0; part < 2; ++part) {
                    const auto terms = coupling(part ? "c" : "k", i, j);
                    const std::string s = sum(terms);
                    A[n + i][part * n + j] = terms.size() > 1 ? "(" + s + ")/" + name("m", i) : s + "/" + name("m", i);
                }
            }
        }
        return text + "\"matrix\": " + rowsJson(A) + "\n}\n";
    }
    // E x' = A x + B u, y = C x: E = diag(I, M), A = [0 I; K C], the force on the last mass, its position.
    Grid E = zeros(2 * n, 2 * n), A = zeros(2 * n, 2 * n), B = zeros(2 * n, 1), C = zeros(1, 2 * n), D = zeros(1, 1);
    for (int i = 0; i < n; ++i) {
        E[i][i] = "1";
        E[n + i][n + i] = name("m", i);
        A[i][n + i] = "1";
        for (int j = std::max(0, i - 1); j <= std::min(n - 1, i + 1); ++j)
            for (int part = 0; part < 2; ++part) A[n + i][part * n + j] = sum(coupling(part ? "c" : "k", i, j));
    }
    B[2 * n - 1][0] = "1";
    C[0][n - 1] = "1";
    return text + "\"system\": {\"E\": " + rowsJson(E) + ",\n  \"A\": " + rowsJson(A) + ",\n  \"B\": " + rowsJson(B) +
           ",\n  \"C\": " + rowsJson(C) + ",\n  \"D\": " + rowsJson(D) + "}\n}\n";
}

std::string randomSparseModel(int size, int parameters, unsigned seed) {
    std::mt19937 gen(seed * 7919u + static_cast<unsigned>(size * 131 + parameters));
    std::uniform_int_distribution<int> coefficient(1, 9), sign(0, 1), parameter(0, parameters - 1), terms(1, 3),
        degree(1, 2), percent(0, 99);
    auto p = [](int i) { return "p" + std::to_string(i + 1); };
    std::vector<bool> used(parameters, false);
    auto monomial = [&]() {
        std::vector<int> exponent(parameters, 0);
        for (int d = degree(gen); d > 0; --d) ++exponent[parameter(gen)];
        std::string out = std::to_string(coefficient(gen));
        for (int i = 0; i < parameters; ++i)
            if (exponent[i] > 0) {
                out += "*" + p(i) + (exponent[i] > 1 ? "^" + std::to_string(exponent[i]) : "");
                used[i] = true;
            }
        return (sign(gen) ? "-" : "") + out;
    };
    Grid m = zeros(size, size);
    for (int i = 0; i < size; ++i)
        for (int j = 0; j < size; ++j) {
            if (percent(gen) >= 35) continue;  // about a third of the entries are not zero
            std::vector<std::string> parts{std::to_string(coefficient(gen))};
            for (int t = terms(gen); t > 0; --t) parts.push_back(monomial());
            std::string e = sum(parts);
            if (percent(gen) < 25) {  // a quarter of them rational, the denominator away from 0 in the box
                const int q = parameter(gen);
                used[q] = true;
                e = "(" + e + ")/(2 + " + p(q) + ")";
            }
            m[i][j] = e;
        }
    // Every parameter occurs: one left out is added to an entry of its own.
    for (int q = 0; q < parameters; ++q)
        if (!used[q]) {
            const int i = q % size, j = (q * 5 + 3) % size;
            m[i][j] = m[i][j] == "0" ? std::to_string(coefficient(gen)) + "*" + p(q)
                                     : "(" + m[i][j] + ") + " + std::to_string(coefficient(gen)) + "*" + p(q);
        }
    std::vector<std::string> declared;
    for (int q = 0; q < parameters; ++q) declared.push_back(parameterJson(p(q), -1, 1));
    return "{\"name\": \"random_" + std::to_string(size) + "x" + std::to_string(size) + "_k" +
           std::to_string(parameters) + "\",\n  \"parameters\": " + parametersJson(declared) +
           ",\n  \"matrix\": " + rowsJson(m) + "\n}\n";
}

std::string flexibleAircraftModel(int modes) {
    // The lateral motion (sideslip beta, roll rate p, yaw rate r, bank phi) of a transport aircraft
    // with 14 uncertain stability and control derivatives (+-20 % about their nominals), and `modes`
    // wing-bending modes of uncertain frequency w_i (+-10 %) sharing an uncertain damping zeta,
    // excited by the ailerons and felt by the roll-rate gyro. Inputs: aileron, rudder; outputs:
    // p (gyro, with the modes' slopes), r, beta, phi.
    struct Derivative {
        const char* name;
        double nominal;
    };
    const Derivative derivatives[] = {{"Yb", -0.11},  {"Yp", 0.002}, {"Yr", 0.004},  {"Ydr", 0.024}, {"Lb", -4.6},
                                      {"Lp", -1.2},   {"Lr", 0.35},  {"Lda", 2.1},   {"Ldr", 0.55},  {"Nb", 1.9},
                                      {"Np", -0.071}, {"Nr", -0.29}, {"Nda", 0.082}, {"Ndr", -1.05}};
    std::vector<std::string> parameters;
    for (const auto& d : derivatives) {
        const double a = d.nominal * 0.8, b = d.nominal * 1.2;
        parameters.push_back(parameterJson(d.name, std::min(a, b), std::max(a, b)));
    }
    const double frequencies[] = {7.5, 11.0, 16.0, 23.0, 31.0, 40.0, 52.0, 66.0};
    for (int i = 0; i < modes; ++i) {
        const double w = frequencies[i % 8] * (1 + i / 8);
        parameters.push_back(parameterJson("w" + std::to_string(i + 1), 0.9 * w, 1.1 * w));
    }
    parameters.push_back(parameterJson("zeta", 0.01, 0.05));
    const int n = 4 + 2 * modes;
    Grid E = zeros(n, n), A = zeros(n, n), B = zeros(n, 2), C = zeros(4, n), D = zeros(4, 2);
    for (int i = 0; i < n; ++i) E[i][i] = "1";
    const int beta = 0, p = 1, r = 2, phi = 3;
    A[beta][beta] = "Yb";
    A[beta][p] = "Yp";
    A[beta][r] = "Yr - 1";
    A[beta][phi] = "0.0392";  // g / V at 250 m/s
    A[p][beta] = "Lb";
    A[p][p] = "Lp";
    A[p][r] = "Lr";
    A[r][beta] = "Nb";
    A[r][p] = "Np";
    A[r][r] = "Nr";
    A[phi][p] = "1";
    B[beta][1] = "Ydr";
    B[p][0] = "Lda";
    B[p][1] = "Ldr";
    B[r][0] = "Nda";
    B[r][1] = "Ndr";
    C[0][p] = "1";
    C[1][r] = "1";
    C[2][beta] = "1";
    C[3][phi] = "1";
    for (int i = 0; i < modes; ++i) {
        const int q = 4 + 2 * i, v = q + 1;
        const std::string w = "w" + std::to_string(i + 1);
        const std::string gain = std::to_string(0.3 / (i + 1)).substr(0, 6);
        A[q][v] = "1";
        A[v][q] = "-" + w + "^2";
        A[v][v] = "-2*zeta*" + w;
        A[v][p] = "-" + gain;                                   // the roll acceleration's inertial load on the wing
        A[p][v] = std::to_string(0.02 / (i + 1)).substr(0, 7);  // the modes' roll moment
        B[v][0] = gain;                                         // the ailerons excite the bending
        C[0][v] = std::to_string(0.05 / (i + 1)).substr(0, 7);  // the gyro sees the local slope rate
    }
    return "{\"name\": \"flexible_aircraft_lateral_" + std::to_string(modes) +
           "\",\n  \"parameters\": " + parametersJson(parameters) + ",\n  \"system\": {\"E\": " + rowsJson(E) +
           ",\n  \"A\": " + rowsJson(A) + ",\n  \"B\": " + rowsJson(B) + ",\n  \"C\": " + rowsJson(C) +
           ",\n  \"D\": " + rowsJson(D) + "}\n}\n";
}

}  // namespace lfrc::bench
