// The Logic-Horner-Tree [Marcos et al., §2.1, Appendix A], staged as the paper names its steps:
// METRICS, SIGMA-ORDERING, AFFINE-DIRECTION, AFF-FACTOR, DECOMPOSITION-LIST, SUM-DECOMP with
// CONFLICT-ANALYSIS, and the HORNER-ORDERING of the leaves; lhtTerms nests them as the paper's (2),
// the primary matrix decomposed before the secondary one (FULLY-DEC / NONFULLY-DEC).
#include "lfrc/reduce/lht.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "lfrc/cas/error.hpp"
#include "lfrc/reduce/horner.hpp"
#include "lfrc/reduce/internal/terms.hpp"
#include "lfrc/reduce/scalar.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {

int exponentOf(const cas::LaurentTerm& t, unsigned variable) {
    const int e = t.exponents[variable / 2];
    return variable % 2 == 0 ? std::max(e, 0) : std::max(-e, 0);
}

bool isConstant(const cas::LaurentTerm& t) {
    return std::all_of(t.exponents.begin(), t.exponents.end(), [](int e) { return e == 0; });
}

unsigned variableCount(const TermMatrix& m) {
    for (const auto& e : m.entries)
        if (!e.empty()) return static_cast<unsigned>(2 * e.front().exponents.size());
    return 0;
}

std::vector<TermIndex> lineTerms(const TermMatrix& m, bool row, unsigned index) {
    std::vector<TermIndex> out;
    const unsigned length = row ? m.cols : m.rows;
    for (unsigned k = 0; k < length; ++k) {
        const unsigned entry = row ? index * m.cols + k : k * m.cols + index;
        for (unsigned t = 0; t < m.entries[entry].size(); ++t) out.push_back({entry, t});
    }
    return out;
}

const cas::LaurentTerm& termAt(const TermMatrix& m, const TermIndex& i) { return m.entries[i.entry][i.term]; }

// red_pos over the terms `available` of a line, every term of `mustKeep` factorizable: the best
// factor order f (ties: the smaller) and its factorizable and non-factorizable terms.
void possibleReduction(const TermMatrix& m, unsigned variable, const std::vector<TermIndex>& available,
                       const std::vector<TermIndex>& mustKeep, LineMetrics& out) {
    std::vector<int> candidates;
    for (const auto& i : available)
        if (int e = exponentOf(termAt(m, i), variable); e > 0) candidates.push_back(e);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    out.facPossible = out.redPossible = 0;
    out.factorizable.clear();
    out.nonFactorizable.clear();
    for (int f : candidates) {
        const bool keepsAll = std::all_of(mustKeep.begin(), mustKeep.end(),
                                          [&](const TermIndex& i) { return exponentOf(termAt(m, i), variable) >= f; });
        if (!keepsAll) continue;
        const long kept = std::count_if(available.begin(), available.end(),
                                        [&](const TermIndex& i) { return exponentOf(termAt(m, i), variable) >= f; });
        if ((kept - 1) * f > out.redPossible) {
            out.redPossible = (kept - 1) * f;
            out.facPossible = f;
        }
    }
    for (const auto& i : available)
        (out.redPossible > 0 && exponentOf(termAt(m, i), variable) >= out.facPossible ? out.factorizable
                                                                                      : out.nonFactorizable)
            .push_back(i);
}

// sigma, fac, red, facPossible and redPossible of one variable along one line, without its term
// lists: what the direction totals and AFF-FACTOR need, read in place (no allocation: they run for
// every line at every step). red_pos as possibleReduction computes it: the largest (kept - 1) f
// over the line's positive exponents f, ties to the smaller f.
LineMetrics lineReductions(const TermMatrix& m, unsigned variable, bool row, unsigned index) {
    LineMetrics out;
    out.variable = variable;
    out.row = row;
    out.index = index;
    const unsigned length = row ? m.cols : m.rows;
    auto entryOf = [&](unsigned k) -> const Terms& { return m.entries[row ? index * m.cols + k : k * m.cols + index]; };
    // The line's exponents, highest first: the terms kept by a factor f are then a prefix.
    thread_local std::vector<int> exponents;
    exponents.clear();
    for (unsigned k = 0; k < length; ++k)
        for (const auto& t : entryOf(k)) exponents.push_back(exponentOf(t, variable));
    out.sigma = std::accumulate(exponents.begin(), exponents.end(), 0L);
    if (out.sigma == 0) return out;
    std::sort(exponents.begin(), exponents.end(), std::greater<>());
    const long terms = static_cast<long>(exponents.size());
    out.fac = exponents.back();
    out.red = (terms - 1) * out.fac;
    for (long k = 0; k < terms && exponents[k] > 0;) {
        const int f = exponents[k];
        while (k < terms && exponents[k] == f) ++k;  // k: the terms with exponent >= f
        const long value = (k - 1) * f;
        // Ties to the smaller f, which comes later.
        if (value > 0 && value >= out.redPossible) {
            out.redPossible = value;
            out.facPossible = f;
        }
    }
    return out;
}

