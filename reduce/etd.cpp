// [Hecker, §3.4.2]: tree decomposition ([Hecker, Algorithm 1], after Cockburn and Morton) and the enhanced
// tree decomposition [Hecker, Algorithm 2]: direct sums over a partition of the variables, Morton's method
// where c(delta) * S appears, affine row/column factorizations, and weighted sums that prepare one.
// A reciprocal delta^-1 is a variable of its own (Sub-Reciproc); nothing is ever expanded that was
// not already expanded, and a node keeps the plain realization when its decomposition is not smaller.
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include <limits>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/expression.hpp"
#include "lfrc/cas/linear_algebra.hpp"
#include "lfrc/reduce/etd.hpp"
#include "lfrc/reduce/internal/terms.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {

// A variable of the decomposition: a parameter or (with reciprocals) its reciprocal.
struct Variable {
    int param;
    int sign;  // +1: delta, -1: delta^-1
    bool operator<(const Variable& o) const { return param != o.param ? param < o.param : sign > o.sign; }
};

bool contains(const cas::LaurentTerm& t, const Variable& v) {
    return v.sign > 0 ? t.exponents[v.param] > 0 : t.exponents[v.param] < 0;
}

bool isConstantTerm(const cas::LaurentTerm& t) {
    return std::all_of(t.exponents.begin(), t.exponents.end(), [](int k) { return k == 0; });
}

class Decomposer {
public:
    Decomposer(const std::vector<symbol>& parameters, const DecompositionOptions& options)
        : parameters_(parameters), options_(options) {}

    Form decompose(const TermMatrix& g) {
        if (options_.exhaustive) return *within(g, std::numeric_limits<long>::max());
        const Parts parts = partsOf(g);
        std::vector<Form> out;
        if (parts.constant) out.push_back(leafForm(*parts.constant, parameters_));
        for (const auto& component : parts.components) out.push_back(decomposeConnected(component));
        return sumOf(std::move(out));
    }

private:
    // Lines 2-4 of Algorithm 2: the constant terms (also a zero matrix) and the direct sum of the rest.
    struct Parts {
        std::optional<TermMatrix> constant;
        std::vector<TermMatrix> components;
    };
    Parts partsOf(const TermMatrix& g) const {
        TermMatrix constant(g.rows, g.cols), varying(g.rows, g.cols);
        for (unsigned k = 0; k < g.entries.size(); ++k)
            for (const auto& t : g.entries[k]) (isConstantTerm(t) ? constant : varying).entries[k].push_back(t);
        Parts parts;
        if (!constant.isZero() || varying.isZero()) parts.constant = std::move(constant);
        if (!varying.isZero()) parts.components = directSum(varying);
        return parts;
    }

    long order(const Form& f) const { return totalWrittenOrder(f, parameters_); }
    static Form sumOf(std::vector<Form> parts) {
        return parts.size() == 1 ? std::move(parts[0]) : Form::combine(Form::Kind::Sum, std::move(parts));
    }
    std::vector<Variable> variablesOf(const cas::LaurentTerm& t) const {
        std::vector<Variable> out;
        for (int p = 0; p < static_cast<int>(t.exponents.size()); ++p)
            if (t.exponents[p] != 0) out.push_back({p, options_.reciprocals && t.exponents[p] < 0 ? -1 : 1});
        return out;
    }
    int id(const Variable& v) const { return 2 * v.param + (v.sign < 0); }

    // (3.13): the terms split by connected components of "appear in one monomial".
    std::vector<TermMatrix> directSum(const TermMatrix& g) const {
        std::vector<int> parent(2 * parameters_.size());
        std::iota(parent.begin(), parent.end(), 0);
        std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
        for (const auto& e : g.entries)
            for (const auto& t : e) {
                auto vars = variablesOf(t);
                for (std::size_t k = 1; k < vars.size(); ++k) parent[find(id(vars[k]))] = find(id(vars[0]));
            }
        std::map<int, TermMatrix> components;  // keyed by root: ordered, deterministic
        for (unsigned k = 0; k < g.entries.size(); ++k)
            for (const auto& t : g.entries[k]) {
                int root = find(id(variablesOf(t)[0]));
                auto [it, fresh] = components.try_emplace(root, TermMatrix(g.rows, g.cols));
                it->second.entries[k].push_back(t);
            }
        std::vector<TermMatrix> out;
        for (auto& [root, m] : components) out.push_back(std::move(m));
        return out;
    }

