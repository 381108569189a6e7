#include "realize/realize.hpp"

#include <numeric>

#include "cas/error.hpp"
#include "cas/expression.hpp"

namespace lfrc {
using namespace GiNaC;

namespace {

Lfr scalarConstant(double c) { return constantLfr(MatrixXd::Constant(1, 1, c)); }

int parameterOf(const ex& s, const std::vector<symbol>& parameters) {
    for (std::size_t i = 0; i < parameters.size(); ++i)
        if (parameters[i] == s) return static_cast<int>(i);
    throw Error("cannot realize: '" + ex_to<symbol>(s).get_name() + "' is not a parameter");
}

Lfr realizeProduct(const std::vector<Lfr>& factors) {
    Lfr out = factors.front();
    for (std::size_t k = 1; k < factors.size(); ++k) out = multiply(out, factors[k]);
    return out;
}

}  // namespace

Lfr realizeExpression(const ex& e, const std::vector<symbol>& parameters) {
    if (is_a<numeric>(e)) return scalarConstant(ex_to<numeric>(e).to_double());
    if (is_a<symbol>(e)) return elementary(parameterOf(e, parameters));
    if (is_a<GiNaC::add>(e)) {
        std::vector<Lfr> terms;
        for (const auto& t : cas::sortedOperands(e)) terms.push_back(realizeExpression(t, parameters));
        return sum(terms);
    }
    if (is_a<GiNaC::power>(e)) {
        const long k = ex_to<numeric>(e.op(1)).to_long();
        if (k < 0) return inverse(realizeExpression(pow(e.op(0), -k), parameters));
        return lfrc::power(realizeExpression(e.op(0), parameters), static_cast<int>(k));
    }
    if (is_a<GiNaC::mul>(e)) {
        double coefficient = 1;
        std::vector<Lfr> numerator, denominator;
        for (const auto& f : cas::sortedOperands(e)) {
            if (is_a<numeric>(f)) coefficient *= ex_to<numeric>(f).to_double();
            else if (is_a<GiNaC::power>(f) && ex_to<numeric>(f.op(1)) < 0)
                denominator.push_back(realizeExpression(pow(f.op(0), -f.op(1)), parameters));
            else numerator.push_back(realizeExpression(f, parameters));
        }
        Lfr num = numerator.empty() ? scalarConstant(coefficient) : scale(coefficient, realizeProduct(numerator));
        if (denominator.empty()) return num;
        return leftFraction(columns({num, realizeProduct(denominator)}), 1);
    }
    throw Error("cannot realize a non-rational expression");
}

Lfr realizeForm(const reduce::Form& form, const std::vector<symbol>& parameters, long maxOrder) {
    auto order = reduce::writtenOrder(form, parameters);
    long total = std::accumulate(order.begin(), order.end(), 0L);
    if (total > maxOrder)
        throw Error("the realization would have order " + std::to_string(total) + ", above the limit " +
                    std::to_string(maxOrder) + " (--max-order)");
    using Kind = reduce::Form::Kind;
    switch (form.kind) {
        case Kind::Entries: {
            std::vector<Lfr> rowLfrs;
            for (unsigned i = 0; i < form.entries.rows(); ++i) {
                std::vector<Lfr> entries;
                for (unsigned j = 0; j < form.entries.cols(); ++j) entries.push_back(realizeExpression(form.entries(i, j), parameters));
                rowLfrs.push_back(columns(entries));
            }
            return mergeBlocks(rows(rowLfrs));
        }
        case Kind::Constant: return constantLfr(form.constant);
        case Kind::Inverse: return mergeBlocks(inverse(realizeForm(form.parts[0], parameters, maxOrder)));
        default: break;
    }
    std::vector<Lfr> parts;
    for (const auto& p : form.parts) parts.push_back(realizeForm(p, parameters, maxOrder));
    switch (form.kind) {
        case Kind::Sum: return mergeBlocks(sum(parts));
        case Kind::Product: return mergeBlocks(realizeProduct(parts));
        case Kind::Columns: return mergeBlocks(columns(parts));
        case Kind::Rows: return mergeBlocks(rows(parts));
        default: throw Error("internal: unknown form");
    }
}

}  // namespace lfrc
