// [Hecker, §3.5]: variable-splitting factorization G = V U (scalar 3.14, vector 3.18, matrix 3.20)
// with the condensation algorithms 3 and 4, both factors processed by the ETD (vs_etd) or the
// Logic-Horner-Tree (vs_lht).
#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interrupt.hpp"
#include "lfrc/reduce/etd.hpp"
#include "lfrc/reduce/internal/terms.hpp"
#include "lfrc/reduce/lht.hpp"
#include "lfrc/reduce/vs.hpp"

namespace lfrc::reduce {
using namespace GiNaC;

namespace {

// At `step` of a chain the variables of factor `step` go to V, those of later factors to U.
bool onRightSide(const Split& split, int param, int exponent, unsigned step) {
    return exponent != 0 && split.factor[2 * param + (exponent < 0)] > step;
}

TermMatrix transposed(const TermMatrix& m) {
    TermMatrix t(m.cols, m.rows);
    for (unsigned i = 0; i < m.rows; ++i)
        for (unsigned j = 0; j < m.cols; ++j) t.at(j, i) = m.at(i, j);
    return t;
}

// Entries proportional as exact term lists: b == c * a; returns c (0 when not proportional).
numeric proportion(const std::vector<Terms>& a, const std::vector<Terms>& b) {
    numeric c = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        if (a[k].size() != b[k].size()) return 0;
        for (std::size_t t = 0; t < a[k].size(); ++t) {
            if (a[k][t].exponents != b[k][t].exponents) return 0;
            numeric r = ex_to<numeric>(b[k][t].coefficient) / ex_to<numeric>(a[k][t].coefficient);
            if (c.is_zero()) c = r;
            else if (r != c) return 0;
        }
    }
    return c;
}

// Row-wise (3.20): V (p x L) of monomials in the v-variables, U (L x m) in the u-variables.
std::pair<TermMatrix, TermMatrix> splitRows(const TermMatrix& g, const Split& split, unsigned step) {
    std::vector<std::vector<int>> monomials;  // per line of U: its v-monomial
    std::vector<unsigned> rowOf;              // per line of U: the row of G
    std::vector<std::vector<Terms>> lines;    // U, line by line
    for (unsigned i = 0; i < g.rows; ++i) {
        struct Piece {
            unsigned col;
            std::vector<int> v;
            cas::LaurentTerm u;
        };
        std::vector<Piece> pieces;
        std::map<std::vector<int>, std::size_t> index;  // v-monomial -> line, in exponent order
        for (unsigned j = 0; j < g.cols; ++j)
            for (const auto& t : g.at(i, j)) {
                Piece piece{j, std::vector<int>(t.exponents.size(), 0), t};
                for (std::size_t p = 0; p < t.exponents.size(); ++p)
                    if (t.exponents[p] != 0 && !onRightSide(split, static_cast<int>(p), t.exponents[p], step)) {
                        piece.v[p] = t.exponents[p];
                        piece.u.exponents[p] = 0;
                    }
                index.try_emplace(piece.v, 0);
                pieces.push_back(std::move(piece));
            }
        for (auto& [v, line] : index) {
            line = lines.size();
            monomials.push_back(v);
            rowOf.push_back(i);
            lines.emplace_back(g.cols);
        }
        for (const auto& piece : pieces) lines[index[piece.v]][piece.col].push_back(piece.u);
    }
    for (auto& line : lines)
        for (auto& e : line)
            std::sort(e.begin(), e.end(), [](const auto& x, const auto& y) { return x.exponents < y.exponents; });
    // [Hecker, Algorithm 4]: a line of U equal to c times an earlier one is removed, its v-monomial (times c)
    // added to the earlier line's column of V.
    std::vector<std::vector<std::pair<std::size_t, numeric>>> columnOfV(lines.size());  // (line, factor)
    std::vector<bool> removed(lines.size(), false);
    for (std::size_t a = 0; a < lines.size(); ++a) {
        if (removed[a]) continue;
        columnOfV[a].push_back({a, 1});
        for (std::size_t b = a + 1; b < lines.size(); ++b) {
            if (removed[b]) continue;
            numeric c = proportion(lines[a], lines[b]);
            if (c.is_zero()) continue;
            removed[b] = true;
            columnOfV[a].push_back({b, c});
        }
    }
    std::vector<std::size_t> kept;
    for (std::size_t a = 0; a < lines.size(); ++a)
        if (!removed[a]) kept.push_back(a);
    TermMatrix V(g.rows, kept.size()), U(kept.size(), g.cols);
    for (std::size_t c = 0; c < kept.size(); ++c) {
        for (const auto& [line, factor] : columnOfV[kept[c]]) V.at(rowOf[line], c).push_back({factor, monomials[line]});
        for (unsigned j = 0; j < g.cols; ++j) U.at(c, j) = lines[kept[c]][j];
    }
    for (auto& e : V.entries)
        std::sort(e.begin(), e.end(), [](const auto& x, const auto& y) { return x.exponents < y.exponents; });
    return {V, U};
}

}  // namespace