// METRICS of one variable along one line, with the terms of red_pos; sigma 0 when the variable does
// not occur there.
LineMetrics metricsOfLine(const TermMatrix& m, unsigned variable, bool row, unsigned index) {
    LineMetrics out = lineReductions(m, variable, row, index);
    if (out.sigma > 0) possibleReduction(m, variable, lineTerms(m, row, index), {}, out);
    return out;
}

struct DirectionTotals {
    long red = 0, redPossible = 0;
};
DirectionTotals totals(const TermMatrix& m, unsigned variable, bool rows) {
    DirectionTotals t;
    for (unsigned k = 0; k < (rows ? m.rows : m.cols); ++k) {
        const LineMetrics l = lineReductions(m, variable, rows, k);
        t.red += l.red;
        t.redPossible += l.redPossible;
    }
    return t;
}

// AFF-FACTOR along one direction: every line whose terms all hold the variable (red > 0) divided by
// variable^fac; the factor exponents (per parameter, negative for reciprocals) added to `factors`.
TermMatrix affineFactor(const TermMatrix& m, unsigned variable, Direction direction,
                        std::vector<std::vector<int>>& factors) {
    TermMatrix out = m;
    const bool rows = direction == Direction::Rows;
    const int sign = variable % 2 == 0 ? 1 : -1;
    for (unsigned k = 0; k < (rows ? m.rows : m.cols); ++k) {
        const LineMetrics l = lineReductions(m, variable, rows, k);
        if (l.red <= 0) continue;
        for (const auto& i : lineTerms(m, rows, k))
            out.entries[i.entry][i.term].exponents[variable / 2] -= sign * l.fac;
        factors[k][variable / 2] += sign * static_cast<int>(l.fac);
    }
    return out;
}

TermMatrix affineFactor(const TermMatrix& m, unsigned variable, Direction direction) {
    const unsigned lines = direction == Direction::Rows ? m.rows : m.cols;
    std::vector<std::vector<int>> scratch(lines, std::vector<int>(variableCount(m) / 2, 0));
    return affineFactor(m, variable, direction, scratch);
}

// A diagonal matrix of monomials prod p^e (the L or R of an affine factorization), or nothing when
// every exponent is zero.
std::optional<Form> diagonalFactor(const std::vector<std::vector<int>>& exponents,
                                   const std::vector<symbol>& parameters) {
    const bool any = std::any_of(exponents.begin(), exponents.end(), [](const std::vector<int>& line) {
        return std::any_of(line.begin(), line.end(), [](int e) { return e != 0; });
    });
    if (!any) return std::nullopt;
    matrix d(static_cast<unsigned>(exponents.size()), static_cast<unsigned>(exponents.size()));
    for (unsigned k = 0; k < exponents.size(); ++k) {
        ex monomial = 1;
        for (std::size_t p = 0; p < parameters.size(); ++p)
            if (exponents[k][p] != 0) monomial *= pow(parameters[p], exponents[k][p]);
        d(k, k) = monomial;
    }
    return Form::ofEntries(d);
}

// HORNER-ORDERING: the parameters by red_pos summed along rows and along columns (both variables
// of a parameter), highest first, ties in model order.
Ordering hornerOrdering(const TermMatrix& m, const std::vector<symbol>& parameters) {
    std::vector<long> weight(parameters.size(), 0);
    for (const auto& l : lineMetrics(m)) weight[l.variable / 2] += l.redPossible;
    std::vector<std::size_t> order(parameters.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return weight[a] > weight[b]; });
    Ordering out;
    for (std::size_t p : order) out.push_back(parameters[p]);
    return out;
}

