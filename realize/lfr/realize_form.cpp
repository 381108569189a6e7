#include "lfrc/realize/lfr/realize_form.hpp"

#include <numeric>
#include <type_traits>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"

namespace lfrc::realize {
using namespace GiNaC;

namespace {

// The form's numbers in the realization's scalar: doubles, or exact rationals (--exact).
template <class S>
S scalarOf(const numeric& x) {
    if constexpr (std::is_same_v<S, double>) return x.to_double();
    else return cas::rationalOf(x);
}

template <class S>
BasicLfr<S> scalarConstant(const S& c) {
    return constantLfr<S>(MatrixOf<S>::Constant(1, 1, c));
}

template <class S>
BasicLfr<S> constantOf(const reduce::Form& form) {
    if constexpr (std::is_same_v<S, double>) return constantLfr(form.constant);
    else {
        if (!form.exactConstant)
            throw InputError("the form holds a constant known only in floating point (an SVD's factor): no exact LFR");
        return constantLfr<S>(*form.exactConstant);
    }
}

template <class S>
using NodeReductionOf = std::function<BasicLfr<S>(const BasicLfr<S>&)>;

int parameterOf(const ex& s, const std::vector<symbol>& parameters) {
    for (std::size_t i = 0; i < parameters.size(); ++i)
        if (s.is_equal(parameters[i])) return static_cast<int>(i);
    throw InputError("cannot realize: '" + ex_to<symbol>(s).get_name() + "' is not a parameter");
}

template <class S>
BasicLfr<S> realizeProduct(const std::vector<BasicLfr<S>>& factors) {
    BasicLfr<S> out = factors.front();
    for (std::size_t k = 1; k < factors.size(); ++k) out = multiply(out, factors[k]);
    return out;
}

}  // namespace

namespace {

template <class S>
BasicLfr<S> realizeSigned(const ex& e, S sign, const std::vector<symbol>& parameters,
                          const NodeReductionOf<S>& reduceNode);

// The node's realization reduced (--reduce-nodes), when it has parameters.
template <class S>
BasicLfr<S> reducedNode(BasicLfr<S> node, const NodeReductionOf<S>& reduceNode) {
    return reduceNode && node.order() > 0 ? reduceNode(node) : node;
}

// The canonical version of base^|k| (cas::canonical); its sign goes into `coefficient`, so the
// realization does not depend on which sign GiNaC pulled out of a sum.
template <class S>
BasicLfr<S> realizeCanonicalPower(const ex& base, long k, S& coefficient, const std::vector<symbol>& parameters,
                                  const NodeReductionOf<S>& reduceNode) {
    const int sign = cas::canonical(base).sign;
    if (std::labs(k) % 2 == 1) coefficient *= S(sign);
    BasicLfr<S> b = realizeSigned(base, S(sign), parameters, reduceNode);
    return reducedNode(realize::power(b, static_cast<int>(std::labs(k))), reduceNode);
}

// sign * e, realized as written (each sum, product and power reduced by reduceNode when given).
template <class S>
BasicLfr<S> realizeSigned(const ex& e, S sign, const std::vector<symbol>& parameters,
                          const NodeReductionOf<S>& reduceNode) {
    if (is_a<numeric>(e)) return scalarConstant<S>(sign * scalarOf<S>(ex_to<numeric>(e)));
    if (is_a<symbol>(e)) return scale(sign, elementary<S>(parameterOf(e, parameters)));
    if (is_a<GiNaC::add>(e)) {
        std::vector<BasicLfr<S>> terms;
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
            return realizeSigned(factors.front(), S(sign * scalarOf<S>(c)), parameters, reduceNode);
    }
    S coefficient = sign;
    std::vector<BasicLfr<S>> numerator, denominator;
    auto factor = [&](const ex& f) {
        if (is_a<numeric>(f)) coefficient *= scalarOf<S>(ex_to<numeric>(f));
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
    BasicLfr<S> num = numerator.empty() ? scalarConstant<S>(coefficient)
                                        : scale(coefficient, reducedNode(realizeProduct(numerator), reduceNode));
    if (denominator.empty()) return num;
    return reducedNode(leftFraction(columns<S>({num, reducedNode(realizeProduct(denominator), reduceNode)}), 1),
                       reduceNode);
}

}  // namespace

Lfr realizeExpression(const ex& e, const std::vector<symbol>& parameters) {
    return realizeSigned<double>(e, 1.0, parameters, nullptr);
}

namespace {
template <class S>
BasicLfr<S> realizeEntries(const matrix& entries, const std::vector<symbol>& parameters,
                           const NodeReductionOf<S>& reduceNode) {
    std::vector<BasicLfr<S>> rowLfrs;
    for (unsigned i = 0; i < entries.rows(); ++i) {
        std::vector<BasicLfr<S>> row;
        for (unsigned j = 0; j < entries.cols(); ++j)
            row.push_back(realizeSigned(entries(i, j), S(1), parameters, reduceNode));
        rowLfrs.push_back(reduceNode ? reducedNode(mergeBlocks(columns(row)), reduceNode) : columns(row));
    }
    return mergeBlocks(rows(rowLfrs));
}
}  // namespace

Lfr realizeAsWritten(const matrix& entries, const std::vector<symbol>& parameters) {
    return realizeEntries<double>(entries, parameters, nullptr);
}

namespace {

template <class S>
using LeafRealizerOf = std::function<BasicLfr<S>(const matrix& entries)>;

template <class S>
BasicLfr<S> realizeNode(const reduce::Form& form, const LeafRealizerOf<S>& leaf, const NodeReductionOf<S>& reduceNode);

template <class S>
BasicLfr<S> realizeParts(const reduce::Form& form, const LeafRealizerOf<S>& leaf,
                         const NodeReductionOf<S>& reduceNode) {
    using Kind = reduce::Form::Kind;
    auto part = [&](std::size_t k) { return realizeNode(form.parts[k], leaf, reduceNode); };
    switch (form.kind) {
        case Kind::Entries: return leaf(form.entries);
        case Kind::Constant: return constantOf<S>(form);
        case Kind::Inverse: return mergeBlocks(inverse(part(0)));
        case Kind::ScalarIdentity: return mergeBlocks(blockDiagonal(std::vector<BasicLfr<S>>(form.size, part(0))));
        case Kind::LeftFraction: return mergeBlocks(leftFraction(part(0), form.size));
        case Kind::RightFraction: return mergeBlocks(rightFraction(part(0), form.size));
        default: break;
    }
    std::vector<BasicLfr<S>> parts;
    for (std::size_t k = 0; k < form.parts.size(); ++k) parts.push_back(part(k));
    switch (form.kind) {
        case Kind::Sum: return mergeBlocks(sum(parts));
        case Kind::Product: return mergeBlocks(realizeProduct(parts));
        case Kind::Columns: return mergeBlocks(columns(parts));
        case Kind::Rows: return mergeBlocks(rows(parts));
        default: LFRC_ASSERT(false, "unknown form kind");
    }
}

template <class S>
BasicLfr<S> realizeNode(const reduce::Form& form, const LeafRealizerOf<S>& leaf, const NodeReductionOf<S>& reduceNode) {
    return reducedNode(realizeParts(form, leaf, reduceNode), reduceNode);
}

void checkWrittenOrder(const reduce::Form& form, const std::vector<symbol>& parameters, long maxOrder) {
    const long total = reduce::totalWrittenOrder(form, parameters);
    if (total > maxOrder)
        throw OptionError("the realization would have order " + std::to_string(total) + ", above the limit " +
                          std::to_string(maxOrder) + " ({max-order})");
}

}  // namespace

Lfr realizeForm(const reduce::Form& form, const std::vector<symbol>& parameters, long maxOrder) {
    return realizeForm(form, parameters, maxOrder, nullptr);
}

Lfr realizeForm(const reduce::Form& form, const std::vector<symbol>& parameters, long maxOrder,
                const NodeReduction& reduceNode) {
    checkWrittenOrder(form, parameters, maxOrder);
    return realizeNode<double>(
        form, [&](const matrix& entries) { return realizeEntries<double>(entries, parameters, reduceNode); },
        reduceNode);
}

Lfr realizeForm(const reduce::Form& form, const LeafRealizer& leaf) { return realizeNode<double>(form, leaf, nullptr); }

ExactLfr realizeFormExactly(const reduce::Form& form, const std::vector<symbol>& parameters, long maxOrder) {
    checkWrittenOrder(form, parameters, maxOrder);
    return realizeNode<cas::Rational>(
        form, [&](const matrix& entries) { return realizeEntries<cas::Rational>(entries, parameters, nullptr); },
        nullptr);
}

}  // namespace lfrc::realize