Split parseSplit(const std::string& text, const std::vector<symbol>& parameters) {
    std::vector<std::string> groups;
    std::stringstream parts(text);
    for (std::string group; std::getline(parts, group, '/');) groups.push_back(group);
    if (text.find('/') == std::string::npos || text.back() == '/')
        throw OptionError("{split} '" + text + "': write the factors' variables as a,b/c,d (or a chain a/b/c,d)");
    for (std::size_t k = 0; k < groups.size(); ++k) {
        if (groups[k].find_first_not_of(',') == std::string::npos)
            throw OptionError("{split} '" + text + "': factor " + std::to_string(k + 1) + " is empty");
        if (groups[k].find(",,") != std::string::npos || groups[k].front() == ',' || groups[k].back() == ',')
            throw OptionError("{split} '" + text + "': an empty name in factor " + std::to_string(k + 1));
    }
    Split split{std::vector<unsigned>(2 * parameters.size(), 0)};
    std::vector<bool> seen(parameters.size(), false);
    std::vector<int> placedOn(2 * parameters.size(), -1);  // per variable: the factor a name put it in
    // Plain names place a parameter and its reciprocal; "x^-" then places the reciprocal alone.
    for (bool reciprocals : {false, true})
        for (unsigned factor = 0; factor < groups.size(); ++factor) {
            std::stringstream list(groups[factor]);
            std::string name;
            while (std::getline(list, name, ',')) {
                const bool reciprocal = name.size() > 2 && name.compare(name.size() - 2, 2, "^-") == 0;
                if (reciprocal != reciprocals) continue;
                std::string base = reciprocal ? name.substr(0, name.size() - 2) : name;
                auto it = std::find_if(parameters.begin(), parameters.end(),
                                       [&](const symbol& s) { return s.get_name() == base; });
                if (it == parameters.end())
                    throw OptionError("{split}: '" + base + "' is not a parameter of the model");
                const std::size_t p = it - parameters.begin();
                const std::size_t variable = 2 * p + (reciprocal ? 1 : 0);
                if (placedOn[variable] >= 0 && placedOn[variable] != static_cast<int>(factor))
                    throw OptionError("{split}: '" + name + "' is in two factors of '" + text + "'");
                placedOn[variable] = static_cast<int>(factor);
                split.factor[2 * p + 1] = factor;
                if (!reciprocal) split.factor[2 * p] = factor;
                seen[p] = true;
            }
        }
    for (std::size_t p = 0; p < parameters.size(); ++p)
        if (!seen[p]) throw OptionError("{split}: parameter '" + parameters[p].get_name() + "' is in no factor");
    return split;
}

unsigned Split::factors() const { return factor.empty() ? 1 : *std::max_element(factor.begin(), factor.end()) + 1; }

