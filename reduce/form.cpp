#include "lfrc/reduce/form.hpp"

#include <cln/cln.h>

#include <algorithm>
#include <numeric>
#include <sstream>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/linear_algebra.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

Form Form::ofEntries(const matrix& m) {
    Form f;
    f.kind = Kind::Entries;
    f.entries = m;
    return f;
}

Form Form::ofConstant(const Eigen::MatrixXd& c) {
    Form f;
    f.kind = Kind::Constant;
    f.constant = c;
    if ((c.array() == c.array().round()).all())
        f.exactConstant = c.unaryExpr([](double x) { return cas::rationalOf(x); });
    return f;
}

Form Form::ofExactConstant(const cas::RationalMatrix& c) {
    Form f;
    f.kind = Kind::Constant;
    f.constant = cas::toDouble(c);
    f.exactConstant = c;
    return f;
}

std::optional<Form> rankFactored(const cas::RationalMatrix& S, const Form& coefficient, double tolerance) {
    Form left, right;
    if (tolerance == 0) {
        const cas::ExactRankFactorization LR = cas::exactRankFactorization(S);
        left = Form::ofExactConstant(LR.left);
        right = Form::ofExactConstant(LR.right);
    } else {
        const cas::RankFactorization LR = cas::rankFactorization(cas::toDouble(S), tolerance);
        left = Form::ofConstant(LR.left);
        right = Form::ofConstant(LR.right);
    }
    const auto r = static_cast<unsigned>(left.constant.cols());
    if (r == 0) return std::nullopt;
    return Form::combine(Form::Kind::Product, std::move(left), Form::scalarIdentity(coefficient, r), std::move(right));
}

bool isExact(const Form& form) {
    if (form.kind == Form::Kind::Constant) return form.exactConstant.has_value();
    return std::all_of(form.parts.begin(), form.parts.end(), [](const Form& part) { return isExact(part); });
}

Form Form::combine(Kind kind, std::vector<Form> parts) {
    if (parts.empty()) LFRC_ASSERT(!parts.empty(), "a combined form needs at least one part");
    Form f;
    f.kind = kind;
    f.parts = std::move(parts);
    return f;
}

bool operator==(const Form& a, const Form& b) {
    if (a.kind != b.kind || a.size != b.size || a.parts != b.parts) return false;
    if (a.entries.rows() != b.entries.rows() || a.entries.cols() != b.entries.cols()) return false;
    for (unsigned k = 0; k < a.entries.nops(); ++k)
        if (!a.entries.op(k).is_equal(b.entries.op(k))) return false;
    const auto sameMatrix = [](const auto& x, const auto& y) {
        return x.rows() == y.rows() && x.cols() == y.cols() && x == y;
    };
    if (!sameMatrix(a.constant, b.constant) || a.exactConstant.has_value() != b.exactConstant.has_value()) return false;
    return !a.exactConstant || sameMatrix(*a.exactConstant, *b.exactConstant);
}

Form Form::scalarIdentity(Form scalar, unsigned size) {
    Form f = combine(Kind::ScalarIdentity, std::move(scalar));
    f.size = size;
    return f;
}

Form Form::fraction(Kind kind, Form numeratorAndDenominator, unsigned size) {
    Form f = combine(kind, std::move(numeratorAndDenominator));
    f.size = size;
    return f;
}