    // [Hecker, Algorithm 2], lines 5-18, for one component without constant terms.
    Form decomposeConnected(const TermMatrix& g) {
        Form plain = leafForm(g, parameters_);
        std::optional<Form> best;
        if (options_.morton) best = morton(g);
        if (!best) {
            std::vector<Step> steps = candidateSteps(g);
            if (options_.beam > 1 && depth_ < kBeamDepth) {
                // The beam: each of the best steps decomposed to the end, the smallest kept.
                ++depth_;
                for (std::size_t k = 0; k < steps.size() && k < static_cast<std::size_t>(options_.beam); ++k) {
                    Form f = apply(g, steps[k]);
                    if (!best || order(f) < order(*best)) best = std::move(f);
                }
                --depth_;
            } else if (!steps.empty()) {
                best = apply(g, steps.front());
            }
        }
        if (!best || order(*best) >= order(plain)) return plain;
        return *best;
    }

    // A step of Algorithm 2: an affine factorization of lines, or a weighted sum over a variable.
    struct Step {
        long saving;
        bool factor;
        Variable v;
        bool rows;
        std::vector<unsigned> lines;
    };

    // The steps that save something, largest saving first; the greedy order of Algorithm 2: the
    // affine factorization when it saves at least as much as the weighted sum (a factor of one
    // column can hide a larger saving across the whole matrix: [Hecker, Example 3.10]).
    std::vector<Step> candidateSteps(const TermMatrix& g) const {
        std::vector<Step> out;
        for (const Choice& c : affineFactors(g)) out.push_back({c.saving, true, c.v, c.rows, c.lines});
        for (const auto& [saving, v] : weightedSums(g)) out.push_back({saving, false, v, true, {}});
        // Stable: equal savings keep the factorizations (listed first) before the sums, each in its order.
        std::stable_sort(out.begin(), out.end(), [](const Step& a, const Step& b) { return a.saving > b.saving; });
        return out;
    }

    Form apply(const TermMatrix& g, const Step& step) {
        return step.factor ? factorLines(g, step.v, step.rows, step.lines) : weightedSum(g, step.v);
    }

    // c(delta) * S with S constant: L (c I_r) R ([Hecker, Algorithm 2], lines 6-8).
    std::optional<Form> morton(const TermMatrix& g) {
        const Terms* base = nullptr;
        unsigned nonzero = 0;
        cas::RationalMatrix S = cas::RationalMatrix::Zero(g.rows, g.cols);
        for (unsigned i = 0; i < g.rows; ++i)
            for (unsigned j = 0; j < g.cols; ++j) {
                const Terms& e = g.at(i, j);
                if (e.empty()) continue;
                ++nonzero;
                if (!base) base = &e;
                if (e.size() != base->size()) return std::nullopt;
                const numeric ratio = ex_to<numeric>(e[0].coefficient) / ex_to<numeric>((*base)[0].coefficient);
                for (std::size_t k = 0; k < e.size(); ++k)
                    if (e[k].exponents != (*base)[k].exponents ||
                        ex_to<numeric>(e[k].coefficient) != ratio * ex_to<numeric>((*base)[k].coefficient))
                        return std::nullopt;
                S(i, j) = cas::rationalOf(ratio);
            }
        if (nonzero < 2) return std::nullopt;
        TermMatrix c(1, 1);
        c.at(0, 0) = *base;
        return rankFactored(S, decompose(c), options_.tolerance);
    }

    Form variableForm(const Variable& v) const { return Form::ofEntries(matrix{{pow(parameters_[v.param], v.sign)}}); }

    // Divides the terms of `rows` (or columns) of g by v.
    static cas::LaurentTerm divided(cas::LaurentTerm t, const Variable& v) {
        t.exponents[v.param] -= v.sign;
        return t;
    }

    std::set<Variable> variablesIn(const TermMatrix& g) const {
        std::set<Variable> variables;
        for (const auto& e : g.entries)
            for (const auto& t : e)
                for (const auto& v : variablesOf(t)) variables.insert(v);
        return variables;
    }

    struct Choice {
        long saving = 0;
        Variable v{0, 1};
        bool rows = true;
        std::vector<unsigned> lines;
    };