std::string describeSplit(const Split& split, const std::vector<symbol>& parameters) {
    std::vector<std::string> groups(std::max(2u, split.factors()));
    auto add = [&](unsigned factor, const std::string& name) {
        groups[factor] += (groups[factor].empty() ? "" : ",") + name;
    };
    for (std::size_t p = 0; p < parameters.size(); ++p) {
        const unsigned positive = split.factor[2 * p], negative = split.factor[2 * p + 1];
        add(positive, parameters[p].get_name());
        if (negative != positive) add(negative, parameters[p].get_name() + "^-");
    }
    std::string out;
    for (std::size_t k = 0; k < groups.size(); ++k) out += (k ? "/" : "") + groups[k];
    return out;
}

SplitSet::SplitSet(std::size_t parameters, bool separateReciprocals, const std::vector<bool>& occurring,
                   bool withMirrors, bool chains)
    : parameters_(parameters) {
    auto occurs = [&](std::size_t variable) { return occurring.empty() || occurring.at(variable); };
    for (std::size_t p = 0; p < parameters; ++p) {
        if (separateReciprocals) {
            for (std::size_t v : {2 * p, 2 * p + 1})
                if (occurs(v)) free_.push_back({v});
        } else if (occurs(2 * p) || occurs(2 * p + 1)) {
            free_.push_back({2 * p, 2 * p + 1});
        }
    }
    const std::size_t variables = free_.size(), all = separateReciprocals ? 2 * parameters : parameters;
    // Mirror images give V U versus U^T V^T of the transpose: both orientations are tried anyway,
    // so the last variable stays on the v side (unless the factors' decomposition is not symmetric).
    // Beyond kMaxSplitVariables the count saturates: such a set is searched (guidedSplit), never enumerated.
    const std::size_t fixed = withMirrors ? 0 : 1;
    count_ = variables == 0 ? 1 : variables - fixed >= 63 ? ~0ULL : 1ULL << (variables - fixed);
    unpruned_ = all == 0 ? 1 : all - fixed >= 63 ? ~0ULL : 1ULL << (all - fixed);
    if (chains) addChains(occurs);
}

// Chains of three or more factors: every ordered partition of the occurring parameters (each with its
// reciprocal) into that many groups, as factor numbers per parameter, in lexicographic order.
void SplitSet::addChains(const std::function<bool(std::size_t)>& occurs) {
    std::vector<std::size_t> used;
    for (std::size_t p = 0; p < parameters_; ++p)
        if (occurs(2 * p) || occurs(2 * p + 1)) used.push_back(p);
    if (used.size() < 3 || used.size() > kMaxChainParameters) return;
    const std::size_t n = used.size();
    for (unsigned k = 3; k <= n; ++k) {
        std::vector<unsigned> f(n, 0);
        for (bool more = true; more;) {
            std::vector<bool> hit(k, false);
            for (unsigned x : f) hit[x] = true;
            if (std::find(hit.begin(), hit.end(), false) == hit.end()) {
                std::vector<unsigned> factor(2 * parameters_, 0);
                for (std::size_t i = 0; i < n; ++i) factor[2 * used[i]] = factor[2 * used[i] + 1] = f[i];
                chains_.push_back(std::move(factor));
            }
            std::size_t i = 0;
            while (i < n && ++f[i] == k) f[i++] = 0;
            more = i < n;
        }
    }
}

Split SplitSet::operator[](unsigned long long k) const {
    if (k >= count_) return Split{chains_.at(k - count_)};
    Split s{std::vector<unsigned>(2 * parameters_, 0)};
    for (std::size_t b = 0; b < free_.size(); ++b)
        for (std::size_t v : free_[b]) s.factor[v] = (k >> b) & 1;
    return s;
}

