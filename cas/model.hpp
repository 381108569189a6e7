// A parametric model: parameters with ranges, exact constants, definitions and a rational matrix
// (or a descriptor system E, A, B, C, D). Read from the JSON model format or built from C++:
//
//   lfrc::cas::Model model("demo");
//   model.addParameter("m", 100000, 150000);          // nominal defaults to the centre
//   model.addParameter("beta");                       // bare name: [-1, 1], nominal 0
//   model.addConstant("g", "9.81");
//   model.setMatrix({{"g*m/beta", "0"}, {"1", "m^2"}});
#pragma once
#include <ginac/ginac.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cas/parser.hpp"

namespace lfrc::cas {

struct Parameter {
    std::string name;
    GiNaC::symbol symbol;
    GiNaC::numeric min, max, nominal;
    // The largest |value| in the box (at least 1e-300): the scale of numerical rank decisions.
    double magnitude() const;
};

// [Hecker, §3.2]: the classes of matrices the passes distinguish.
enum class EntryKind { Constant, Polynomial, Laurent, Rational };
const char* toString(EntryKind kind);

struct DescriptorSystem {
    GiNaC::matrix E, A, B, C, D;
};

class Model {
public:
    explicit Model(std::string name = "model");

    void addParameter(const std::string& name, const GiNaC::numeric& min = -1, const GiNaC::numeric& max = 1);
    void addParameter(const std::string& name, const GiNaC::numeric& min, const GiNaC::numeric& max,
                      const GiNaC::numeric& nominal);
    // A constant from its exact text ("9.81" is 981/100) or from a number.
    void addConstant(const std::string& name, const std::string& value);
    void addConstant(const std::string& name, const char* value) { addConstant(name, std::string(value)); }
    void addConstant(const std::string& name, const GiNaC::numeric& value);
    void addDefinition(const std::string& name, const std::string& value);
    void setMatrix(const std::vector<std::vector<std::string>>& entries);
    void setSystem(const std::vector<std::vector<std::string>>& E, const std::vector<std::vector<std::string>>& A,
                   const std::vector<std::vector<std::string>>& B, const std::vector<std::vector<std::string>>& C,
                   const std::vector<std::vector<std::string>>& D);

    // Parses one expression with all names declared so far; `where` prefixes error messages.
    GiNaC::ex parse(const std::string& text, const std::string& where = "expression") const;

    const std::string& name() const { return name_; }
    std::string source;
    std::string origin;  // the file the model came from, for messages
    const std::vector<Parameter>& parameters() const { return parameters_; }
    int parameterIndex(const GiNaC::ex& symbol) const;  // -1 when not a parameter
    int parameterIndex(const std::string& name) const;  // -1 when not a parameter
    std::vector<GiNaC::symbol> symbols() const;

    bool hasMatrix() const { return matrix_.has_value(); }
    const GiNaC::matrix& matrix() const;  // throws for descriptor models
    const std::optional<DescriptorSystem>& system() const { return system_; }
    std::string publishedJson;  // the `published` object, kept as text

    EntryKind classify(const GiNaC::ex& entry) const;

    // Exact check that every entry is defined at the nominal point; throws lfrc::Error naming the
    // first entry with a pole there.
    void checkNominalPoint() const;

    // Well-posedness over the box: InputError naming the entry, the factor of its denominator and
    // a parameter point when a denominator vanishes in the (closed) box. Returns how it was decided:
    // "proven" (Sturm sequences, interval bounds) or what rests on samples.
    std::string checkPolesInBox() const;

private:
    // The model's matrix, or each matrix of its descriptor system, with its label ("system E").
    void forEachMatrix(const std::function<void(const GiNaC::matrix&, const std::string&)>& visit) const;
    GiNaC::matrix parseMatrix(const std::vector<std::vector<std::string>>& rows, const std::string& label) const;
    void declare(const std::string& name, const GiNaC::ex& value, const char* what);

    std::string name_;
    std::vector<Parameter> parameters_;
    NameTable names_;
    std::optional<GiNaC::matrix> matrix_;
    std::optional<DescriptorSystem> system_;
};

// Reader limits: larger files or matrices are refused before any work.
constexpr std::uintmax_t kMaxModelFileBytes = 64u << 20;
constexpr std::size_t kMaxMatrixEntries = 100000;

// Reads a model file (the JSON model format of the README); errors name the file and the item.
Model readModelFile(const std::string& path);
Model readModelText(const std::string& json, const std::string& origin);

}  // namespace lfrc::cas
