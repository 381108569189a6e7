#include "lfrc/reduce/direct.hpp"

#include "lfrc/cas/laurent.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

ex expandedEntry(const ex& entry, const std::vector<symbol>& parameters) {
    cas::Fraction f = cas::laurentOrFraction(entry, parameters);
    return f.denominator == 1 ? f.numerator : f.numerator * pow(f.denominator, -1);
}

Form directForm(const matrix& m, const std::vector<symbol>& parameters) {
    matrix out(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) out(i, j) = expandedEntry(m(i, j), parameters);
    return Form::ofEntries(out);
}

Form writtenForm(const matrix& m) { return Form::ofEntries(m); }

Rewritten none(const matrix& m, const PassOptions& options) { return {directForm(m, options.parameters), {}}; }

Rewritten written(const matrix& m, const PassOptions&) { return {writtenForm(m), {}}; }

}  // namespace lfrc::reduce