std::pair<unsigned, unsigned> formSize(const Form& form) {
    switch (form.kind) {
        case Form::Kind::Entries: return {form.entries.rows(), form.entries.cols()};
        case Form::Kind::Constant: return {unsigned(form.constant.rows()), unsigned(form.constant.cols())};
        case Form::Kind::Sum:
        case Form::Kind::Inverse: return formSize(form.parts[0]);
        case Form::Kind::ScalarIdentity: return {form.size, form.size};
        case Form::Kind::LeftFraction: return {form.size, formSize(form.parts[0]).second - form.size};
        case Form::Kind::RightFraction: return {formSize(form.parts[0]).first - form.size, form.size};
        case Form::Kind::Product: return {formSize(form.parts.front()).first, formSize(form.parts.back()).second};
        case Form::Kind::Columns:
        case Form::Kind::Rows: {
            auto size = formSize(form.parts[0]);
            for (std::size_t i = 1; i < form.parts.size(); ++i) {
                auto s = formSize(form.parts[i]);
                (form.kind == Form::Kind::Columns ? size.second : size.first) +=
                    form.kind == Form::Kind::Columns ? s.second : s.first;
            }
            return size;
        }
    }
    return {0, 0};
}

namespace {
// The written order of e, times `weight`, added to `order` (one vector for the whole walk: it runs
// for every candidate of every search). Symbols compared by is_equal: `==` builds a relational.
void addWrittenOrder(const ex& e, const std::vector<symbol>& parameters, long weight, std::vector<long>& order) {
    if (is_exactly_a<numeric>(e)) return;
    if (is_a<symbol>(e)) {
        for (std::size_t i = 0; i < parameters.size(); ++i)
            if (e.is_equal(parameters[i])) order[i] += weight;
        return;
    }
    if (is_a<power>(e)) {
        addWrittenOrder(e.op(0), parameters, weight * std::labs(ex_to<numeric>(e.op(1)).to_long()), order);
        return;
    }
    for (const auto& operand : e) addWrittenOrder(operand, parameters, weight, order);
}

void addWrittenOrder(const Form& form, const std::vector<symbol>& parameters, long weight, std::vector<long>& order) {
    if (form.kind == Form::Kind::ScalarIdentity) weight *= form.size;
    if (form.kind == Form::Kind::Entries)
        for (unsigned k = 0; k < form.entries.nops(); ++k)
            addWrittenOrder(form.entries.op(k), parameters, weight, order);
    for (const auto& part : form.parts) addWrittenOrder(part, parameters, weight, order);
}
}  // namespace

std::vector<long> writtenOrder(const ex& e, const std::vector<symbol>& parameters) {
    std::vector<long> order(parameters.size(), 0);
    addWrittenOrder(e, parameters, 1, order);
    return order;
}

long totalWrittenOrder(const ex& e, const std::vector<symbol>& parameters) {
    auto order = writtenOrder(e, parameters);
    return std::accumulate(order.begin(), order.end(), 0L);
}

long totalWrittenOrder(const Form& form, const std::vector<symbol>& parameters) {
    auto order = writtenOrder(form, parameters);
    return std::accumulate(order.begin(), order.end(), 0L);
}

std::vector<long> writtenOrder(const Form& form, const std::vector<symbol>& parameters) {
    std::vector<long> order(parameters.size(), 0);
    addWrittenOrder(form, parameters, 1, order);
    return order;
}

namespace {
matrix constantMatrix(const Eigen::MatrixXd& c) {
    matrix m(c.rows(), c.cols());
    for (Eigen::Index i = 0; i < c.rows(); ++i)
        for (Eigen::Index j = 0; j < c.cols(); ++j) m(i, j) = numeric(cln::cl_N(cln::rationalize(cln::cl_DF(c(i, j)))));
    return m;
}
}  // namespace