// A leaf: its polynomial entries in Horner form where that is smaller than as written.
Form leaf(const TermMatrix& m, const std::vector<symbol>& parameters) {
    Form form = leafForm(m, parameters);
    if (form.kind != Form::Kind::Entries) return form;
    const Ordering ordering = hornerOrdering(m, parameters);
    for (unsigned k = 0; k < form.entries.nops(); ++k) {
        const ex& e = form.entries.op(k);
        if (m.entries[k].size() < 2) continue;
        form.entries.let_op(k) = smallestRewrite(e, hornerEntry, ordering, parameters);
    }
    return form;
}

TermMatrix selectTerms(const TermMatrix& m, const std::vector<std::vector<bool>>& take, bool value) {
    TermMatrix out(m.rows, m.cols);
    for (unsigned e = 0; e < m.entries.size(); ++e)
        for (unsigned t = 0; t < m.entries[e].size(); ++t)
            if (take[e][t] == value) out.entries[e].push_back(m.entries[e][t]);
    return out;
}

bool listOrder(const LineMetrics& a, const LineMetrics& b, const std::vector<long>& sigma, const LhtTies& ties) {
    if (a.redPossible != b.redPossible) return a.redPossible > b.redPossible;
    if (sigma[a.variable] != sigma[b.variable]) return sigma[a.variable] > sigma[b.variable];
    if (a.variable != b.variable) return ties.rank(a.variable) < ties.rank(b.variable);
    if (a.row != b.row) return a.row;
    return a.index < b.index;
}

}  // namespace

long presenceDegree(const TermMatrix& m, unsigned variable) {
    long sigma = 0;
    for (const auto& e : m.entries)
        for (const auto& t : e) sigma += exponentOf(t, variable);
    return sigma;
}

long presenceDegree(const TermMatrix& m) {
    long sigma = 0;
    for (unsigned v = 0; v < variableCount(m); ++v) sigma += presenceDegree(m, v);
    return sigma;
}

std::vector<LineMetrics> lineMetrics(const TermMatrix& m) {
    std::vector<LineMetrics> out;
    for (unsigned v = 0; v < variableCount(m); ++v)
        for (bool row : {true, false})
            for (unsigned k = 0; k < (row ? m.rows : m.cols); ++k)
                if (LineMetrics l = metricsOfLine(m, v, row, k); l.sigma > 0) out.push_back(std::move(l));
    return out;
}

std::vector<unsigned> sigmaOrdering(const TermMatrix& m, const LhtTies& ties) {
    std::vector<unsigned> out;
    std::vector<long> sigma;
    for (unsigned v = 0; v < variableCount(m); ++v) sigma.push_back(presenceDegree(m, v));
    for (unsigned v = 0; v < sigma.size(); ++v)
        if (sigma[v] > 0) out.push_back(v);
    std::stable_sort(out.begin(), out.end(), [&](unsigned a, unsigned b) {
        return sigma[a] != sigma[b] ? sigma[a] > sigma[b] : ties.rank(a) < ties.rank(b);
    });
    return out;
}

namespace {
// Cases 1-6 of AFFINE-DIRECTION (None also when nothing factorizes); nothing for case 7.
std::optional<Direction> classifiedDirection(const TermMatrix& m, unsigned variable) {
    const DirectionTotals row = totals(m, variable, true), col = totals(m, variable, false);
    if (row.red == 0 && col.red == 0) return Direction::None;
    // Cases 1-3: along the rows; 4-6: along the columns.
    if (row.red > col.red + col.redPossible) return Direction::Rows;
    if (row.red > col.red && row.redPossible == col.redPossible) return Direction::Rows;
    if (row.red == col.red && row.red != 0 && row.redPossible > col.redPossible) return Direction::Rows;
    if (col.red > row.red + row.redPossible) return Direction::Columns;
    if (row.red < col.red && row.redPossible == col.redPossible) return Direction::Columns;
    if (row.red == col.red && row.red != 0 && row.redPossible < col.redPossible) return Direction::Columns;
    return std::nullopt;
}
}  // namespace

