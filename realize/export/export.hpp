// An LFR as it leaves lfrc for MATLAB, Octave or Python: M and its partition, the blocks with
// each parameter's range and normalization map, and points of the accuracy check with the model's
// values there, so that the receiving side can check the LFR itself.
#pragma once
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/check/interconnection_check.hpp"
#include "lfrc/realize/check/proof.hpp"
#include "lfrc/realize/check/verify.hpp"
#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/realize/lfr/normalize.hpp"
#include "lfrc/realize/lfr/system.hpp"

namespace lfrc::realize {

struct ExportedParameter {
    std::string name;
    double min, max, nominal;
    NormalizationMap map;    // delta = (gamma + alpha t)/(1 + beta t) [Hecker, (2.31)]
    double nominalImag = 0;  // a complex parameter's nominal's imaginary part (its map stays real)

    std::complex<double> complexNominal() const { return {nominal, nominalImag}; }
};
// A system's parameter as the exports write it beside its blocks (the identity map where it is not
// normalized): the model's and the system's exports share their writers of blocks.
inline ExportedParameter exportedParameter(const UncertainParameter& p) {
    return {p.name, p.min, p.max, p.nominal, p.normalization.value_or(NormalizationMap{0, 1, 0}), p.nominalImag};
}

struct ExportedLfr {
    std::string model, method;
    bool normalized = false;  // the parameter blocks hold t in [-1, 1], not delta
    Lfr lfr;
    std::vector<std::string> blockNames;  // one per block of lfr.blocks()
    std::vector<ExportedParameter> parameters;
    std::vector<SamplePoint> samples;
    double maxRelativeError = 0;  // of lfrc's own check
    std::optional<Proof> proof;   // --exact: lfr is the rounding of an exact LFR, and this its proof
};

// The export of an LFR of the model: `samples` points of the check (seed as the check's).
ExportedLfr exportedLfr(const cas::Model& model, const Lfr& lfr, bool normalized, const std::string& method,
                        double maxRelativeError, const VerifyOptions& verify, int samples = 10);

enum class ExportFormat { Json, Matlab, Mat5, Mat73 };
// From --format (json, m, mat, mat73) or, when it is empty, the file's extension (.json, .m, .mat);
// InputError otherwise, and for a .m file whose name is not a MATLAB function name.
ExportFormat exportFormat(const std::string& path, const std::string& format);

// A MATLAB/Octave function file, `lfr = functionName()` returning a struct: M, A, B, C, D, the block
// list, Fu(p) (Fu(p, s) for descriptor models) at physical parameter values (a vector or a struct by
// name), blk and N(s) for mussv, the check's points, and where the toolboxes exist the Robust
// Control Toolbox (ureal, lft) and LFR-toolbox objects.
std::string matlabFunction(const ExportedLfr& lfr, const std::string& functionName);
// The same for an uncertain system (an interconnection realized): M and its parts, blk, the blocks
// (name, kind, size, parameter, min, max, nominal, gamma, alpha, beta), Fu(values, s, full) with
// values a struct of physical (complex for a complex parameter) values by name and full a struct of
// the full blocks' matrices (missing ones: nominal, 0), the check's points, and with the Robust
// Control Toolbox uss = lft(Delta, M) of ureal, ucomplex and ultidyn objects.
std::string matlabSystemFunction(const std::string& name, const System& system, const InterconnectionCheck& check,
                                 const std::string& functionName);
// The function's name of a .m file's path: its name without .m; InputError unless it is a MATLAB
// identifier.
std::string matlabFunctionName(const std::string& path);
// The same variables in a MAT-file (v5, or v7.3 when libmatio has HDF5), written atomically and read
// back (writeThroughTemporary); InputError with the library's own messages on failure.
void writeMatFile(const std::string& path, const ExportedLfr& lfr, ExportFormat format);
// An uncertain system (an interconnection realized) in a MAT-file: M, A, B, C, D, blk, the blocks
// (name, kind, size, parameter, min, max, nominal, gamma, alpha, beta), the parameters (name, kind,
// size, min, max, nominal, gamma, alpha, beta), and the check's points: check_values (points x
// parameters, complex; NaN for a full block), check_full (a struct array: name, value of size x size
// x points), check_s and check_G (rows x cols x points), all complex.
void writeSystemMatFile(const std::string& path, const std::string& name, const System& system,
                        const InterconnectionCheck& check, ExportFormat format);

}  // namespace lfrc::realize
