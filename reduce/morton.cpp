// [Hecker, §3.4.1]: Morton's method and its extension to rational coefficient functions (Hecker's ref. [21]).
#include <map>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/linear_algebra.hpp"
#include "lfrc/reduce/internal/terms.hpp"
#include "lfrc/reduce/morton.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {
// L (c I_r) R from the rank factorization of S; nothing when S is zero.
void addRankFactorization(const cas::RationalMatrix& S, const Form& coefficient, double tolerance,
                          std::vector<Form>& parts) {
    if (auto factored = rankFactored(S, coefficient, tolerance)) parts.push_back(std::move(*factored));
}
}  // namespace

Form mortonForm(const matrix& m, const std::vector<symbol>& parameters, double tolerance) {
    const unsigned p = m.rows(), q = m.cols();
    struct Group {
        ex function;
        cas::RationalMatrix matrix;
    };
    std::map<std::string, Group> groups;  // ordered by key: the same order on every run
    cas::RationalMatrix constant = cas::RationalMatrix::Zero(p, q);
    auto add = [&](const ex& function, const numeric& coefficient, unsigned i, unsigned j) {
        const std::string key = cas::canonicalKey(function);
        auto [it, fresh] = groups.try_emplace(key, Group{function, cas::RationalMatrix::Zero(p, q)});
        it->second.matrix(i, j) += cas::rationalOf(coefficient);
    };
    for (unsigned i = 0; i < p; ++i)
        for (unsigned j = 0; j < q; ++j) {
            cas::Fraction f = cas::laurentOrFraction(m(i, j), parameters);
            if (f.denominator == 1) {
                for (const auto& t : cas::laurentTerms(f.numerator, parameters)) {
                    cas::LaurentTerm unit{1, t.exponents};
                    bool isConstant = std::all_of(t.exponents.begin(), t.exponents.end(), [](int k) { return k == 0; });
                    if (isConstant) constant(i, j) += cas::rationalOf(ex_to<numeric>(t.coefficient));
                    else add(cas::laurentExpression({unit}, parameters), ex_to<numeric>(t.coefficient), i, j);
                }
                continue;
            }
            // A rational entry: itself over its leading numeric coefficient.
            const numeric lead = f.numerator.integer_content() * cas::canonical(f.numerator).sign;
            ex unitFunction = (f.numerator / lead) * pow(f.denominator, -1);
            add(unitFunction, lead, i, j);
        }
    std::vector<Form> parts;
    if (!constant.isZero()) parts.push_back(Form::ofExactConstant(constant));
    for (const auto& [key, group] : groups)
        addRankFactorization(group.matrix, Form::ofEntries(matrix{{group.function}}), tolerance, parts);
    if (parts.empty()) return Form::ofExactConstant(constant);
    return parts.size() == 1 ? std::move(parts[0]) : Form::combine(Form::Kind::Sum, std::move(parts));
}

Form mortonForm(const matrix& m, const std::vector<symbol>& parameters, const std::vector<ex>& functions,
                double tolerance) {
    const unsigned p = m.rows(), q = m.cols();
    std::vector<cas::RationalMatrix> G(functions.size() + 1,
                                       cas::RationalMatrix::Zero(p, q));  // G[0]: the constant part
    for (unsigned i = 0; i < p; ++i)
        for (unsigned j = 0; j < q; ++j) {
            // m(i,j) - a_0 - sum a_k c_k == 0 as a Laurent polynomial: linear equations in the a_k.
            lst unknowns;
            std::vector<symbol> a(functions.size() + 1);
            ex residual = m(i, j) - a[0];
            unknowns.append(a[0]);
            for (std::size_t k = 0; k < functions.size(); ++k) {
                residual -= a[k + 1] * functions[k];
                unknowns.append(a[k + 1]);
            }
            std::vector<symbol> all = parameters;
            all.insert(all.end(), a.begin(), a.end());
            cas::Fraction f = cas::laurentOrFraction(residual, parameters);
            lst equations;
            if (f.denominator != 1)
                throw InputError("Morton: entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                                 ") is not a Laurent polynomial");
            for (const auto& t : cas::laurentTerms(f.numerator, parameters)) equations.append(t.coefficient == 0);
            ex solution;
            try {
                solution = lsolve(equations, unknowns);
            } catch (const std::exception&) {
                solution = lst{};
            }
            if (solution.nops() != unknowns.nops())
                throw InputError("Morton: entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                                 ") is not a constant combination of the given coefficient functions");
            for (std::size_t k = 0; k <= functions.size(); ++k) {
                ex value = unknowns.op(k).subs(solution);
                if (!is_a<numeric>(value)) value = 0;  // undetermined: the functions are dependent
                G[k](i, j) = cas::rationalOf(ex_to<numeric>(value));
            }
        }
    std::vector<Form> parts;
    if (!G[0].isZero()) parts.push_back(Form::ofExactConstant(G[0]));
    for (std::size_t k = 0; k < functions.size(); ++k)
        addRankFactorization(G[k + 1], Form::ofEntries(matrix{{functions[k]}}), tolerance, parts);
    if (parts.empty()) return Form::ofExactConstant(G[0]);
    return parts.size() == 1 ? std::move(parts[0]) : Form::combine(Form::Kind::Sum, std::move(parts));
}

Rewritten morton(const matrix& m, const PassOptions& options) {
    if (options.coefficients.empty()) return {mortonForm(m, options.parameters, options.svdTolerance), {}};
    return {mortonForm(m, options.parameters, options.coefficients, options.svdTolerance), {}};
}

}  // namespace lfrc::reduce
