#include "realize/lfr/realize_form.hpp"

#include <numeric>

#include "cas/error.hpp"
#include "cas/expression.hpp"

namespace lfrc::realize {
using namespace GiNaC;

namespace {

Lfr scalarConstant(double c) { return constantLfr(MatrixXd::Constant(1, 1, c)); }

int parameterOf(const ex& s, const std::vector<symbol>& parameters) {
    for (std::size_t i = 0; i < parameters.size(); ++i)
        if (parameters[i] == s) return static_cast<int>(i);
    throw InputError("cannot realize: '" + ex_to<symbol>(s).get_name() + "' is not a parameter");
}

Lfr realizeProduct(const std::vector<Lfr>& factors) {
    Lfr out = factors.front();
    for (std::size_t k = 1; k < factors.size(); ++k) out = multiply(out, factors[k]);
    return out;
}

}  // namespace

namespace {

Lfr realizeSigned(const ex& e, double sign, const std::vector<symbol>& parameters);

// The canonical version of base^|k| (cas::canonical); its sign goes into `coefficient`, so the
// realization does not depend on which sign GiNaC pulled out of a sum.
Lfr realizeCanonicalPower(const ex& base, long k, double& coefficient, const std::vector<symbol>& parameters) {
    const int sign = cas::canonical(base).sign;
    if (std::labs(k) % 2 == 1) coefficient *= sign;
    Lfr b = realizeSigned(base, sign, parameters);
    return realize::power(b, static_cast<int>(std::labs(k)));
}

// sign * e, realized as written.
Lfr realizeSigned(const ex& e, double sign, const std::vector<symbol>& parameters) {
    if (is_a<numeric>(e)) return scalarConstant(sign * ex_to<numeric>(e).to_double());
    if (is_a<symbol>(e)) return scale(sign, elementary(parameterOf(e, parameters)));
    if (is_a<GiNaC::add>(e)) {
        std::vector<Lfr> terms;
        for (const auto& t : cas::sortedOperands(e)) terms.push_back(realizeSigned(t, sign, parameters));
        return sum(terms);
    }
    double coefficient = sign;
    std::vector<Lfr> numerator, denominator;
    auto factor = [&](const ex& f) {
        if (is_a<numeric>(f)) coefficient *= ex_to<numeric>(f).to_double();
        else if (is_a<GiNaC::power>(f)) {
            const long k = ex_to<numeric>(f.op(1)).to_long();
            (k < 0 ? denominator : numerator).push_back(realizeCanonicalPower(f.op(0), k, coefficient, parameters));
        } else numerator.push_back(realizeCanonicalPower(f, 1, coefficient, parameters));
    };
    if (is_a<GiNaC::mul>(e)) {
        for (const auto& f : cas::sortedOperands(e)) factor(f);
    } else if (is_a<GiNaC::power>(e)) {
        factor(e);
    } else {
        throw InputError("cannot realize a non-rational expression");
    }
    Lfr num = numerator.empty() ? scalarConstant(coefficient) : scale(coefficient, realizeProduct(numerator));
    if (denominator.empty()) return num;
    return leftFraction(columns({num, realizeProduct(denominator)}), 1);
}

}  // namespace

Lfr realizeExpression(const ex& e, const std::vector<symbol>& parameters) { return realizeSigned(e, 1.0, parameters); }

Lfr realizeAsWritten(const matrix& entries, const std::vector<symbol>& parameters) {
    std::vector<Lfr> rowLfrs;
    for (unsigned i = 0; i < entries.rows(); ++i) {
        std::vector<Lfr> row;
        for (unsigned j = 0; j < entries.cols(); ++j) row.push_back(realizeExpression(entries(i, j), parameters));
        rowLfrs.push_back(columns(row));
    }
    return mergeBlocks(rows(rowLfrs));
}

namespace {

Lfr realizeParts(const reduce::Form& form, const LeafRealizer& leaf) {
    using Kind = reduce::Form::Kind;
    switch (form.kind) {
        case Kind::Entries: return leaf(form.entries);
        case Kind::Constant: return constantLfr(form.constant);
        case Kind::Inverse: return mergeBlocks(inverse(realizeParts(form.parts[0], leaf)));
        case Kind::ScalarIdentity:
            return mergeBlocks(blockDiagonal(std::vector<Lfr>(form.size, realizeParts(form.parts[0], leaf))));
        case Kind::LeftFraction: return mergeBlocks(leftFraction(realizeParts(form.parts[0], leaf), form.size));
        case Kind::RightFraction: return mergeBlocks(rightFraction(realizeParts(form.parts[0], leaf), form.size));
        default: break;
    }
    std::vector<Lfr> parts;
    for (const auto& p : form.parts) parts.push_back(realizeParts(p, leaf));
    switch (form.kind) {
        case Kind::Sum: return mergeBlocks(sum(parts));
        case Kind::Product: return mergeBlocks(realizeProduct(parts));
        case Kind::Columns: return mergeBlocks(columns(parts));
        case Kind::Rows: return mergeBlocks(rows(parts));
        default: LFRC_ASSERT(false, "unknown form kind");
    }
}

}  // namespace

Lfr realizeForm(const reduce::Form& form, const std::vector<symbol>& parameters, long maxOrder) {
    const long total = reduce::totalWrittenOrder(form, parameters);
    if (total > maxOrder)
        throw InputError("the realization would have order " + std::to_string(total) + ", above the limit " +
                         std::to_string(maxOrder) + " (--max-order)");
    return realizeForm(form, [&parameters](const matrix& entries) { return realizeAsWritten(entries, parameters); });
}

Lfr realizeForm(const reduce::Form& form, const LeafRealizer& leaf) { return realizeParts(form, leaf); }

}  // namespace lfrc::realize