    // Affine factorizations ([Hecker, Algorithm 2], lines 10-12): per variable and direction, the rows
    // (or columns) all of whose terms contain it, with their saving; those that save something.
    std::vector<Choice> affineFactors(const TermMatrix& g) const {
        std::vector<Choice> out;
        for (const auto& v : variablesIn(g))
            for (bool byRows : {true, false}) {
                Choice c{0, v, byRows, {}};
                const unsigned lines = byRows ? g.rows : g.cols, length = byRows ? g.cols : g.rows;
                for (unsigned l = 0; l < lines; ++l) {
                    long terms = 0;
                    bool all = true;
                    for (unsigned k = 0; k < length && all; ++k)
                        for (const auto& t : byRows ? g.at(l, k) : g.at(k, l)) {
                            all &= contains(t, v);
                            ++terms;
                        }
                    if (all && terms > 1) {  // a line with one term saves nothing
                        c.lines.push_back(l);
                        c.saving += terms - 1;
                    }
                }
                if (c.saving > 0) out.push_back(c);
            }
        return out;
    }

    // G = Q(v) H with Q the identity whose diagonal holds v on the factored lines (Q_i(delta_m) of
    // the affine factorization; G = H Q for columns). H keeps all lines, so later factorizations can
    // still span factored and unfactored ones.
    Form factorLines(const TermMatrix& g, const Variable& v, bool byRows, const std::vector<unsigned>& lines) {
        return factored(g, v, byRows, lines, decompose(dividedLines(g, v, byRows, lines)));
    }

    // H: the factored lines of g divided by v.
    static TermMatrix dividedLines(const TermMatrix& g, const Variable& v, bool byRows,
                                   const std::vector<unsigned>& lines) {
        TermMatrix h = g;
        const unsigned length = byRows ? g.cols : g.rows;
        for (unsigned l : lines)
            for (unsigned x = 0; x < length; ++x) {
                Terms& e = byRows ? h.at(l, x) : h.at(x, l);
                for (auto& t : e) t = divided(t, v);
                // One power of v less in every term: the order by exponents may have changed.
                std::sort(e.begin(), e.end(), [](const auto& s, const auto& t) { return s.exponents < t.exponents; });
            }
        return h;
    }

    // Q(v) H (H Q(v) for columns) from the form of H.
    Form factored(const TermMatrix& g, const Variable& v, bool byRows, const std::vector<unsigned>& lines,
                  Form h) const {
        const unsigned count = byRows ? g.rows : g.cols, k = lines.size();
        Eigen::MatrixXd select = Eigen::MatrixXd::Zero(count, k);
        for (unsigned a = 0; a < k; ++a) select(lines[a], a) = 1;
        Eigen::MatrixXd rest = Eigen::MatrixXd::Identity(count, count) - select * select.transpose();
        std::vector<Form> q{Form::combine(Form::Kind::Product, Form::ofConstant(select),
                                          Form::scalarIdentity(variableForm(v), k),
                                          Form::ofConstant(select.transpose()))};
        if (!rest.isZero()) q.insert(q.begin(), Form::ofConstant(rest));
        Form Q = sumOf(std::move(q));
        return byRows ? Form::combine(Form::Kind::Product, std::move(Q), std::move(h))
                      : Form::combine(Form::Kind::Product, std::move(h), std::move(Q));
    }

    // Weighted-sum decompositions ([Hecker, Algorithm 2], lines 14-16): G = G1 + G2, G1 the terms with
    // the variable, saving what an affine factorization of G1 saves (G2 must not be empty: then the
    // affine factorization is the step); those that save something.
    std::vector<std::pair<long, Variable>> weightedSums(const TermMatrix& g) const {
        std::vector<std::pair<long, Variable>> out;
        long total = 0;
        for (const auto& e : g.entries) total += e.size();
        for (const auto& v : variablesIn(g)) {
            long terms = 0;
            std::set<unsigned> rows, cols;
            for (unsigned i = 0; i < g.rows; ++i)
                for (unsigned j = 0; j < g.cols; ++j)
                    for (const auto& t : g.at(i, j))
                        if (contains(t, v)) {
                            ++terms;
                            rows.insert(i);
                            cols.insert(j);
                        }
            const long saving = terms - static_cast<long>(std::min(rows.size(), cols.size()));
            if (saving > 0 && terms < total) out.push_back({saving, v});
        }
        return out;
    }

