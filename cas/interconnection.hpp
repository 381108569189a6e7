// Interconnection files (the model format's third form, beside a matrix and a descriptor or
// nonlinear system): subsystems (model files, inline models, constant gains) and the uncertainties no
// model holds (complex parameters, full blocks), connected by signal names as the Robust Control
// Toolbox's connect does. cas/ reads and checks the file; realize/driver/interconnection builds it.
#pragma once
#include <complex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "lfrc/cas/model.hpp"

namespace lfrc::cas {

// A complex parameter nominal + radius t (|t| <= 1) or a full complex block of `size` with norm at
// most `bound`, named to be a subsystem.
struct UncertaintyDeclaration {
    std::string name;
    std::string kind;                  // "complex" or "full"
    std::complex<double> nominal = 0;  // a number, or [re, im] in the file
    double radius = 0;
    long rows = 1, cols = 1;  // a full block's ("size": n, or [rows, cols])
    double bound = 1;
};

struct Subsystem {
    std::string name;
    std::optional<Model> model;  // a model (file, inline, or a gain: a model without parameters)
    std::string uncertainty;     // or the name of an uncertainty
    std::vector<std::string> inputs, outputs;
};

struct Interconnection {
    std::string name, origin;
    std::vector<UncertaintyDeclaration> uncertainties;
    std::vector<Subsystem> subsystems;
    std::vector<std::string> inputs, outputs;  // of the whole: external inputs, outputs picked

    // The declared uncertainty of that name; nullptr where there is none.
    const UncertaintyDeclaration* uncertainty(const std::string& wanted) const;
};

// A file that names "subsystems" is an interconnection; any other is a model (readModelFile). Model
// files of subsystems are found relative to the interconnection's folder. InputError naming the
// file, the subsystem and the key otherwise.
std::variant<Model, Interconnection> readModelOrInterconnection(const std::string& path,
                                                                const ReadOptions& options = {});
Interconnection readInterconnectionFile(const std::string& path, const ReadOptions& options = {});
// The same of a text; model files relative to the folder of `origin`.
std::variant<Model, Interconnection> readModelOrInterconnectionText(const std::string& text, const std::string& origin,
                                                                    const ReadOptions& options = {});

}  // namespace lfrc::cas
