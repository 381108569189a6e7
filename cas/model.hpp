// A parametric model: parameters with ranges, exact constants, definitions and a rational matrix
// (or a descriptor system E, A, B, C, D). Read from the JSON model format or built from C++:
//
//   lfrc::cas::Model model("demo");
//   model.addParameter("m", 100000, 150000);          // nominal defaults to the centre
//   model.addParameter("beta");                       // bare name: [-1, 1], nominal 0
//   model.addConstant("g", "9.81");
//   model.setMatrix({{"g*m/beta", "0"}, {"1", "m^2"}});
//
// A nonlinear model [Marcos et al., §3] gives states, inputs and their equations instead of a
// matrix; its matrix is then Eq. (11), [f1 f2 f3; g1 g2 g3] acting on [x; u; u_f], with the states
// and inputs that occur in it as "signal" parameters. A substitution [Marcos et al., Lemma 2] is a
// parameter standing for an expression: realized as an LFT of its own and substituted.
#pragma once
#include <ginac/ginac.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lfrc/cas/parser.hpp"
#include "lfrc/cas/poles.hpp"

namespace lfrc::cas {

// What a parameter of the model stands for. States and inputs are the signals of a nonlinear model;
// a substituted parameter stands for its definition; an equilibrium value is x_eq or u_eq of a
// linearization.
enum class Role { Parameter, State, Input, Substituted, Equilibrium };
const char* toString(Role role);

struct Parameter {
    std::string name;
    GiNaC::symbol symbol;
    GiNaC::numeric min, max, nominal;
    Role role = Role::Parameter;
    GiNaC::ex definition;  // Substituted: its value, in the parameters declared before it
    bool isSignal() const { return role == Role::State || role == Role::Input; }
    // The largest |value| in the box (at least 1e-300): the scale of numerical rank decisions.
    double magnitude() const;
};

// Normalization [Hecker, (2.31)] maps t = 0 to the nominal value, t = -1 and 1 to the ends: that is
// a bijection of the box only with the nominal inside the range. Throws InputError where it lies at
// an end (or within kNominalMargin of the width from one).
void checkNominalInside(const Parameter& p);

// Where a value over the box is judged (a substitution's range, a trim against its variable's): the
// nominal point first, then the corners of `used` (up to 2^8 of them) and 64 points of a fixed grid
// walk, exact rational points each.
std::vector<GiNaC::exmap> samplePoints(const std::vector<const Parameter*>& used);

// [Hecker, §3.2]: the classes of matrices the passes distinguish.
enum class EntryKind { Constant, Polynomial, Laurent, Rational };
const char* toString(EntryKind kind);

struct DescriptorSystem {
    GiNaC::matrix E, A, B, C, D;
};

// x_dot = f(x, u, rho), y = g(x, u, rho): states and inputs are parameters of the model (their
// roles say which); `trim` fixes some of them at the equilibrium by an expression in the others.
struct NonlinearSystem {
    std::vector<int> states, inputs;  // parameter indices
    std::vector<std::string> outputNames;
    GiNaC::exvector dynamics, outputs;            // f (one per state), g (one per output)
    std::vector<std::pair<int, GiNaC::ex>> trim;  // (state or input, its value at the equilibrium)
    bool fictitiousInput = false;                 // Eq. (11) has the column u_f = 1
};

class Model;

// A number given to the C++ API, exact whatever its type: text by the reader of the model files
// ("0.1" is 1/10; constants declared so far may be named), a double by its shortest round-trip
// decimal (0.1 is 1/10, as Python's repr writes it, not 0.1000000000000000055...), integers and
// GiNaC numerics as they are.
class Number {
public:
    Number(int value) : value_(GiNaC::numeric(value)) {}
    Number(long value) : value_(GiNaC::numeric(value)) {}
    Number(double value);
    Number(const char* text) : text_(text) {}
    Number(std::string text) : text_(std::move(text)) {}
    Number(const GiNaC::numeric& value) : value_(value) {}
    // InputError "WHERE \"TEXT\" is not a number" for text that is not one; a double nan or inf too.
    GiNaC::numeric in(const Model& model, const std::string& where) const;

private:
    std::optional<GiNaC::numeric> value_;
    std::string text_;
    bool finite_ = true;  // a double that is nan or infinite is no number
};

class Model {
public:
    explicit Model(std::string name = "model");

    void addParameter(const std::string& name, const Number& min = -1, const Number& max = 1);
    void addParameter(const std::string& name, const Number& min, const Number& max, const Number& nominal);
    // A constant from its exact text ("9.81" is 981/100) or from a number.
    void addConstant(const std::string& name, const Number& value);
    void addDefinition(const std::string& name, const std::string& value);
    // A parameter standing for `value` (in the parameters and substitutions declared so far, no
    // state or input), realized separately and substituted [Marcos et al., Lemma 2]. Its range is
    // the smallest and largest value found at the corners and at sample points of the box.
    void addSubstitution(const std::string& name, const std::string& value);
    void addSubstitution(const std::string& name, const GiNaC::ex& value);
    // Signals of a nonlinear model: declared like parameters (the nominal is the equilibrium's).
    void addState(const std::string& name, const Number& min, const Number& max, const Number& nominal);
    void addInput(const std::string& name, const Number& min, const Number& max, const Number& nominal);
    // x_eq or u_eq of a linearization: a parameter whose role says where it came from.
    void addEquilibrium(const std::string& name, const GiNaC::numeric& min, const GiNaC::numeric& max,
                        const GiNaC::numeric& nominal);
    // The equations, one (state, f) per state in any order and (name, g) per output; the model's
    // matrix becomes Eq. (11) of [Marcos et al., §3].
    void setDynamics(const std::vector<std::pair<std::string, std::string>>& dynamics,
                     const std::vector<std::pair<std::string, std::string>>& outputs = {});
    // A state or input at the equilibrium, as an expression in the others and the parameters.
    void addTrim(const std::string& variable, const std::string& value);
    void setMatrix(const std::vector<std::vector<std::string>>& entries);
    // A matrix of expressions in this model's symbols (those of parameters(), its substitutions kept).
    void setMatrix(const GiNaC::matrix& entries);
    void setSystem(const std::vector<std::vector<std::string>>& E, const std::vector<std::vector<std::string>>& A,
                   const std::vector<std::vector<std::string>>& B, const std::vector<std::vector<std::string>>& C,
                   const std::vector<std::vector<std::string>>& D);

