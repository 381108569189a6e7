// The rewritten form a pass hands to the realizer: a small tree whose leaves are matrices of
// expressions (each entry realized as written: sums in parallel, products in series) or constant
// matrices, joined by sums, products, concatenations and inverses.
#pragma once
#include <ginac/ginac.h>

#include "lfrc/cas/rational.hpp"

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace lfrc::reduce {

struct Form {
    enum class Kind {
        Entries,         // `entries`, realized entry by entry as written, then concatenated
        Constant,        // `constant`, a numeric matrix (order 0)
        Sum,             // parts[0] + parts[1] + ...
        Product,         // parts[0] * parts[1] * ...
        Columns,         // [parts[0] parts[1] ...]
        Rows,            // [parts[0]; parts[1]; ...]
        Inverse,         // parts[0]^-1
        ScalarIdentity,  // parts[0] (1 x 1) times I_size: Morton's c_i(delta) I_ri (3.11)
        LeftFraction,    // parts[0] = [N D], D of size `size`: D^-1 N [Hecker, Lemma 2.6]
        RightFraction,   // parts[0] = [N; D], D of size `size`: N D^-1 [Hecker, Lemma 2.7]
    };
    Kind kind = Kind::Entries;
    GiNaC::matrix entries;
    Eigen::MatrixXd constant;
    // The constant's exact value where it is known: built from the model's rational coefficients,
    // an integer matrix (selections), or an exact rank factorization (--exact). Empty after an SVD.
    std::optional<cas::RationalMatrix> exactConstant;
    std::vector<Form> parts;
    unsigned size = 0;  // ScalarIdentity, LeftFraction, RightFraction

    static Form ofEntries(const GiNaC::matrix& m);
    static Form ofConstant(const Eigen::MatrixXd& c);  // exact where every entry is an integer
    static Form ofExactConstant(const cas::RationalMatrix& c);
    static Form combine(Kind kind, std::vector<Form> parts);
    // The parts given one by one, each moved in where it is a temporary (a braced list {a, b} would
    // copy every part, its subtree whole, at every level of a decomposition).
    template <class... Parts, class = std::enable_if_t<(std::is_same_v<std::decay_t<Parts>, Form> && ...)>>
    static Form combine(Kind kind, Parts&&... parts) {
        std::vector<Form> list;
        list.reserve(sizeof...(parts));
        (list.push_back(std::forward<Parts>(parts)), ...);
        return combine(kind, std::move(list));
    }
    static Form scalarIdentity(Form scalar, unsigned size);
    static Form fraction(Kind kind, Form numeratorAndDenominator, unsigned size);
};

// The same form: kind, size, entries, constants and parts alike (a realization of either is the
// same LFR).
bool operator==(const Form& a, const Form& b);
inline bool operator!=(const Form& a, const Form& b) { return !(a == b); }

// L (c I_r) R for S = L R of rank r, with the scalar form c (Morton's step (3.11)); empty where S is
// zero. The factorization is the SVD's with `tolerance`, or exact over Q where the tolerance is 0
// (what --exact sets: nothing counts as zero but zero).
std::optional<Form> rankFactored(const cas::RationalMatrix& S, const Form& coefficient, double tolerance);

// Whether every constant of the form is known exactly (its realization can be exact).
bool isExact(const Form& form);

// Rows and columns of the matrix a form stands for.
std::pair<unsigned, unsigned> formSize(const Form& form);

// The order the realizer will give the form, per parameter, without building anything: each
// occurrence of a parameter counts once, a power by |exponent|.
std::vector<long> writtenOrder(const Form& form, const std::vector<GiNaC::symbol>& parameters);
std::vector<long> writtenOrder(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& parameters);
long totalWrittenOrder(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& parameters);
long totalWrittenOrder(const Form& form, const std::vector<GiNaC::symbol>& parameters);

// The matrix the form stands for, multiplied out exactly (constants converted from double).
GiNaC::matrix formMatrix(const Form& form);

// A readable rendering of the form (for --show-form).
std::string describe(const Form& form);

}  // namespace lfrc::reduce
