// Numeric evaluation of expressions at many parameter points: the expression tree is compiled
// once into a small stack program over long double (GiNaC's subs/evalf per point is far slower).
#pragma once
#include <ginac/ginac.h>

#include <vector>

namespace lfrc::cas {

class CompiledExpression {
public:
    CompiledExpression(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& parameters);
    long double operator()(const std::vector<long double>& values) const;

private:
    enum class Op { Constant, Parameter, Add, Mul, Power };
    struct Step {
        Op op;
        long double value;  // Constant
        int index;          // Parameter: its index; Add/Mul: operand count; Power: exponent
    };
    void compile(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& parameters);
    std::vector<Step> program_;
    std::size_t depth_ = 0;
};

// Evaluates every entry of a matrix.
class CompiledMatrix {
public:
    CompiledMatrix(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);
    std::vector<long double> operator()(const std::vector<long double>& values) const;  // row-major
    unsigned rows() const { return rows_; }
    unsigned cols() const { return cols_; }

private:
    unsigned rows_, cols_;
    std::vector<CompiledExpression> entries_;
};

}  // namespace lfrc::cas