Split SplitSet::ofSides(const std::vector<bool>& sides) const {
    Split s{std::vector<unsigned>(2 * parameters_, 0)};
    for (std::size_t b = 0; b < free_.size(); ++b)
        for (std::size_t v : free_[b]) s.factor[v] = sides.at(b);
    return s;
}

std::vector<bool> occurringVariables(const matrix& m, const std::vector<symbol>& parameters) {
    std::vector<bool> out(2 * parameters.size(), false);
    for (unsigned k = 0; k < m.nops(); ++k) {
        const cas::Fraction f = cas::laurentOrFraction(m.op(k), parameters);
        if (f.denominator == 1) {
            for (const auto& t : cas::laurentTerms(f.numerator, parameters))
                for (std::size_t p = 0; p < parameters.size(); ++p)
                    if (t.exponents[p] != 0) out[2 * p + (t.exponents[p] < 0 ? 1 : 0)] = true;
        } else {
            for (std::size_t p = 0; p < parameters.size(); ++p)
                if (m.op(k).has(parameters[p])) out[2 * p] = true;
        }
    }
    return out;
}

Eigen::MatrixXd coOccurrence(const matrix& m, const std::vector<symbol>& parameters, const SplitSet& set) {
    const auto& groups = set.groups();
    std::vector<int> groupOf(2 * parameters.size(), -1);
    for (std::size_t g = 0; g < groups.size(); ++g)
        for (std::size_t v : groups[g]) groupOf[v] = static_cast<int>(g);
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(groups.size(), groups.size());
    auto addTerms = [&](const ex& polynomial) {
        for (const auto& t : cas::laurentTerms(polynomial, parameters)) {
            std::vector<int> met;
            for (std::size_t p = 0; p < parameters.size(); ++p)
                if (t.exponents[p] != 0)
                    if (const int g = groupOf[2 * p + (t.exponents[p] < 0)]; g >= 0) met.push_back(g);
            for (std::size_t a = 0; a < met.size(); ++a)
                for (std::size_t b = a + 1; b < met.size(); ++b)
                    if (met[a] != met[b]) {
                        w(met[a], met[b]) += 1;
                        w(met[b], met[a]) += 1;
                    }
        }
    };
    for (unsigned k = 0; k < m.nops(); ++k) {
        const cas::Fraction f = cas::laurentOrFraction(m.op(k), parameters);
        addTerms(f.numerator);
        if (f.denominator != 1) addTerms(f.denominator);
    }
    return w;
}

std::vector<bool> maximumCut(const Eigen::MatrixXd& weights) {
    const Eigen::Index n = weights.rows();
    std::vector<bool> sides(n, false);
    if (n < 2 || weights.isZero()) return sides;
    const Eigen::MatrixXd laplacian = Eigen::MatrixXd(weights.rowwise().sum().asDiagonal()) - weights;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(laplacian);
    const Eigen::VectorXd x = eigen.eigenvectors().col(n - 1);  // eigenvalues ascending
    for (Eigen::Index g = 0; g < n; ++g) sides[g] = (x(g) < 0) != (x(0) < 0);
    // Single moves: group g's gain is what it meets on its own side less what it meets across.
    for (Eigen::Index moves = 0; moves < n * n; ++moves) {
        Eigen::Index best = -1;
        double bestGain = 1e-12;
        for (Eigen::Index g = 1; g < n; ++g) {
            double gain = 0;
            for (Eigen::Index h = 0; h < n; ++h)
                if (h != g) gain += sides[h] == sides[g] ? weights(g, h) : -weights(g, h);
            if (gain > bestGain) bestGain = gain, best = g;
        }
        if (best < 0) break;
        sides[best] = !sides[best];
    }
    return sides;
}