    Form weightedSum(const TermMatrix& g, const Variable& v) {
        const auto [with, without] = splitBy(g, v);
        return Form::combine(Form::Kind::Sum, decompose(with), decompose(without));
    }

    // G1, G2 of the weighted sum: the terms with v and the others.
    static std::pair<TermMatrix, TermMatrix> splitBy(const TermMatrix& g, const Variable& v) {
        TermMatrix with(g.rows, g.cols), without(g.rows, g.cols);
        for (unsigned k = 0; k < g.entries.size(); ++k)
            for (const auto& t : g.entries[k]) (contains(t, v) ? with : without).entries[k].push_back(t);
        return {with, without};
    }

    // --exhaustive: the form of least written order below `budget` over every sequence of steps, or
    // nothing when none is below it. The components are independent: each gets the budget less what
    // the others must cost at least.
    std::optional<Form> within(const TermMatrix& g, long budget) {
        const Parts parts = partsOf(g);
        std::vector<long> bounds;
        long rest = 0;
        for (const auto& c : parts.components) rest += bounds.emplace_back(lowerBound(c));
        if (rest >= budget) return cut();
        std::vector<Form> out;
        if (parts.constant) out.push_back(leafForm(*parts.constant, parameters_));
        long used = 0;
        for (std::size_t k = 0; k < parts.components.size(); ++k) {
            rest -= bounds[k];
            std::optional<Form> f = connectedWithin(parts.components[k], budget - used - rest);
            if (!f) return std::nullopt;
            used += order(*f);
            out.push_back(std::move(*f));
        }
        return sumOf(std::move(out));
    }

    // One component: the plain realization, Morton's, and every step of candidateSteps, each
    // decomposed below the best so far; solved sub-matrices are remembered (the same one is reached
    // by many sequences of steps), and so is a budget under which one has nothing.
    std::optional<Form> connectedWithin(const TermMatrix& g, long budget) {
        Known& known = known_[keyOf(g)];  // std::map: the reference survives the insertions below
        if (known.form) return known.order < budget ? known.form : cut();
        if (known.bound < 0) known.bound = lowerBound(g);
        if (known.bound >= budget) return cut();
        ExhaustiveSummary& summary = statistics();
        if (summary.nodes >= options_.nodeLimit) {
            summary.complete = false;
            Form greedy = decomposeConnected(g);
            if (order(greedy) < budget) return greedy;
            return std::nullopt;
        }
        ++summary.nodes;
        Form best = leafForm(g, parameters_);
        long bestOrder = order(best);
        if (options_.morton)
            if (std::optional<Form> m = morton(g); m && order(*m) < bestOrder) {
                bestOrder = order(*m);
                best = std::move(*m);
            }
        for (const Step& step : candidateSteps(g)) {
            const long limit = std::min(budget, bestOrder);
            if (limit <= known.bound) break;  // nothing can be smaller
            std::optional<Form> f;
            if (step.factor) {
                const long lines = static_cast<long>(step.lines.size());
                if (std::optional<Form> h = within(dividedLines(g, step.v, step.rows, step.lines), limit - lines))
                    f = factored(g, step.v, step.rows, step.lines, std::move(*h));
            } else {
                const auto [with, without] = splitBy(g, step.v);
                if (std::optional<Form> a = within(with, limit - lowerBound(without)))
                    if (std::optional<Form> b = within(without, limit - order(*a)))
                        f = Form::combine(Form::Kind::Sum, std::move(*a), std::move(*b));
            }
            if (f && order(*f) < bestOrder) {
                bestOrder = order(*f);
                best = std::move(*f);
            }
        }
        if (bestOrder >= budget) {
            known.bound = std::max(known.bound, budget);
            return std::nullopt;
        }
        known.form = best;
        known.order = bestOrder;
        return best;
    }

    std::nullopt_t cut() {
        ++statistics().cut;
        return std::nullopt;
    }

    ExhaustiveSummary& statistics() { return options_.statistics ? *options_.statistics : ownStatistics_; }

    // The exact sub-matrix as text: rows, columns, each entry's terms by exponents.
    static std::string keyOf(const TermMatrix& g) {
        std::ostringstream key;
        key << g.rows << 'x' << g.cols;
        for (const auto& e : g.entries) {
            Terms sorted = e;
            std::sort(sorted.begin(), sorted.end(),
                      [](const auto& s, const auto& t) { return s.exponents < t.exponents; });
            key << '|';
            for (const auto& t : sorted) {
                for (int k : t.exponents) key << k << ',';
                key << t.coefficient << ';';
            }
        }
        return key.str();
    }

