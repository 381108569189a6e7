// Uncertain systems: an LFR with names, as MATLAB's uss, the LFR toolbox's lfr objects and
// RobustAndOptimalControl.jl's UncertainSS are. Its blocks refer to its own list of parameters (name,
// range, nominal, and the normalization map where the blocks hold t in [-1, 1]), its inputs and
// outputs are named, and the interconnections of [Hecker, Lemma 2.1] (series, parallel, feedback, the
// star product, concatenation, inversion) combine systems from different models, joining their
// parameters by name. Every interconnection is `interconnect` of realize/lfr/lfr.hpp on the
// systems side by side; `minimal` is the n-D reduction after it, one call.
#pragma once
#include <complex>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/cas/tolerances.hpp"
#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/realize/lfr/normalize.hpp"

namespace lfrc::realize {

// A real parameter in [min, max], a complex one in the disc of radius() about nominal + i nominalImag
// ([min, max] its real diameter), or a full complex block of `size` with ||Delta|| <= max (min 0,
// nominal 0); its blocks are of that kind. A complex parameter's map is real: its blocks hold
// (value - nominal) / radius, a disc about i nominalImag / radius (M stays real; muProblem centres it).
struct UncertainParameter {
    std::string name;
    double min = -1, max = 1, nominal = 0;
    std::optional<NormalizationMap> normalization;  // set: the parameter's blocks hold t = map.inverse(value)
    BlockKind kind = BlockKind::Real;
    Index size = 1;            // of each of a full parameter's blocks, max(rows, cols)
    Index rows = 1, cols = 1;  // a full block's Delta, embedded in the square block (the rest multiplies zeros of M)
    double nominalImag = 0;    // a complex parameter's nominal's imaginary part

    std::complex<double> complexNominal() const { return {nominal, nominalImag}; }
    // A complex parameter's disc: its map's alpha (exact), else half its [min, max].
    double radius() const { return normalization ? normalization->alpha : (max - min) / 2; }
    // The parameter's coordinate (t where normalized, its value otherwise) at its nominal value: for a
    // normalized one 0, but i nominalImag / radius for a complex nominal.
    std::complex<double> nominalCoordinate() const;
};

// "[0.8, 1.2] (nominal 1, normalized)", "complex, in the disc of radius 0.2 about 1 - 0.1i", "a full 2 x 2
// block with norm at most 0.1": how messages and reports name a parameter's range.
std::string rangeText(const UncertainParameter& p);

struct System {
    Lfr lfr;                                     // block params index `parameters`
    std::vector<UncertainParameter> parameters;  // every parameter a block may refer to
    std::vector<std::string> inputs, outputs;    // one name per column and row of G