GuidedSplit guidedSplit(const SplitSet& set, const Eigen::MatrixXd& weights,
                        const std::function<long(const std::vector<bool>&)>& score, long floor,
                        std::chrono::steady_clock::time_point deadline) {
    GuidedSplit out;
    std::set<std::vector<bool>> seen;
    // Scores `sides` once; true when it is the best so far (strictly lower: ties go to the earlier).
    auto tryIt = [&](const std::vector<bool>& sides) {
        if (!seen.insert(sides).second) return false;
        const long s = score(sides);
        ++out.scored;
        if (s < 0 || (out.score >= 0 && s >= out.score)) return false;
        out.sides = sides;
        out.score = s;
        out.atFloor = floor >= 0 && s <= floor;
        return true;
    };
    auto stop = [&] {
        if (out.atFloor) return true;
        out.cut = out.scored > 0 && (std::chrono::steady_clock::now() > deadline || cas::InterruptGuard::requested());
        return out.cut;
    };
    const std::size_t n = set.groups().size();
    tryIt(std::vector<bool>(n, false));
    if (!stop()) tryIt(maximumCut(weights));
    // Single moves with "don't look" marks: a group whose move was rejected is tried again only after
    // a group it meets in a term (W > 0) has moved, since only then can its move score differently
    // for the structure that decides it; passes end when no group is marked.
    std::vector<bool> look(n, true);
    for (bool any = true; any && !stop();) {
        any = false;
        for (std::size_t g = 0; g < n && !stop(); ++g) {
            if (!look[g]) continue;
            look[g] = false;
            std::vector<bool> next = out.sides.empty() ? std::vector<bool>(n, false) : out.sides;
            next[g] = !next[g];
            if (!tryIt(next)) continue;
            for (std::size_t h = 0; h < n; ++h)
                if (h != g && weights(g, h) > 0) look[h] = any = true;
        }
    }
    return out;
}

std::vector<Split> allSplits(std::size_t parameters, bool separateReciprocals) {
    const SplitSet set(parameters, separateReciprocals);
    std::vector<Split> out;
    for (unsigned long long k = 0; k < set.size(); ++k) out.push_back(set[k]);
    return out;
}

namespace {
// Factor `step` of the chain split off row- or column-wise (the smaller), the rest split further.
Form chainTerms(const TermMatrix& m, const Split& split, unsigned step, const std::vector<symbol>& parameters,
                const FactorDecomposition& decompose) {
    if (step + 1 >= split.factors()) return decompose(m);
    auto rest = [&](const TermMatrix& u) { return chainTerms(u, split, step + 1, parameters, decompose); };
    auto [V, U] = splitRows(m, split, step);
    Form rowWise = Form::combine(Form::Kind::Product, decompose(V), rest(U));
    // Column-wise: the row-wise factorization of G^T, transposed: G = U'^T V'^T.
    auto [Vt, Ut] = splitRows(transposed(m), split, step);
    Form columnWise = Form::combine(Form::Kind::Product, rest(transposed(Ut)), decompose(transposed(Vt)));
    return totalWrittenOrder(columnWise, parameters) < totalWrittenOrder(rowWise, parameters) ? columnWise : rowWise;
}
}  // namespace

Form splitTerms(const TermMatrix& m, const Split& split, const std::vector<symbol>& parameters,
                const FactorDecomposition& decompose) {
    return chainTerms(m, split, 0, parameters, decompose);
}

Form splitTerms(const TermMatrix& m, const Split& split, const std::vector<symbol>& parameters,
                const DecompositionOptions& options) {
    return splitTerms(m, split, parameters,
                      [&](const TermMatrix& factor) { return decomposeTerms(factor, parameters, options); });
}

Form variableSplitting(const matrix& m, const Split& split, const std::vector<symbol>& parameters, double tolerance,
                       FactorMethod factors, int beam, LhtMemo* memo) {
    // Rational matrices through a polynomial fraction whose [N D] or [N; D] is split.
    return rationalDecomposition(m, parameters, false, [&](const TermMatrix& t) {
        if (factors == FactorMethod::Lht)
            // The factors are small: case 7 is previewed to the end there (LhtTies::fullPreviews).
            return splitTerms(t, split, parameters, [&](const TermMatrix& f) {
                LhtTies ties;
                ties.fullPreviews = kLhtFullPreviews;
                return lhtTerms(f, parameters, ties, memo);
            });
        return splitTerms(t, split, parameters, DecompositionOptions{true, true, tolerance, true, beam});
    });
}