matrix formMatrix(const Form& form) {
    switch (form.kind) {
        case Form::Kind::Entries: return form.entries;
        case Form::Kind::Constant: {
            if (!form.exactConstant) return constantMatrix(form.constant);
            matrix m(form.constant.rows(), form.constant.cols());
            for (Eigen::Index i = 0; i < form.constant.rows(); ++i)
                for (Eigen::Index j = 0; j < form.constant.cols(); ++j)
                    m(i, j) = cas::numericOf((*form.exactConstant)(i, j));
            return m;
        }
        case Form::Kind::Inverse: return formMatrix(form.parts[0]).inverse();
        case Form::Kind::ScalarIdentity: {
            matrix m(form.size, form.size);
            ex c = formMatrix(form.parts[0])(0, 0);
            for (unsigned i = 0; i < form.size; ++i) m(i, i) = c;
            return m;
        }
        case Form::Kind::LeftFraction:
        case Form::Kind::RightFraction: {
            matrix nd = formMatrix(form.parts[0]);
            const unsigned p = form.size;
            const bool left = form.kind == Form::Kind::LeftFraction;
            matrix N(left ? nd.rows() : nd.rows() - p, left ? nd.cols() - p : nd.cols()), D(p, p);
            for (unsigned i = 0; i < nd.rows(); ++i)
                for (unsigned j = 0; j < nd.cols(); ++j) {
                    if (left) (j < N.cols() ? N(i, j) : D(i, j - N.cols())) = nd(i, j);
                    else (i < N.rows() ? N(i, j) : D(i - N.rows(), j)) = nd(i, j);
                }
            return left ? D.inverse().mul(N) : N.mul(D.inverse());
        }
        default: break;
    }
    matrix acc = formMatrix(form.parts[0]);
    for (std::size_t k = 1; k < form.parts.size(); ++k) {
        matrix next = formMatrix(form.parts[k]);
        if (form.kind == Form::Kind::Sum) acc = acc.add(next);
        else if (form.kind == Form::Kind::Product) acc = acc.mul(next);
        else {
            bool columns = form.kind == Form::Kind::Columns;
            matrix joined(columns ? acc.rows() : acc.rows() + next.rows(),
                          columns ? acc.cols() + next.cols() : acc.cols());
            for (unsigned i = 0; i < joined.rows(); ++i)
                for (unsigned j = 0; j < joined.cols(); ++j) {
                    bool first = columns ? j < acc.cols() : i < acc.rows();
                    joined(i, j) = first ? acc(i, j) : columns ? next(i, j - acc.cols()) : next(i - acc.rows(), j);
                }
            acc = joined;
        }
    }
    return acc;
}

std::string describe(const Form& form) {
    std::ostringstream os;
    switch (form.kind) {
        case Form::Kind::Entries: {
            if (form.entries.rows() * form.entries.cols() == 1) return cas::toText(form.entries(0, 0));
            os << "[";
            for (unsigned i = 0; i < form.entries.rows(); ++i) {
                os << (i ? "; " : "");
                for (unsigned j = 0; j < form.entries.cols(); ++j)
                    os << (j ? ", " : "") << cas::toText(form.entries(i, j));
            }
            os << "]";
            return os.str();
        }
        case Form::Kind::Constant: {
            Eigen::IOFormat fmt(6, Eigen::DontAlignCols, ", ", "; ", "", "", "[", "]");
            os << form.constant.format(fmt);
            return os.str();
        }
        case Form::Kind::Inverse: return "(" + describe(form.parts[0]) + ")^-1";
        case Form::Kind::ScalarIdentity: return "(" + describe(form.parts[0]) + ")*I" + std::to_string(form.size);
        case Form::Kind::LeftFraction: return "leftfraction(" + describe(form.parts[0]) + ")";
        case Form::Kind::RightFraction: return "rightfraction(" + describe(form.parts[0]) + ")";
        default: break;
    }
    const char* sep = form.kind == Form::Kind::Sum       ? " + "
                      : form.kind == Form::Kind::Product ? " * "
                      : form.kind == Form::Kind::Columns ? ", "
                                                         : "; ";
    const bool bracket = form.kind == Form::Kind::Columns || form.kind == Form::Kind::Rows;
    os << (bracket ? "[" : "(");
    for (std::size_t k = 0; k < form.parts.size(); ++k) os << (k ? sep : "") << describe(form.parts[k]);
    os << (bracket ? "]" : ")");
    return os.str();
}

}  // namespace lfrc::reduce