    // Parses one expression with all names declared so far; `where` prefixes error messages.
    GiNaC::ex parse(const std::string& text, const std::string& where = "expression") const;
    // The same for a text that must be a real number (InputError "WHERE \"TEXT\" is not a number").
    GiNaC::numeric parseNumber(const std::string& text, const std::string& where) const;

    const std::string& name() const { return name_; }
    std::string source;
    std::string origin;                 // the file the model came from, for messages
    std::string matrixName = "matrix";  // what messages call the matrix ("the Jacobian")
    const std::vector<Parameter>& parameters() const { return parameters_; }
    bool hasSubstitutions() const;
    // Every substituted parameter replaced by its definition, recursively.
    GiNaC::ex expandSubstitutions(const GiNaC::ex& e) const;
    int parameterIndex(const GiNaC::ex& symbol) const;  // -1 when not a parameter
    int parameterIndex(const std::string& name) const;  // -1 when not a parameter
    std::vector<GiNaC::symbol> symbols() const;

    bool hasMatrix() const { return matrix_.has_value(); }
    // A model built piece by piece (C++, Python) may have nothing to realize yet: InputError unless it
    // has a matrix, a descriptor system or dynamics.
    void checkComplete() const;
    // The model's matrix, substitutions expanded: what the model means. Throws for descriptor models.
    const GiNaC::matrix& matrix() const;
    // The matrix as written, substituted parameters kept as symbols: what a method sees first.
    const GiNaC::matrix& structuredMatrix() const;
    const std::optional<NonlinearSystem>& nonlinear() const { return nonlinear_; }
    const std::optional<DescriptorSystem>& system() const { return system_; }
    std::string publishedJson;  // the `published` object, kept as text

    EntryKind classify(const GiNaC::ex& entry) const;

    // The checks before normalizing [Hecker, (2.31)]: every nominal value inside its range
    // (checkNominalInside) and every entry defined at the nominal point (exact); throws InputError
    // naming the first parameter or entry that fails.
    void checkNominalPoint() const;
    // No entry beyond the range of a double (2^1024, exactly) at the nominal point and every sample
    // point of the box: every realization and every check of it would overflow. InputError naming it.
    void checkRepresentable() const;

    // Well-posedness over the box: InputError naming the entry, the factor of its denominator and
    // a parameter point when a denominator vanishes in the (closed) box. Returns how it was decided:
    // "proven" (Sturm sequences, interval bounds) or what rests on samples.
    std::string checkPolesInBox() const;
    // The parameter box exactly, in model order.
    Box box() const;

private:
    // A model is one kind (matrix, descriptor system, nonlinear): InputError naming the kind it has
    // unless `free`. assignMatrix sets the matrix without the check (dynamics set their Eq. (11)).
    void requireOneKind(const std::string& kind, bool free) const;
    void assignMatrix(const GiNaC::matrix& entries);
    // The model's matrix, or each matrix of its descriptor system, with its label ("system E").
    void forEachMatrix(const std::function<void(const GiNaC::matrix&, const std::string&)>& visit) const;
    GiNaC::matrix parseMatrix(const std::vector<std::vector<std::string>>& rows, const std::string& label) const;
    void declare(const std::string& name, const GiNaC::ex& value, const char* what);
    void addVariable(const std::string& name, const GiNaC::numeric& min, const GiNaC::numeric& max,
                     const GiNaC::numeric& nominal, Role role);
    // "matrix entry (1,3)", or for a nonlinear model the equation and the column it sits in.
    std::string entryLabel(const std::string& label, unsigned row, unsigned col) const;

    std::string name_;
    std::vector<Parameter> parameters_;
    NameTable names_;
    std::optional<GiNaC::matrix> matrix_, structuredMatrix_;
    std::optional<DescriptorSystem> system_;
    std::optional<NonlinearSystem> nonlinear_;
};

// Reader limits: larger files or matrices are refused before any work.
constexpr std::uintmax_t kMaxModelFileBytes = 64u << 20;
constexpr std::size_t kMaxMatrixEntries = 100000;

// How a model file is read: `substitute` names definitions to be treated as substitutions
// (--substitute), `expand` substitutions to be treated as definitions (--expand; "all": every one).
struct ReadOptions {
    std::vector<std::string> substitute, expand;
};

// Reads a model file (the JSON model format of the README); errors name the file and the item.
Model readModelFile(const std::string& path, const ReadOptions& options = {});
Model readModelText(const std::string& json, const std::string& origin, const ReadOptions& options = {});

}  // namespace lfrc::cas