namespace {
// The default search of many groups (more than SplitSet::kEnumeratedSplits splits) [issue 45]:
// guidedSplit over the parameters, each with its reciprocal, stopping at the model's lower bound;
// then the whole matrix by the factors' own method (the ETD, or the LHT) where no split reached
// the bound, so the result is never above that method's.
// With `bestSplit` the search's split alone is returned there (the form is not built).
Rewritten guidedSplitSearch(const matrix& m, const PassOptions& options, FactorMethod factors, const SplitSet& set,
                            Split* bestSplit = nullptr) {
    auto memo = std::make_shared<LhtMemo>();
    std::optional<Form> best;
    long bestScore = -1;
    // The LHT's factors cost ten times the ETD's: with many groups the split is chosen by its ETD
    // factors' order, and only the chosen split is decomposed by the LHT.
    auto split = [&](const std::vector<bool>& sides, FactorMethod by) {
        return variableSplitting(m, set.ofSides(sides), options.parameters, options.svdTolerance, by, options.beam,
                                 memo.get());
    };
    auto score = [&](const std::vector<bool>& sides) -> long {
        try {
            Form form = split(sides, FactorMethod::Etd);
            const long s = totalWrittenOrder(form, options.parameters);
            if (bestScore < 0 || s < bestScore) {
                bestScore = s;
                best = std::move(form);
            }
            return s;
        } catch (const InternalError&) {
            throw;
        } catch (const std::exception&) {  // the one catch policy of every search (scoreOrFailed)
            return -1;
        }
    };
    const long floor = options.lowerBound ? options.lowerBound() : -1;
    const GuidedSplit found =
        guidedSplit(set, coOccurrence(m, options.parameters, set), score, floor, options.deadline);
    Rewritten out;
    if (bestSplit) {  // the try-hard space wants the split alone, not its form
        if (!found.sides.empty()) *bestSplit = set.ofSides(found.sides);
        return out;
    }
    const std::string space = "2^" + std::to_string(set.groups().size() - 1);
    out.choices.splitSearch = "guided by which parameters meet in a term, of " + space + " splits" +
                              (found.atFloor ? ", stopped at the lower bound " + std::to_string(floor) : "");
    if (factors == FactorMethod::Lht && best) {
        best = split(found.sides, FactorMethod::Lht);
        bestScore = totalWrittenOrder(*best, options.parameters);
        out.choices.splitSearch += " (scored with ETD factors)";
    }
    if (floor < 0 || bestScore < 0 || bestScore > floor) {
        Rewritten whole = factors == FactorMethod::Etd ? etd(m, options) : lht(m, options);
        if (!best || totalWrittenOrder(whole.form, options.parameters) < bestScore) {
            out.form = std::move(whole.form);
            out.choices.split = "none";
            out.choices.splitSearch = std::string("the ") + (factors == FactorMethod::Etd ? "ETD" : "LHT") +
                                      " of the whole matrix is lower than every split scored, " +
                                      out.choices.splitSearch;
        }
    }
    if (out.choices.split.empty()) {
        if (!best) throw InputError("variable splitting: no split could be evaluated");
        out.form = std::move(*best);
        out.choices.split = describeSplit(set.ofSides(found.sides), options.parameters);
    }
    out.choices.splitsSearched = found.scored;
    if (found.cut) out.choices.stopped = cas::InterruptGuard::requested() ? "Ctrl-C" : "time limit";
    return out;
}

}  // namespace

