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

Lfr realizeSigned(const ex& e, double sign, const std::vector<symbol>& parameters, const NodeReduction& reduceNode);

// The node's realization reduced (--reduce-nodes), when it has parameters.
Lfr reducedNode(Lfr node, const NodeReduction& reduceNode) {
    return reduceNode && node.order() > 0 ? reduceNode(node) : node;
}

// The canonical version of base^|k| (cas::canonical); its sign goes into `coefficient`, so the
// realization does not depend on which sign GiNaC pulled out of a sum.
Lfr realizeCanonicalPower(const ex& base, long k, double& coefficient, const std::vector<symbol>& parameters,
                          const NodeReduction& reduceNode) {
    const int sign = cas::canonical(base).sign;
    if (std::labs(k) % 2 == 1) coefficient *= sign;
    Lfr b = realizeSigned(base, sign, parameters, reduceNode);
    return reducedNode(realize::power(b, static_cast<int>(std::labs(k))), reduceNode);
}

// sign * e, realized as written (each sum, product and power reduced by reduceNode when given).
Lfr realizeSigned(const ex& e, double sign, const std::vector<symbol>& parameters, const NodeReduction& reduceNode) {
    if (is_a<numeric>(e)) return scalarConstant(sign * ex_to<numeric>(e).to_double());
    if (is_a<symbol>(e)) return scale(sign, elementary(parameterOf(e, parameters)));
    if (is_a<GiNaC::add>(e)) {
        std::vector<Lfr> terms;
        for (const auto& t : cas::sortedOperands(e)) terms.push_back(realizeSigned(t, sign, parameters, reduceNode));
        return reducedNode(sum(terms), reduceNode);
    }
    if (is_a<GiNaC::mul>(e)) {
        // c * f with one factor f that is no power: f scaled, as if f were written with the sign.
        // GiNaC writes -z in a sum as z*(-1) in one run and as the term z with a minus in another:
        // the realization (and the nodes --reduce-nodes sees) must not depend on which.
        numeric c = 1;
        std::vector<ex> factors;
        for (const auto& f : e) {
            if (is_a<numeric>(f)) c *= ex_to<numeric>(f);
            else factors.push_back(f);
        }
        if (factors.size() == 1 && !is_a<GiNaC::power>(factors.front()))
            return realizeSigned(factors.front(), sign * c.to_double(), parameters, reduceNode);
    }
    double coefficient = sign;
    std::vector<Lfr> numerator, denominator;
    auto factor = [&](const ex& f) {
        if (is_a<numeric>(f)) coefficient *= ex_to<numeric>(f).to_double();
        else if (is_a<GiNaC::power>(f)) {
            const long k = ex_to<numeric>(f.op(1)).to_long();
            (k < 0 ? denominator : numerator)
                .push_back(realizeCanonicalPower(f.op(0), k, coefficient, parameters, reduceNode));
        } else numerator.push_back(realizeCanonicalPower(f, 1, coefficient, parameters, reduceNode));
    };
    if (is_a<GiNaC::mul>(e)) {
        for (const auto& f : cas::sortedOperands(e)) factor(f);
    } else if (is_a<GiNaC::power>(e)) {
        factor(e);
    } else {
        throw InputError("cannot realize a non-rational expression");
    }
    Lfr num = numerator.empty() ? scalarConstant(coefficient)
                                : scale(coefficient, reducedNode(realizeProduct(numerator), reduceNode));
    if (denominator.empty()) return num;
    return reducedNode(leftFraction(columns({num, reducedNode(realizeProduct(denominator), reduceNode)}), 1),
                       reduceNode);
}

}  // namespace

Lfr realizeExpression(const ex& e, const std::vector<symbol>& parameters) {
    return realizeSigned(e, 1.0, parameters, nullptr);
}

namespace {
Lfr realizeEntries(const matrix& entries, const std::vector<symbol>& parameters, const NodeReduction& reduceNode) {
    std::vector<Lfr> rowLfrs;
    for (unsigned i = 0; i < entries.rows(); ++i) {
        std::vector<Lfr> row;
        for (unsigned j = 0; j < entries.cols(); ++j)
            row.push_back(realizeSigned(entries(i, j), 1.0, parameters, reduceNode));
        rowLfrs.push_back(reduceNode ? reducedNode(mergeBlocks(columns(row)), reduceNode) : columns(row));
    }
    return mergeBlocks(rows(rowLfrs));
}
}  // namespace

Lfr realizeAsWritten(const matrix& entries, const std::vector<symbol>& parameters) {
    return realizeEntries(entries, parameters, nullptr);
}

namespace {

Lfr realizeNode(const reduce::Form& form, const LeafRealizer& leaf, const NodeReduction& reduceNode);

Lfr realizeParts(const reduce::Form& form, const LeafRealizer& leaf, const NodeReduction& reduceNode) {
    using Kind = reduce::Form::Kind;
    auto part = [&](std::size_t k) { return realizeNode(form.parts[k], leaf, reduceNode); };
    switch (form.kind) {
        case Kind::Entries: return leaf(form.entries);
        case Kind::Constant: return constantLfr(form.constant);
        case Kind::Inverse: return mergeBlocks(inverse(part(0)));
        case Kind::ScalarIdentity: return mergeBlocks(blockDiagonal(std::vector<Lfr>(form.size, part(0))));
        case Kind::LeftFraction: return mergeBlocks(leftFraction(part(0), form.size));
        case Kind::RightFraction: return mergeBlocks(rightFraction(part(0), form.size));
        default: break;
    }
    std::vector<Lfr> parts;
    for (std::size_t k = 0; k < form.parts.size(); ++k) parts.push_back(part(k));
    switch (form.kind) {
        case Kind::Sum: return mergeBlocks(sum(parts));
        case Kind::Product: return mergeBlocks(realizeProduct(parts));
        case Kind::Columns: return mergeBlocks(columns(parts));
        case Kind::Rows: return mergeBlocks(rows(parts));
        default: LFRC_ASSERT(false, "unknown form kind");
    }
}

Lfr realizeNode(const reduce::Form& form, const LeafRealizer& leaf, const NodeReduction& reduceNode) {
    return reducedNode(realizeParts(form, leaf, reduceNode), reduceNode);
}

}  // namespace

Lfr realizeForm(const reduce::Form& form, const std::vector<symbol>& parameters, long maxOrder) {
    return realizeForm(form, parameters, maxOrder, nullptr);
}

Lfr realizeForm(const reduce::Form& form, const std::vector<symbol>& parameters, long maxOrder,
                const NodeReduction& reduceNode) {
    const long total = reduce::totalWrittenOrder(form, parameters);
    if (total > maxOrder)
        throw InputError("the realization would have order " + std::to_string(total) + ", above the limit " +
                         std::to_string(maxOrder) + " (--max-order)");
    return realizeNode(
        form, [&](const matrix& entries) { return realizeEntries(entries, parameters, reduceNode); }, reduceNode);
}

Lfr realizeForm(const reduce::Form& form, const LeafRealizer& leaf) { return realizeNode(form, leaf, nullptr); }

}  // namespace lfrc::realize
