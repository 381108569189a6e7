#include "reduce/direct.hpp"

#include "cas/laurent.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

Form directForm(const matrix& m, const std::vector<symbol>& parameters) {
    matrix out(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            cas::Fraction f = cas::laurentOrFraction(m(i, j), parameters);
            out(i, j) = f.denominator == 1 ? f.numerator : f.numerator * pow(f.denominator, -1);
        }
    return Form::ofEntries(out);
}

Form writtenForm(const matrix& m) { return Form::ofEntries(m); }

}  // namespace lfrc::reduce