namespace {
// The candidates: the splits of `splits` (made one at a time, never all at once), scored by the
// written order of their forms.
SearchSpace splitSpace(const matrix& m, const PassOptions& options, FactorMethod factors,
                       std::function<Split(long)> splitOf, long count, unsigned long long skipped) {
    // The splits and chains share factors: their LHT decompositions are made once.
    auto formOf = [m, options, splitOf, factors, memo = std::make_shared<LhtMemo>()](long k) {
        return variableSplitting(m, splitOf(k), options.parameters, options.svdTolerance, factors, options.beam,
                                 memo.get());
    };
    SearchSpace space;
    space.candidates = count;
    space.what = "splits";
    space.groupOf = [](long) { return std::size_t{0}; };
    space.score = [formOf, options](long k) { return totalWrittenOrder(formOf(k), options.parameters); };
    space.assemble = [formOf, options, splitOf, count, skipped](const Winners& won) {
        const std::vector<long>& winners = won.best;
        if (winners[0] < 0) throw InputError("variable splitting: no split could be evaluated: " + won.failureReason());
        Rewritten out{formOf(winners[0]), {}};
        out.choices.split = describeSplit(splitOf(winners[0]), options.parameters);
        out.choices.splitsSearched = count;
        out.choices.splitsSkipped = skipped;
        return out;
    };
    return space;
}

SearchSpace splitSpace(const matrix& m, const PassOptions& options, bool separateReciprocals, FactorMethod factors) {
    if (!options.split.empty()) {
        const Split given = parseSplit(options.split, options.parameters);
        return splitSpace(
            m, options, factors, [given](long) { return given; }, 1, 0);
    }
    const std::vector<bool> occurring = occurringVariables(m, options.parameters);
    const SplitSet set(options.parameters.size(), separateReciprocals, occurring, factors == FactorMethod::Lht,
                       separateReciprocals);
    if (const SplitSet together(options.parameters.size(), false, occurring, factors == FactorMethod::Lht);
        !together.enumerated()) {
        // Many groups [issue 45]: not every split, but the guided search's split, then every move of one
        // variable of it to the other factor, then of two (polynomial in the number of variables).
        Split base{std::vector<unsigned>(2 * options.parameters.size(), 0)};
        guidedSplitSearch(m, options, factors, together, &base);
        const auto& groups = set.groups();
        const long v = static_cast<long>(groups.size());
        auto moved = [base, groups, v](long k) {
            Split s = base;
            auto flip = [&](long g) {
                for (std::size_t x : groups[g]) s.factor[x] = 1 - s.factor[x];
            };
            if (k >= 1 && k <= v) flip(k - 1);
            for (long a = 0, first = v + 1; k > v && a < v; first += v - 1 - a, ++a)
                if (k < first + v - 1 - a) {
                    flip(a);
                    flip(a + 1 + (k - first));
                    break;
                }
            return s;
        };
        return splitSpace(m, options, factors, moved, 1 + v + v * (v - 1) / 2, 0);
    }
    return splitSpace(
        m, options, factors, [set](long k) { return set[static_cast<unsigned long long>(k)]; },
        static_cast<long>(set.size()), set.unprunedSize() - (set.size() - set.chainCount()));
}
}  // namespace