    Index order() const { return lfr.order(); }
    bool dynamic() const { return lfr.integratorSize() > 0; }
    int parameterIndex(const std::string& name) const;  // -1 when it has none of that name
};

// The LFR of a realization of `model` (normalized: its parameter blocks hold t), inputs u1, u2, ...
// and outputs y1, y2, ... unless named; its parameters are all the model's.
System systemOf(const cas::Model& model, const Lfr& lfr, bool normalized, std::vector<std::string> inputs = {},
                std::vector<std::string> outputs = {});
// A constant gain D (a controller, a sum junction [1 -1]), with its signals' names (default u*, y*).
System gain(const MatrixXd& D, std::vector<std::string> inputs = {}, std::vector<std::string> outputs = {});
// RCT's ucomplex: the complex parameter delta = nominal + radius t, |t| <= 1, as a 1 x 1 system
// (normalized). M is real: the block holds (delta - Re nominal) / radius, which is t + i Im(nominal) /
// radius (muProblem and the exports' N shift it back to t).
System uncertainComplex(const std::string& name, std::complex<double> nominal, double radius,
                        const std::string& input = "u1", const std::string& output = "y1");
// RCT's ultidyn: a full complex block Delta (rows x cols, unmodelled dynamics) with ||Delta|| <= bound,
// as a rows x cols system (normalized: its block holds Delta / bound). A block that is not square is
// embedded in a square one of max(rows, cols) (mussv's [k k]: mu is the same, the rows and columns
// added meet zeros of M). Two occurrences of it in a system are two blocks of mu analysis
// (independent: an upper bound on the repeated one).
System uncertainFull(const std::string& name, Index rows, Index cols, double bound = 1.0,
                     std::vector<std::string> inputs = {}, std::vector<std::string> outputs = {});

// b after a (MATLAB's series(a, b) = b * a): a's outputs drive b's inputs.
System series(const System& a, const System& b);
// a + b on the same inputs (a's names kept).
System parallel(const System& a, const System& b);
// The closed loop of `forward` with `back` in its feedback path: u = r + sign * back(y)
// (sign -1: negative feedback, MATLAB's feedback(forward, back)).
System feedback(const System& forward, const System& back, int sign = -1);
// The star product (MATLAB's lft(a, b, nu, ny)): a's last nu inputs driven by b's first nu outputs,
// b's first ny inputs by a's last ny outputs; inputs and outputs: a's remaining, then b's.
System lft(const System& a, const System& b, Index nu, Index ny);
// diag(a, b): inputs and outputs of both (MATLAB's append / blkdiag).
System append(const System& a, const System& b);
System horizontal(const System& a, const System& b);  // [a b]: a's outputs
System vertical(const System& a, const System& b);    // [a; b]: a's inputs
System inverse(const System& a);                      // outputs become inputs
System negate(const System& a);
System operator+(const System& a, const System& b);  // parallel
System operator-(const System& a, const System& b);
System operator*(const System& a, const System& b);  // a * b = series(b, a)
System operator-(const System& a);

// RCT's connect by signal names: every input of a system that has the name of an output of one
// (outputs are unique) is driven by it, every other input must be one of `inputs` (several systems'
// inputs of one name share it), and `outputs` names outputs of the systems, in order.
System connect(const std::vector<System>& systems, const std::vector<std::string>& inputs,
               const std::vector<std::string>& outputs);
// connect's wiring of systems side by side whose inputs and outputs have the names given: their
// inputs u = F y + E r, the outputs picked select * y (InputError for names that do not connect).
struct Wiring {
    MatrixXd F, E, select;
};
Wiring connectionWiring(const std::vector<std::string>& partInputs, const std::vector<std::string>& partOutputs,
                        const std::vector<std::string>& inputs, const std::vector<std::string>& outputs);

// usubs: the named parameters fixed at (physical, real) values, their blocks closed.
System substitute(const System& a, const std::map<std::string, double>& values);
// The n-D reduction (minimizeNd, each parameter scaled by its magnitude unless normalized).
System minimal(const System& a, double tolerance = cas::kRankTolerance);

// The hand-off to mu analysis (mussv's convention): N is M with the integrator block closed at 1/s
// (for a dynamic system; s refused for a static one) and the constant block at 1, and each complex
// parameter's coordinates centred at its nominal [Hecker, Lemma 2.8] (N complex where a nominal is
// not real), so that G = Fu(N, Delta) over the parameter blocks alone, |t| <= 1, in their order; blk
// one row per block (mussvBlocks). The
// system must be normalized (mu wants |t| <= 1; a constant block may not close without the
// parameter blocks): InputError otherwise; NumericalError where I - A Delta is singular at that s.
struct MuProblem {
    Eigen::MatrixXcd N;
    Eigen::MatrixXi blk;
    std::vector<std::string> blockNames;  // the parameter of each row of blk
};
MuProblem muProblem(const System& a, std::optional<std::complex<double>> s = std::nullopt);

// G at physical parameter values by name (missing ones at their nominal; a real parameter's value
// real), and at s for a dynamic system (none for a static one): InputError otherwise, or for an
// unknown name.
// A full block's value is a matrix (fullValues; missing: 0, its nominal), rows x cols, or padded to
// its square block.
using ParameterValues = std::map<std::string, std::complex<double>>;
using FullBlockValues = std::map<std::string, Eigen::MatrixXcd>;
Eigen::MatrixXcd evaluate(const System& a, const ParameterValues& values,
                          std::optional<std::complex<double>> s = std::nullopt, const FullBlockValues& fullValues = {});
// The frequency response at each s, the parameters as in evaluate.
std::vector<Eigen::MatrixXcd> frequencyResponse(const System& a, const std::vector<std::complex<double>>& s,
                                                const ParameterValues& values = {},
                                                const FullBlockValues& fullValues = {});

}  // namespace lfrc::realize
