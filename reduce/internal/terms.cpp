#include "lfrc/reduce/internal/terms.hpp"

#include "lfrc/cas/error.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

bool TermMatrix::isZero() const {
    for (const auto& e : entries)
        if (!e.empty()) return false;
    return true;
}

TermMatrix termMatrix(const matrix& m, const std::vector<symbol>& parameters) {
    TermMatrix out(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            cas::Fraction f = cas::laurentOrFraction(m(i, j), parameters);
            LFRC_ASSERT(f.denominator == 1, "entry is not a Laurent polynomial");
            out.at(i, j) = cas::laurentTerms(f.numerator, parameters);
        }
    return out;
}

matrix expressions(const TermMatrix& m, const std::vector<symbol>& parameters) {
    matrix out(m.rows, m.cols);
    for (unsigned i = 0; i < m.rows; ++i)
        for (unsigned j = 0; j < m.cols; ++j) out(i, j) = cas::laurentExpression(m.at(i, j), parameters);
    return out;
}

Form leafForm(const TermMatrix& m, const std::vector<symbol>& parameters) {
    bool constant = true;
    for (const auto& e : m.entries)
        for (const auto& t : e)
            for (int k : t.exponents) constant &= k == 0;
    if (!constant) return Form::ofEntries(expressions(m, parameters));
    cas::RationalMatrix c = cas::RationalMatrix::Zero(m.rows, m.cols);
    for (unsigned i = 0; i < m.rows; ++i)
        for (unsigned j = 0; j < m.cols; ++j)
            for (const auto& t : m.at(i, j)) c(i, j) += cas::rationalOf(ex_to<numeric>(t.coefficient));
    return Form::ofExactConstant(c);
}

}  // namespace lfrc::reduce