    // A lower bound of the order of any LFR of g [Hecker, §3.6]: per parameter, the McMillan degree
    // of an entry in it (its highest power plus its highest reciprocal power) and the rank of the
    // derivative by it at a point (dG/d delta_i has rank at most r_i).
    long lowerBound(const TermMatrix& g) const {
        const std::size_t k = parameters_.size();
        std::vector<double> point(k);
        std::mt19937_64 random(1);
        std::uniform_real_distribution<double> uniform(0.5, 1.5);
        for (auto& x : point) x = uniform(random);
        long total = 0;
        for (std::size_t p = 0; p < k; ++p) {
            long degree = 0;
            Eigen::MatrixXd derivative = Eigen::MatrixXd::Zero(g.rows, g.cols);
            for (unsigned i = 0; i < g.rows; ++i)
                for (unsigned j = 0; j < g.cols; ++j) {
                    int highest = 0, lowest = 0;
                    for (const auto& t : g.at(i, j)) {
                        const int e = t.exponents[p];
                        highest = std::max(highest, e);
                        lowest = std::min(lowest, e);
                        if (e == 0) continue;
                        double value = e * ex_to<numeric>(t.coefficient).to_double() / point[p];
                        for (std::size_t q = 0; q < k; ++q) value *= std::pow(point[q], t.exponents[q]);
                        derivative(i, j) += value;
                    }
                    degree = std::max<long>(degree, highest - lowest);
                }
            long rank = 0;
            if (!derivative.isZero()) {
                Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(derivative);
                qr.setThreshold(1e-9);
                rank = qr.rank();
            }
            total += std::max(degree, rank);
        }
        return total;
    }

    struct Known {
        std::optional<Form> form;  // the least form (when found)
        long order = 0;
        long bound = -1;  // no form below this order (-1: not computed)
    };

    const std::vector<symbol>& parameters_;
    const DecompositionOptions& options_;
    int depth_ = 0;  // beam decisions above this node
    std::map<std::string, Known> known_;
    ExhaustiveSummary ownStatistics_;
};

bool isLaurent(const cas::Fraction& f) { return f.denominator == 1; }

}  // namespace

Form decomposeTerms(const TermMatrix& m, const std::vector<symbol>& parameters, const DecompositionOptions& options) {
    return Decomposer(parameters, options).decompose(m);
}