namespace {
// Element-wise splitting [Hecker, §4.2: "a separate factorization of each matrix element"]: each
// entry its own split (a group of its own), the entries' forms concatenated.
SearchSpace elementwiseSpace(const matrix& m, const PassOptions& options, bool separateReciprocals) {
    struct Entry {
        unsigned row, col;
        SplitSet splits;
    };
    auto entries = std::make_shared<std::vector<Entry>>();
    auto offset = std::make_shared<std::vector<long>>(1, 0);
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            const matrix entry{{m(i, j)}};
            if (const auto occurring = occurringVariables(matrix{{m(i, j)}}, options.parameters);
                std::count(occurring.begin(), occurring.end(), true) > static_cast<long>(kMaxSplitVariables))
                throw OptionError("variable splitting of an entry over more than " +
                                  std::to_string(kMaxSplitVariables) + " variables would search 2^" +
                                  std::to_string(kMaxSplitVariables) + " splits or more: use vs_etd");
            entries->push_back({i, j,
                                SplitSet(options.parameters.size(), separateReciprocals,
                                         occurringVariables(entry, options.parameters), false, separateReciprocals)});
            offset->push_back(offset->back() + static_cast<long>(entries->back().splits.size()));
        }
    auto locate = [offset](long t) {
        const std::size_t e = std::upper_bound(offset->begin(), offset->end(), t) - offset->begin() - 1;
        return std::pair<std::size_t, long>{e, t - (*offset)[e]};
    };
    // The entry's split form, or the entry as written when that is no larger.
    auto formOf = [m, options, entries](std::size_t e, long k) {
        const Entry& entry = (*entries)[e];
        const matrix one{{m(entry.row, entry.col)}};
        const Form written = Form::ofEntries(one);
        if (k < 0 || totalWrittenOrder(written, options.parameters) == 0) return written;
        Form split = variableSplitting(one, entry.splits[static_cast<unsigned long long>(k)], options.parameters,
                                       options.svdTolerance, FactorMethod::Etd, options.beam);
        return totalWrittenOrder(split, options.parameters) < totalWrittenOrder(written, options.parameters) ? split
                                                                                                             : written;
    };
    SearchSpace space;
    space.candidates = offset->back();
    space.groups = entries->size();
    space.what = "entry splits";
    space.groupOf = [locate](long t) { return locate(t).first; };
    space.score = [locate, formOf, options](long t) {
        const auto [e, k] = locate(t);
        return totalWrittenOrder(formOf(e, k), options.parameters);
    };
    space.assemble = [m, locate, formOf, entries, offset](const Winners& won) {
        std::vector<Form> rows;
        for (unsigned i = 0; i < m.rows(); ++i) {
            std::vector<Form> row;
            for (unsigned j = 0; j < m.cols(); ++j) {
                const std::size_t e = i * m.cols() + j;
                row.push_back(formOf(e, won.best[e] < 0 ? -1 : locate(won.best[e]).second));
            }
            rows.push_back(Form::combine(Form::Kind::Columns, std::move(row)));
        }
        Rewritten out{Form::combine(Form::Kind::Rows, std::move(rows)), {}};
        out.choices.split = "each entry its own";
        out.choices.splitsSearched = offset->back();
        return out;
    };
    space.scoresAreOrders = false;  // an entry's order, not the matrix's
    return space;
}
}  // namespace

Rewritten vsElementwise(const matrix& m, const PassOptions& options) {
    return ownSearch(elementwiseSpace(m, options, false), options.deadline);
}

SearchSpace vsElementwiseSearch(const matrix& m, const PassOptions& options) {
    return elementwiseSpace(m, options, true);
}

namespace {
Rewritten splitSearch(const matrix& m, const PassOptions& options, FactorMethod factors) {
    if (options.split.empty()) {
        const SplitSet set(options.parameters.size(), false, occurringVariables(m, options.parameters),
                           factors == FactorMethod::Lht);
        if (!set.enumerated()) return guidedSplitSearch(m, options, factors, set);
    }
    return ownSearch(splitSpace(m, options, false, factors), options.deadline);
}
}  // namespace

Rewritten vsEtd(const matrix& m, const PassOptions& options) { return splitSearch(m, options, FactorMethod::Etd); }

SearchSpace vsEtdSearch(const matrix& m, const PassOptions& options) {
    return splitSpace(m, options, true, FactorMethod::Etd);
}

Rewritten vsLht(const matrix& m, const PassOptions& options) { return splitSearch(m, options, FactorMethod::Lht); }

SearchSpace vsLhtSearch(const matrix& m, const PassOptions& options) {
    return splitSpace(m, options, true, FactorMethod::Lht);
}

}  // namespace lfrc::reduce