Direction affineDirection(const TermMatrix& m, unsigned variable, const LhtTies& ties) {
    if (auto d = classifiedDirection(m, variable)) return *d;
    const DirectionTotals row = totals(m, variable, true), col = totals(m, variable, false);
    // Case 7: one step of preview, the reduction now plus the one the other direction then allows;
    // ties to the direction of the larger possible reduction.
    const long viaRows = row.red + totals(affineFactor(m, variable, Direction::Rows), variable, false).red;
    const long viaColumns = col.red + totals(affineFactor(m, variable, Direction::Columns), variable, true).red;
    if (viaRows != viaColumns) return viaRows > viaColumns ? Direction::Rows : Direction::Columns;
    if (row.redPossible != col.redPossible)
        return row.redPossible > col.redPossible ? Direction::Rows : Direction::Columns;
    if (row.red == 0 || col.red == 0) return row.red > 0 ? Direction::Rows : Direction::Columns;
    return ties.previewColumnsFirst ? Direction::Columns : Direction::Rows;
}

std::vector<LineMetrics> decompositionList(const TermMatrix& m, const LhtTies& ties) {
    std::vector<long> sigma;
    for (unsigned v = 0; v < variableCount(m); ++v) sigma.push_back(presenceDegree(m, v));
    std::vector<LineMetrics> list;
    for (auto& l : lineMetrics(m))
        if (l.redPossible > 0) list.push_back(std::move(l));
    std::stable_sort(list.begin(), list.end(),
                     [&](const LineMetrics& a, const LineMetrics& b) { return listOrder(a, b, sigma, ties); });
    return list;
}

std::vector<std::vector<bool>> sumDecomposition(const TermMatrix& m, std::vector<LineMetrics> list,
                                                const LhtTies& ties) {
    enum State { Free, Primary, Secondary };
    std::vector<std::vector<State>> state(m.entries.size());
    for (unsigned e = 0; e < m.entries.size(); ++e) state[e].assign(m.entries[e].size(), Free);
    auto at = [&](const TermIndex& i) -> State& { return state[i.entry][i.term]; };
    auto assign = [&](const LineMetrics& l) {
        for (const auto& i : l.factorizable) at(i) = Primary;
        for (const auto& i : l.nonFactorizable) at(i) = Secondary;
    };
    std::vector<long> sigma;
    for (unsigned v = 0; v < variableCount(m); ++v) sigma.push_back(presenceDegree(m, v));
    std::vector<bool> reordered(list.size(), false);
    for (std::size_t j = 0; j < list.size(); ++j) {
        LineMetrics& l = list[j];
        const bool conflict = std::any_of(l.factorizable.begin(), l.factorizable.end(),
                                          [&](const TermIndex& i) { return at(i) == Secondary; }) ||
                              std::any_of(l.nonFactorizable.begin(), l.nonFactorizable.end(),
                                          [&](const TermIndex& i) { return at(i) == Primary; });
        if (!conflict) {
            assign(l);
            continue;
        }
        // CONFLICT-ANALYSIS: red_pos again without the terms already in M_B, the line's terms in M_A
        // kept factorizable.
        std::vector<TermIndex> available, primary;
        for (const auto& i : lineTerms(m, l.row, l.index)) {
            if (at(i) != Secondary) available.push_back(i);
            if (at(i) == Primary) primary.push_back(i);
        }
        LineMetrics updated = l;
        possibleReduction(m, l.variable, available, primary, updated);
        if (updated.redPossible <= 0) continue;
        const long next = j + 1 < list.size() ? list[j + 1].redPossible : 0;
        if (updated.redPossible >= next || reordered[j]) {
            assign(updated);
            continue;
        }
        // Re-ordered: the updated line goes back into the list at its place.
        auto place =
            std::upper_bound(list.begin() + static_cast<long>(j) + 1, list.end(), updated,
                             [&](const LineMetrics& a, const LineMetrics& b) { return listOrder(a, b, sigma, ties); });
        const auto offset = place - list.begin();
        list.insert(place, updated);
        reordered.insert(reordered.begin() + offset, true);
    }
    std::vector<std::vector<bool>> primary(m.entries.size());
    for (unsigned e = 0; e < m.entries.size(); ++e)
        for (State s : state[e]) primary[e].push_back(s == Primary);
    return primary;
}