namespace {

// An entry as written: coefficient * prod base_i^power_i, each base in its canonical sign.
struct WrittenFactor {
    ex base;
    long power;
    std::string key;
    bool polynomial;  // a positive power: may be pulled out of a row or column
};
struct WrittenEntry {
    numeric coefficient = 1;
    std::vector<WrittenFactor> factors;
};

WrittenEntry splitWritten(const ex& e) {
    WrittenEntry w;
    exvector operands = is_a<mul>(e) ? exvector(e.begin(), e.end()) : exvector{e};
    for (const auto& op : operands) {
        if (is_a<numeric>(op)) {
            w.coefficient *= ex_to<numeric>(op);
            continue;
        }
        ex base = op;
        long power = 1;
        bool polynomial = true;
        if (is_a<GiNaC::power>(op)) {
            const long k = ex_to<numeric>(op.op(1)).to_long();
            if (k > 0) {
                base = op.op(0);
                power = k;
            } else {
                polynomial = false;
            }
        }
        const cas::Canonical c = cas::canonical(base);
        if (c.sign < 0) {
            base = -base;  // a sum: GiNaC distributes the -1
            if (power % 2) w.coefficient = -w.coefficient;
        }
        w.factors.push_back({base, power, c.key, polynomial});
    }
    std::sort(w.factors.begin(), w.factors.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
    return w;
}

ex joinWritten(const WrittenEntry& w) {
    ex out = w.coefficient;
    for (const auto& f : w.factors) out *= pow(f.base, f.power);
    return out;
}

long powerOf(const WrittenEntry& w, const std::string& key) {
    for (const auto& f : w.factors)
        if (f.key == key && f.polynomial) return f.power;
    return 0;
}

class WholeExpressions {
public:
    WholeExpressions(const std::vector<symbol>& parameters, const DecompositionOptions& options)
        : parameters_(parameters), options_(options) {
        termLevel_ = options;
        termLevel_.wholeExpressions = false;
    }

    Form decompose(const matrix& g) {
        Form plain = decomposeMatrix(g, parameters_, termLevel_);
        std::optional<Form> whole = commonFactor(g);
        if (!whole) whole = products(g);
        if (whole && totalWrittenOrder(*whole, parameters_) < totalWrittenOrder(plain, parameters_)) return *whole;
        return plain;
    }

private:
    // A whole expression f common to every nonzero entry of some rows (or columns): G = Q(f) H.
    std::optional<Form> commonFactor(const matrix& g) {
        std::vector<WrittenEntry> entries;
        for (unsigned i = 0; i < g.rows(); ++i)
            for (unsigned j = 0; j < g.cols(); ++j) entries.push_back(splitWritten(g(i, j)));
        auto at = [&](unsigned i, unsigned j) -> const WrittenEntry& { return entries[i * g.cols() + j]; };
        struct Choice {
            long saving = 0;
            bool rows = true;
            WrittenFactor factor;
            std::vector<unsigned> lines;
        } best;
        std::map<std::string, WrittenFactor> candidates;  // ordered: deterministic
        for (const auto& e : entries)
            for (const auto& f : e.factors)
                if (f.polynomial) candidates.try_emplace(f.key, f);
        for (const auto& [key, factor] : candidates) {
            const long order = totalWrittenOrder(factor.base, parameters_);
            for (bool byRows : {true, false}) {
                Choice c{0, byRows, factor, {}};
                const unsigned lines = byRows ? g.rows() : g.cols(), length = byRows ? g.cols() : g.rows();
                long common = std::numeric_limits<long>::max();
                for (unsigned l = 0; l < lines; ++l) {
                    long count = 0, least = std::numeric_limits<long>::max();
                    bool all = true;
                    for (unsigned x = 0; x < length && all; ++x) {
                        const ex& value = byRows ? g(l, x) : g(x, l);
                        if (value.is_zero()) continue;
                        const long k = powerOf(byRows ? at(l, x) : at(x, l), key);
                        all = k > 0;
                        least = std::min(least, k);
                        ++count;
                    }
                    if (all && count > 1) {
                        c.lines.push_back(l);
                        common = std::min(common, least);
                        c.saving += (count - 1);
                    }
                }
                if (c.lines.empty()) continue;
                c.factor.power = common;
                c.saving *= common * order;
                if (c.saving > best.saving) best = c;
            }
        }
        if (best.saving <= 0) return std::nullopt;
        matrix h = g;
        const unsigned length = best.rows ? g.cols() : g.rows();
        for (unsigned l : best.lines)
            for (unsigned x = 0; x < length; ++x) {
                ex& value = best.rows ? h(l, x) : h(x, l);
                if (value.is_zero()) continue;
                WrittenEntry w = splitWritten(value);
                for (auto& f : w.factors)
                    if (f.key == best.factor.key && f.polynomial) f.power -= best.factor.power;
                value = joinWritten(w);
            }
        const unsigned count = best.rows ? g.rows() : g.cols(), k = best.lines.size();
        Eigen::MatrixXd select = Eigen::MatrixXd::Zero(count, k);
        for (unsigned a = 0; a < k; ++a) select(best.lines[a], a) = 1;
        Eigen::MatrixXd rest = Eigen::MatrixXd::Identity(count, count) - select * select.transpose();
        Form factor = decompose(matrix{{pow(best.factor.base, best.factor.power)}});
        std::vector<Form> q{Form::combine(Form::Kind::Product, Form::ofConstant(select),
                                          Form::scalarIdentity(factor, k), Form::ofConstant(select.transpose()))};
        if (!rest.isZero()) q.insert(q.begin(), Form::ofConstant(rest));
        Form Q = q.size() == 1 ? std::move(q[0]) : Form::combine(Form::Kind::Sum, std::move(q));
        return best.rows ? Form::combine(Form::Kind::Product, std::move(Q), decompose(h))
                         : Form::combine(Form::Kind::Product, decompose(h), std::move(Q));
    }

    // Entries that are products of several factors (or powers of a sum) stay products: each factor
    // decomposed on its own, the rest of the matrix at the term level.
    std::optional<Form> products(const matrix& g) {
        matrix rest = g;
        std::vector<Form> parts;
        for (unsigned i = 0; i < g.rows(); ++i)
            for (unsigned j = 0; j < g.cols(); ++j) {
                WrittenEntry w = splitWritten(g(i, j));
                long pieces = 0;
                for (const auto& f : w.factors) pieces += f.power;
                if (pieces < 2) continue;
                std::vector<Form> factors{
                    Form::ofExactConstant(cas::RationalMatrix::Constant(1, 1, cas::rationalOf(w.coefficient)))};
                for (const auto& f : w.factors) {
                    Form one = decompose(matrix{{f.base}});
                    for (long k = 0; k < (f.polynomial ? f.power : 1); ++k)
                        factors.push_back(f.polynomial ? one : decompose(matrix{{pow(f.base, f.power)}}));
                }
                Form product = Form::combine(Form::Kind::Product, std::move(factors));
                Form direct = decomposeMatrix(matrix{{g(i, j)}}, parameters_, termLevel_);
                if (totalWrittenOrder(product, parameters_) >= totalWrittenOrder(direct, parameters_)) continue;
                Eigen::MatrixXd left = Eigen::MatrixXd::Zero(g.rows(), 1), right = Eigen::MatrixXd::Zero(1, g.cols());
                left(i, 0) = 1;
                right(0, j) = 1;
                parts.push_back(Form::combine(Form::Kind::Product, Form::ofConstant(left), std::move(product),
                                              Form::ofConstant(right)));
                rest(i, j) = 0;
            }
        if (parts.empty()) return std::nullopt;
        bool restZero = true;
        for (unsigned i = 0; i < rest.rows(); ++i)
            for (unsigned j = 0; j < rest.cols(); ++j) restZero &= rest(i, j).is_zero();
        if (!restZero) parts.insert(parts.begin(), decomposeMatrix(rest, parameters_, termLevel_));
        return parts.size() == 1 ? std::move(parts[0]) : Form::combine(Form::Kind::Sum, std::move(parts));
    }

    const std::vector<symbol>& parameters_;
    const DecompositionOptions& options_;
    DecompositionOptions termLevel_;
};

}  // namespace

Form decomposeMatrix(const matrix& m, const std::vector<symbol>& parameters, const DecompositionOptions& options) {
    if (options.wholeExpressions) return WholeExpressions(parameters, options).decompose(m);
    return rationalDecomposition(m, parameters, !options.reciprocals,
                                 [&](const TermMatrix& t) { return decomposeTerms(t, parameters, options); });
}

Form laurentFractions(const matrix& m, const std::vector<symbol>& parameters) {
    return rationalDecomposition(m, parameters, false,
                                 [&](const TermMatrix& t) { return Form::ofEntries(expressions(t, parameters)); });
}

Form enhancedTreeDecomposition(const matrix& m, const std::vector<symbol>& parameters, double tolerance, int beam) {
    return decomposeMatrix(m, parameters, {true, true, tolerance, true, beam});
}

Form treeDecomposition(const matrix& m, const std::vector<symbol>& parameters, double tolerance) {
    return decomposeMatrix(m, parameters, {false, false, tolerance, false});
}

Rewritten etd(const matrix& m, const PassOptions& options) {
    if (!options.exhaustive)
        return {enhancedTreeDecomposition(m, options.parameters, options.svdTolerance, options.beam), {}};
    Rewritten out;
    DecompositionOptions exhaustive{true, true, options.svdTolerance, true, 1};
    exhaustive.exhaustive = true;
    exhaustive.statistics = &out.choices.exhaustive;
    out.form = decomposeMatrix(m, options.parameters, exhaustive);
    out.choices.exhaustive.ran = true;
    return out;
}

Rewritten td(const matrix& m, const PassOptions& options) {
    return {treeDecomposition(m, options.parameters, options.svdTolerance), {}};
}

namespace {

// Step 1 of a rational decomposition: every entry as a Laurent polynomial (the Laurent part) or as
// a polynomial fraction (TD: Laurent entries with negative powers too).
struct SplitEntries {
    TermMatrix laurent;
    std::vector<std::vector<cas::Fraction>> fractions;  // per entry; denominator 1 for the Laurent ones
    bool anyRational = false;
};
SplitEntries splitEntries(const matrix& m, const std::vector<symbol>& parameters, bool polynomialOnly) {
    const unsigned p = m.rows(), q = m.cols();
    SplitEntries out{TermMatrix(p, q), std::vector<std::vector<cas::Fraction>>(p, std::vector<cas::Fraction>(q)),
                     false};
    for (unsigned i = 0; i < p; ++i)
        for (unsigned j = 0; j < q; ++j) {
            cas::Fraction& f = out.fractions[i][j];
            f = cas::laurentOrFraction(m(i, j), parameters);
            bool polynomial = isLaurent(f);
            if (polynomial && polynomialOnly) {
                // TD works on polynomials: a negative power makes the entry a fraction.
                for (const auto& t : cas::laurentTerms(f.numerator, parameters))
                    for (int k : t.exponents) polynomial &= k >= 0;
                if (!polynomial) {
                    const ex nd = f.numerator.normal().numer_denom();
                    f = {nd.op(0).expand(), nd.op(1).expand()};
                }
            }
            if (polynomial) out.laurent.at(i, j) = cas::laurentTerms(f.numerator, parameters);
            else out.anyRational = true;
        }
    return out;
}

// Step 2: the entries with fractions as a right fraction N D^-1 over the columns that hold them
// (D_j: lcm of their denominators) or a left fraction D^-1 N over such rows, [N D] decomposed.
Form fractionForm(const SplitEntries& split, bool right, const std::vector<symbol>& parameters,
                  const std::function<Form(const TermMatrix&)>& decomposeLaurent) {
    const auto& fractions = split.fractions;
    const unsigned p = split.laurent.rows, q = split.laurent.cols;
    const unsigned lines = right ? q : p, length = right ? p : q;
    auto at = [&](unsigned line, unsigned k) -> const cas::Fraction& {
        return right ? fractions[k][line] : fractions[line][k];
    };
    std::vector<unsigned> used;
    std::vector<ex> denominators;
    for (unsigned l = 0; l < lines; ++l) {
        ex d = 1;
        bool any = false;
        for (unsigned k = 0; k < length; ++k) {
            if (isLaurent(at(l, k))) continue;
            d = lcm(d, at(l, k).denominator);
            any = true;
        }
        if (any) {
            used.push_back(l);
            d = d.expand();
            denominators.push_back((d / cas::largestCoefficient(d, parameters)).expand());  // lcm scales as normal does
        }
    }
    const unsigned k = used.size();
    matrix nd(right ? p + k : k, right ? k : q + k);
    for (unsigned a = 0; a < k; ++a) {
        for (unsigned x = 0; x < length; ++x) {
            const cas::Fraction& f = at(used[a], x);
            const ex value =
                f.denominator == 1 ? ex(0) : (f.numerator * denominators[a] / f.denominator).normal().expand();
            (right ? nd(x, a) : nd(a, x)) = value;
        }
        (right ? nd(p + a, a) : nd(a, q + a)) = denominators[a];
    }
    Form fraction = Form::fraction(right ? Form::Kind::RightFraction : Form::Kind::LeftFraction,
                                   decomposeLaurent(termMatrix(nd, parameters)), k);
    Eigen::MatrixXd select = Eigen::MatrixXd::Zero(k, lines);
    for (unsigned a = 0; a < k; ++a) select(a, used[a]) = 1;
    return right ? Form::combine(Form::Kind::Product, std::move(fraction), Form::ofConstant(select))
                 : Form::combine(Form::Kind::Product, Form::ofConstant(select.transpose()), std::move(fraction));
}

}  // namespace

Form rationalDecomposition(const matrix& m, const std::vector<symbol>& parameters, bool polynomialOnly,
                           const std::function<Form(const TermMatrix&)>& decomposeLaurent) {
    const SplitEntries split = splitEntries(m, parameters, polynomialOnly);
    Form laurentPart = decomposeLaurent(split.laurent);
    if (!split.anyRational) return laurentPart;
    // Step 3: the smaller of the two fractions, beside the Laurent part.
    Form right = fractionForm(split, true, parameters, decomposeLaurent);
    Form left = fractionForm(split, false, parameters, decomposeLaurent);
    Form rational =
        totalWrittenOrder(left, parameters) < totalWrittenOrder(right, parameters) ? std::move(left) : std::move(right);
    if (split.laurent.isZero()) return rational;
    return Form::combine(Form::Kind::Sum, std::move(laurentPart), std::move(rational));
}

}  // namespace lfrc::reduce
