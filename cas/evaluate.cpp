#include "lfrc/cas/evaluate.hpp"

#include <cmath>
#include <stdexcept>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"

namespace lfrc::cas {
using namespace GiNaC;

CompiledExpression::CompiledExpression(const ex& e, const std::vector<symbol>& parameters) {
    compile(e, parameters);
    std::size_t depth = 0;
    for (const auto& s : program_) {
        if (s.op == Op::Constant || s.op == Op::Parameter) ++depth;
        else if (s.op != Op::Power) depth -= s.index - 1;
        depth_ = std::max(depth_, depth);
    }
}

void CompiledExpression::compile(const ex& e, const std::vector<symbol>& parameters) {
    if (is_a<numeric>(e)) {
        const numeric& n = ex_to<numeric>(e);
        if (!n.is_real()) throw InputError("complex number in expression");
        program_.push_back({Op::Constant, static_cast<long double>(n.to_double()), 0});
        return;
    }
    if (is_a<symbol>(e)) {
        for (std::size_t i = 0; i < parameters.size(); ++i)
            if (e.is_equal(parameters[i])) {
                program_.push_back({Op::Parameter, 0, static_cast<int>(i)});
                return;
            }
        throw InputError("cannot evaluate: '" + ex_to<symbol>(e).get_name() + "' is not a parameter");
    }
    if (is_a<power>(e)) {
        compile(e.op(0), parameters);
        program_.push_back({Op::Power, 0, static_cast<int>(ex_to<numeric>(e.op(1)).to_long())});
        return;
    }
    if (is_a<add>(e) || is_a<mul>(e)) {
        // In canonical order: GiNaC's own order follows addresses, and the rounding of a sum
        // follows its order, so the value would change from run to run in the last bits.
        for (const auto& operand : sortedOperands(e)) compile(operand, parameters);
        program_.push_back({is_a<add>(e) ? Op::Add : Op::Mul, 0, static_cast<int>(e.nops())});
        return;
    }
    throw InputError("cannot evaluate a non-rational expression");
}

long double CompiledExpression::operator()(const std::vector<long double>& values) const {
    std::vector<long double> stack;
    stack.reserve(depth_ + 1);
    for (const auto& s : program_) {
        switch (s.op) {
            case Op::Constant: stack.push_back(s.value); break;
            case Op::Parameter: stack.push_back(values[s.index]); break;
            case Op::Power: {
                long double base = stack.back();
                long double r = 1;
                for (int k = std::abs(s.index); k > 0; --k) r *= base;
                stack.back() = s.index < 0 ? 1 / r : r;
                break;
            }
            case Op::Add:
            case Op::Mul: {
                long double acc = s.op == Op::Add ? 0 : 1;
                for (int k = 0; k < s.index; ++k) {
                    acc = s.op == Op::Add ? acc + stack.back() : acc * stack.back();
                    stack.pop_back();
                }
                stack.push_back(acc);
                break;
            }
        }
    }
    return stack.back();
}

CompiledMatrix::CompiledMatrix(const matrix& m, const std::vector<symbol>& parameters)
    : rows_(m.rows()), cols_(m.cols()) {
    for (unsigned i = 0; i < rows_; ++i)
        for (unsigned j = 0; j < cols_; ++j) entries_.emplace_back(m(i, j), parameters);
}

std::vector<long double> CompiledMatrix::operator()(const std::vector<long double>& values) const {
    std::vector<long double> out;
    out.reserve(entries_.size());
    for (const auto& e : entries_) out.push_back(e(values));
    return out;
}

}  // namespace lfrc::cas