namespace {
// The decomposition of one matrix, its sub-matrices' taken from `within` where known.
Form decomposedTerms(const TermMatrix& m, const std::vector<symbol>& parameters, const LhtTies& ties, LhtMemo& within);
Form cachedTerms(const TermMatrix& m, const std::vector<symbol>& parameters, const LhtTies& ties, LhtMemo& within);

// The nesting of (2) at one level: (constants +) L inner R.
Form assembled(const TermMatrix& constants, const std::vector<std::vector<int>>& left, Form inner,
               const std::vector<std::vector<int>>& right, const std::vector<symbol>& parameters) {
    std::vector<Form> product;
    if (auto L = diagonalFactor(left, parameters)) product.push_back(std::move(*L));
    product.push_back(std::move(inner));
    if (auto R = diagonalFactor(right, parameters)) product.push_back(std::move(*R));
    Form factored =
        product.size() == 1 ? std::move(product.front()) : Form::combine(Form::Kind::Product, std::move(product));
    if (constants.isZero()) return factored;
    return Form::combine(Form::Kind::Sum, leafForm(constants, parameters), std::move(factored));
}

// DECOMPOSITION-LIST and SUM-DECOMP on the factored matrix: M_bar = M_A + M_B, the primary first.
Form decomposedSum(const TermMatrix& current, const std::vector<symbol>& parameters, const LhtTies& ties,
                   LhtMemo& within) {
    const auto list = decompositionList(current, ties);
    if (list.empty()) return leaf(current, parameters);
    const auto primary = sumDecomposition(current, list, ties);
    const TermMatrix A = selectTerms(current, primary, true), B = selectTerms(current, primary, false);
    if (A.isZero()) return leaf(current, parameters);
    if (!B.isZero())
        return Form::combine(Form::Kind::Sum, cachedTerms(A, parameters, ties, within),
                             cachedTerms(B, parameters, ties, within));
    // The first line factorizes whole but its direction lost to the other: factor it now.
    const LineMetrics& first = list.front();
    std::vector<std::vector<int>> factors(first.row ? current.rows : current.cols,
                                          std::vector<int>(parameters.size(), 0));
    const TermMatrix factored =
        affineFactor(current, first.variable, first.row ? Direction::Rows : Direction::Columns, factors);
    auto diagonal = diagonalFactor(factors, parameters);
    LFRC_ASSERT(diagonal.has_value(), "a whole line with red_pos > 0 factorizes");
    Form rest = cachedTerms(factored, parameters, ties, within);
    return first.row ? Form::combine(Form::Kind::Product, std::move(*diagonal), std::move(rest))
                     : Form::combine(Form::Kind::Product, std::move(rest), std::move(*diagonal));
}
}  // namespace

Form lhtTerms(const TermMatrix& m, const std::vector<symbol>& parameters, const LhtTies& ties, LhtMemo* memo) {
    if (memo)
        if (const Form* known = memo->find(m, ties)) return *known;
    LhtMemo within;  // the full previews meet the same sub-matrices again and again
    Form out = decomposedTerms(m, parameters, ties, within);
    if (memo) memo->add(m, ties, out);
    return out;
}

