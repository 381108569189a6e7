// Section 3.4.1: Morton's method and its extension to rational coefficient functions [21].
#include <map>

#include "cas/expression.hpp"
#include "reduce/matrix.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {
// L (c I_r) R from the SVD of S; an empty form list when S is zero.
void addRankFactorization(const Eigen::MatrixXd& S, const Form& coefficient, double tolerance, std::vector<Form>& parts) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(S, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const auto& sigma = svd.singularValues();
    Eigen::Index r = 0;
    while (r < sigma.size() && sigma(r) > tolerance * sigma(0)) ++r;
    if (r == 0) return;
    Eigen::MatrixXd L = svd.matrixU().leftCols(r) * sigma.head(r).asDiagonal();
    Eigen::MatrixXd R = svd.matrixV().leftCols(r).transpose();
    parts.push_back(Form::combine(Form::Kind::Product, {Form::ofConstant(L), Form::scalarIdentity(coefficient, r),
                                                        Form::ofConstant(R)}));
}
}  // namespace

Form mortonForm(const matrix& m, const std::vector<symbol>& parameters, double tolerance) {
    const unsigned p = m.rows(), q = m.cols();
    struct Group {
        ex function;
        Eigen::MatrixXd matrix;
    };
    std::map<std::string, Group> groups;  // ordered by key: the same order on every run
    Eigen::MatrixXd constant = Eigen::MatrixXd::Zero(p, q);
    auto add = [&](const ex& function, const numeric& coefficient, unsigned i, unsigned j) {
        const std::string key = cas::canonicalKey(function);
        auto [it, fresh] = groups.try_emplace(key, Group{function, Eigen::MatrixXd::Zero(p, q)});
        it->second.matrix(i, j) += coefficient.to_double();
    };
    for (unsigned i = 0; i < p; ++i)
        for (unsigned j = 0; j < q; ++j) {
            cas::Fraction f = cas::laurentOrFraction(m(i, j), parameters);
            if (f.denominator == 1) {
                for (const auto& t : cas::laurentTerms(f.numerator, parameters)) {
                    cas::LaurentTerm unit{1, t.exponents};
                    bool isConstant = std::all_of(t.exponents.begin(), t.exponents.end(), [](int k) { return k == 0; });
                    if (isConstant) constant(i, j) += ex_to<numeric>(t.coefficient).to_double();
                    else add(cas::laurentExpression({unit}, parameters), ex_to<numeric>(t.coefficient), i, j);
                }
                continue;
            }
            // A rational entry: itself over its leading numeric coefficient.
            const numeric lead = f.numerator.integer_content() * cas::canonical(f.numerator).sign;
            ex unitFunction = (f.numerator / lead) * pow(f.denominator, -1);
            add(unitFunction, lead, i, j);
        }
    std::vector<Form> parts;
    if (!constant.isZero()) parts.push_back(Form::ofConstant(constant));
    for (const auto& [key, group] : groups) addRankFactorization(group.matrix, Form::ofEntries(matrix{{group.function}}), tolerance, parts);
    if (parts.empty()) return Form::ofConstant(constant);
    return parts.size() == 1 ? parts[0] : Form::combine(Form::Kind::Sum, parts);
}

}  // namespace lfrc::reduce