namespace {
Form decomposedTerms(const TermMatrix& m, const std::vector<symbol>& parameters, const LhtTies& ties, LhtMemo& within) {
    // SYMBOLIC-COEFF / CONSTANT-COEFF: constant terms cost no order and block factorizations.
    std::vector<std::vector<bool>> symbolic(m.entries.size());
    for (unsigned e = 0; e < m.entries.size(); ++e)
        for (const auto& t : m.entries[e]) symbolic[e].push_back(!isConstant(t));
    const TermMatrix constants = selectTerms(m, symbolic, false);
    TermMatrix current = selectTerms(m, symbolic, true);
    if (current.isZero()) return leafForm(constants, parameters);
    // AFF-FACTOR of every variable in SIGMA-ORDERING along its AFFINE-DIRECTION: M = L M_bar R.
    const std::size_t k = parameters.size();
    std::vector<std::vector<int>> left(m.rows, std::vector<int>(k, 0)), right(m.cols, std::vector<int>(k, 0));
    for (unsigned v : sigmaOrdering(current, ties)) {
        if (ties.fullPreviews > 0 && !classifiedDirection(current, v)) {
            // Case 7 previewed to the end: each direction factorized, the rest decomposed whole.
            LhtTies deeper = ties;
            --deeper.fullPreviews;
            std::optional<Form> best;
            long bestOrder = 0;
            for (Direction d : {Direction::Rows, Direction::Columns}) {
                auto l = left, r = right;
                const TermMatrix factored = affineFactor(current, v, d, d == Direction::Rows ? l : r);
                Form whole = assembled(constants, l, cachedTerms(factored, parameters, deeper, within), r, parameters);
                const long order = totalWrittenOrder(whole, parameters);
                if (!best || order < bestOrder) best = std::move(whole), bestOrder = order;
            }
            return *best;
        }
        const Direction d = affineDirection(current, v, ties);
        if (d != Direction::None) current = affineFactor(current, v, d, d == Direction::Rows ? left : right);
    }
    return assembled(constants, left, decomposedSum(current, parameters, ties, within), right, parameters);
}

Form cachedTerms(const TermMatrix& m, const std::vector<symbol>& parameters, const LhtTies& ties, LhtMemo& within) {
    if (const Form* known = within.find(m, ties)) return *known;
    Form out = decomposedTerms(m, parameters, ties, within);
    within.add(m, ties, out);
    return out;
}

// A term matrix and ties in a few flat arrays (the matrices are mostly empty cells): sizes, ties,
// then per non-zero entry its index, term count and the terms' exponents; the coefficients apart.
struct MemoKey {
    std::vector<long> shape;
    std::vector<ex> coefficients;
    MemoKey(const TermMatrix& m, const LhtTies& ties) {
        shape = {m.rows, m.cols, ties.fullPreviews, ties.previewColumnsFirst};
        shape.insert(shape.end(), ties.variableRank.begin(), ties.variableRank.end());
        for (std::size_t k = 0; k < m.entries.size(); ++k) {
            if (m.entries[k].empty()) continue;
            shape.push_back(static_cast<long>(k));
            shape.push_back(static_cast<long>(m.entries[k].size()));
            for (const auto& t : m.entries[k]) {
                shape.insert(shape.end(), t.exponents.begin(), t.exponents.end());
                coefficients.push_back(t.coefficient);
            }
        }
    }
};
struct MemoKeyHash {
    std::size_t operator()(const MemoKey& k) const {
        std::size_t h = 0;
        auto mix = [&h](std::size_t x) { h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); };
        for (long x : k.shape) mix(static_cast<std::size_t>(x));
        for (const auto& c : k.coefficients) mix(c.gethash());
        return h;
    }
};
struct MemoKeyEqual {
    bool operator()(const MemoKey& a, const MemoKey& b) const {
        return a.shape == b.shape &&
               std::equal(a.coefficients.begin(), a.coefficients.end(), b.coefficients.begin(), b.coefficients.end(),
                          [](const ex& x, const ex& y) { return x.is_equal(y); });
    }
};
}  // namespace

struct LhtMemo::Table {
    std::mutex lock;  // a search may score candidates from more than one thread
    std::unordered_map<MemoKey, Form, MemoKeyHash, MemoKeyEqual> forms;
    std::size_t cells = 0;  // of the keys and forms held
};
LhtMemo::LhtMemo() : table_(std::make_unique<Table>()) {}
LhtMemo::~LhtMemo() = default;

const Form* LhtMemo::find(const TermMatrix& m, const LhtTies& ties) const {
    const std::lock_guard<std::mutex> guard(table_->lock);
    const auto it = table_->forms.find(MemoKey(m, ties));
    return it == table_->forms.end() ? nullptr : &it->second;
}

namespace {
// What a form holds, in matrix cells (expressions, doubles, rationals): the memo's measure of size.
std::size_t formCells(const Form& form) {
    std::size_t cells = form.entries.nops() + static_cast<std::size_t>(form.constant.size()) +
                        (form.exactConstant ? static_cast<std::size_t>(form.exactConstant->size()) : 0);
    for (const auto& part : form.parts) cells += formCells(part);
    return cells;
}
}  // namespace

void LhtMemo::add(const TermMatrix& m, const LhtTies& ties, const Form& form) {
    const std::lock_guard<std::mutex> guard(table_->lock);
    MemoKey key(m, ties);
    const std::size_t cells = key.shape.size() + key.coefficients.size() + formCells(form);
    if (table_->cells + cells > kLhtMemoCells) return;
    table_->cells += cells;
    table_->forms.emplace(std::move(key), form);
}

namespace {
Form lhtForm(const matrix& m, const std::vector<symbol>& parameters, const LhtTies& ties) {
    return rationalDecomposition(m, parameters, false,
                                 [&](const TermMatrix& t) { return lhtTerms(t, parameters, ties); });
}

// Candidate k: the (k / 4)-th precedence of the parameters, case 7 to the columns when k is odd,
// previewed to the end when k / 2 is odd.
LhtTies tiesOf(long k, const std::vector<symbol>& parameters) {
    const std::size_t permuted = std::min(parameters.size(), kMaxPermutedParameters);
    Ordering first(parameters.begin(), parameters.begin() + static_cast<long>(permuted));
    const Ordering order = nthPermutationLeadingFirst(first, k / 4);
    LhtTies ties;
    ties.variableRank.assign(2 * parameters.size(), 0);
    for (std::size_t p = 0; p < parameters.size(); ++p) {
        std::size_t rank = p;  // beyond the permuted ones: model order
        for (std::size_t r = 0; r < order.size(); ++r)
            if (order[r].is_equal(parameters[p])) rank = r;
        ties.variableRank[2 * p] = static_cast<unsigned>(2 * rank);
        ties.variableRank[2 * p + 1] = static_cast<unsigned>(2 * rank + 1);
    }
    ties.previewColumnsFirst = k % 2 == 1;
    ties.fullPreviews = (k / 2) % 2 == 1 ? kLhtFullPreviews : 0;
    return ties;
}
}  // namespace

Rewritten lht(const matrix& m, const PassOptions& options) { return {lhtForm(m, options.parameters, {}), {}}; }

SearchSpace lhtSearch(const matrix& m, const PassOptions& options) {
    const auto& parameters = options.parameters;
    SearchSpace space;
    space.candidates = 4 * factorial(std::min(parameters.size(), kMaxPermutedParameters));
    space.what = "tie-breaks";
    space.groupOf = [](long) { return std::size_t{0}; };
    space.score = [m, parameters](long k) {
        return totalWrittenOrder(lhtForm(m, parameters, tiesOf(k, parameters)), parameters);
    };
    space.assemble = [m, parameters](const Winners& won) {
        if (won.best[0] < 0) throw InputError("lht: no tie-break could be evaluated: " + won.failureReason());
        const LhtTies ties = tiesOf(won.best[0], parameters);
        Rewritten out{lhtForm(m, parameters, ties), {}};
        std::vector<std::size_t> byRank(parameters.size());
        std::iota(byRank.begin(), byRank.end(), 0);
        std::sort(byRank.begin(), byRank.end(),
                  [&](std::size_t a, std::size_t b) { return ties.variableRank[2 * a] < ties.variableRank[2 * b]; });
        for (std::size_t p : byRank) out.choices.parameterOrder.push_back(parameters[p]);
        return out;
    };
    return space;
}

std::vector<LineMetrics> matrixMetrics(const matrix& m, const std::vector<symbol>& parameters) {
    for (unsigned k = 0; k < m.nops(); ++k)
        if (cas::laurentOrFraction(m.op(k), parameters).denominator != 1)
            throw InputError("metrics: entry (" + std::to_string(k / m.cols() + 1) + "," +
                             std::to_string(k % m.cols() + 1) +
                             ") is rational; the metrics are of Laurent polynomial matrices");
    return lineMetrics(termMatrix(m, parameters));
}

std::string variableName(unsigned variable, const std::vector<symbol>& parameters) {
    const std::string name = parameters.at(variable / 2).get_name();
    return variable % 2 == 0 ? name : name + "^-1";
}

}  // namespace lfrc::reduce
