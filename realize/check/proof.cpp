#include "lfrc/realize/check/proof.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/cas/laurent.hpp"
#include "lfrc/cas/rational.hpp"
#include "lfrc/realize/lfr/normalize.hpp"
#include "lfrc/reduce/scalar.hpp"

namespace lfrc::realize {
using cas::Rational;
using cas::RationalMatrix;

namespace {

// An entry N/q of G as exact term lists (a Laurent entry: q = 1 and N's negative powers).
struct ExactTerm {
    Rational coefficient;
    std::vector<int> exponents;
};
struct ExactEntry {
    std::vector<ExactTerm> numerator, denominator;
};

std::vector<ExactTerm> exactTerms(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& parameters) {
    std::vector<ExactTerm> out;
    for (const auto& t : cas::laurentTerms(e, parameters)) {
        if (!GiNaC::is_a<GiNaC::numeric>(t.coefficient))
            throw OptionError("{exact}: a coefficient of the model is not a number");
        out.push_back({cas::rationalOf(GiNaC::ex_to<GiNaC::numeric>(t.coefficient)), t.exponents});
    }
    return out;
}

// Step 1: the degree bounds D_i = r_i + max over entries of f_i.
std::vector<long> degreeBounds(const ExactLfr& lfr, const GiNaC::matrix& expected,
                               const std::vector<GiNaC::symbol>& parameters) {
    std::vector<long> bounds(parameters.size(), 0);
    for (unsigned k = 0; k < expected.nops(); ++k) {
        const std::vector<long> floors = reduce::entryOrderFloors(expected.op(k), parameters);
        for (std::size_t i = 0; i < parameters.size(); ++i) bounds[i] = std::max(bounds[i], floors[i]);
    }
    for (std::size_t i = 0; i < parameters.size(); ++i) bounds[i] += lfr.parameterSize(static_cast<int>(i));
    return bounds;
}

// Step 2: the model's entries evaluated as the walk goes, one variable per level. Every entry's
// numerator and denominator terms are one list; fixing a variable multiplies each term by its power
// and adds up the terms that then agree in the other exponents. Which terms merge depends only on
// the level, so it is worked out once (Stage), and the walk does only the products and sums: at a
// point it spends the terms left at its level, not all the model's terms at every grid point.
struct Stage {
    std::size_t variable = 0;
    std::vector<int> exponent;  // per input term: its power of the variable
    std::vector<int> target;    // per input term: the output term it adds to
    std::size_t outputs = 0;
};

struct StagedModel {
    std::vector<Rational> coefficients;  // of the level-0 terms
    std::vector<Stage> stages;           // one per variable, in the walk's order
    // After the last stage: per entry, the output term of its numerator and denominator (-1: 0 / 1).
    std::vector<int> numerator, denominator;
};

StagedModel stagedModel(const std::vector<ExactEntry>& entries, const std::vector<int>& order) {
    StagedModel staged;
    std::vector<std::pair<int, std::vector<int>>> keys;  // (polynomial, exponents) per term
    for (std::size_t k = 0; k < entries.size(); ++k) {
        for (int part = 0; part < 2; ++part) {
            for (const auto& t : part == 0 ? entries[k].numerator : entries[k].denominator) {
                keys.emplace_back(static_cast<int>(2 * k) + part, t.exponents);
                staged.coefficients.push_back(t.coefficient);
            }
        }
    }
    for (int v : order) {
        Stage stage;
        stage.variable = static_cast<std::size_t>(v);
        std::map<std::pair<int, std::vector<int>>, int> merged;
        std::vector<std::pair<int, std::vector<int>>> next;
        for (auto& key : keys) {
            stage.exponent.push_back(key.second[stage.variable]);
            key.second[stage.variable] = 0;
            auto [it, fresh] = merged.try_emplace(key, static_cast<int>(next.size()));
            if (fresh) next.push_back(key);
            stage.target.push_back(it->second);
        }
        stage.outputs = next.size();
        staged.stages.push_back(std::move(stage));
        keys = std::move(next);
    }
    staged.numerator.assign(entries.size(), -1);
    staged.denominator.assign(entries.size(), -1);
    for (std::size_t t = 0; t < keys.size(); ++t) {
        const auto k = static_cast<std::size_t>(keys[t].first / 2);
        (keys[t].first % 2 == 0 ? staged.numerator : staged.denominator)[k] = static_cast<int>(t);
    }
    return staged;
}

// The terms left after fixing the stage's variable at `value`.
std::vector<Rational> substituted(const Stage& stage, const std::vector<Rational>& terms, const Rational& value) {
    std::map<int, Rational> powers;
    std::vector<Rational> out(stage.outputs, Rational(0));
    for (std::size_t k = 0; k < terms.size(); ++k) {
        if (terms[k] == 0) continue;
        const int e = stage.exponent[k];
        if (e == 0) {
            out[static_cast<std::size_t>(stage.target[k])] += terms[k];
            continue;
        }
        auto [it, fresh] = powers.try_emplace(e, Rational(0));
        if (fresh) it->second = cln::expt(value, e);
        out[static_cast<std::size_t>(stage.target[k])] += terms[k] * it->second;
    }
    return out;
}

// The model's value once every variable is fixed; empty where a denominator vanishes there.
std::optional<RationalMatrix> modelValue(const StagedModel& staged, const std::vector<Rational>& terms, Index rows,
                                         Index cols) {
    RationalMatrix G(rows, cols);
    for (std::size_t k = 0; k < staged.numerator.size(); ++k) {
        const int d = staged.denominator[k], n = staged.numerator[k];
        const Rational q = d < 0 ? Rational(1) : terms[static_cast<std::size_t>(d)];
        if (q == 0) return std::nullopt;
        G(static_cast<Index>(k) / cols, static_cast<Index>(k) % cols) =
            n < 0 ? Rational(0) : terms[static_cast<std::size_t>(n)] / q;
    }
    return G;
}

// Step 3: the grid visited parameter by parameter, each level closing one parameter's blocks at
// its values (what is left is an LFR in the others, of lower order), so that the exact solves are
// of the order of the blocks still open, not of n at every point. A closing that meets a singular
// I - A_ii delta_i makes the point unusable (p may still be nonzero there: another grid is tried).
struct GridWalk {
    const StagedModel& model;
    const std::vector<int>& closingOrder;  // parameters, the largest blocks first
    const std::vector<Rational>& center;   // the LFR is in epsilon = delta - center
    const std::vector<long>& bounds;       // epsilon_i takes 0 .. D_i
    enum class Outcome { Equal, Different, Singular };

    // terms: the model's terms with the variables of the levels above fixed.
    Outcome walk(const ExactLfr& lfr, std::size_t level, const std::vector<Rational>& terms) {
        if (level == closingOrder.size()) {
            const std::optional<RationalMatrix> G = modelValue(model, terms, lfr.rows(), lfr.cols());
            if (!G) return Outcome::Singular;
            // Every parameter closed (and the constant block with the first): Fu is D.
            ExactLfr closed = lfr;
            if (closed.n() > 0) closed = closeBlocks(lfr, [](const BlockLabel&) { return std::optional<Rational>(); });
            return closed.D() == *G ? Outcome::Equal : Outcome::Different;
        }
        const int param = closingOrder[level];
        const auto i = static_cast<std::size_t>(param);
        for (long t = 0; t <= bounds[i]; ++t) {
            const Rational v = t;
            ExactLfr rest;
            try {
                rest = closeBlocks(lfr, [&](const BlockLabel& label) {
                    return label.isOf(param) ? std::optional<Rational>(v) : std::nullopt;
                });
            } catch (const NumericalError&) {
                return Outcome::Singular;
            }
            const Outcome o = walk(rest, level + 1, substituted(model.stages[level], terms, center[i] + v));
            if (o != Outcome::Equal) return o;
        }
        return Outcome::Equal;
    }
};

// The walk's cost in rational operations: at level l, one closing per point of the grid so far,
// each an update of the open part (m^2 r_l, m the order still open plus the outputs).
double walkWork(const ExactLfr& lfr, const std::vector<int>& closingOrder, const std::vector<long>& bounds) {
    double work = 0, closings = 1;
    auto open = static_cast<double>(lfr.n() - lfr.constantSize() + std::max(lfr.rows(), lfr.cols()));
    for (int param : closingOrder) {
        const auto r = static_cast<double>(lfr.parameterSize(param));
        closings *= static_cast<double>(bounds[static_cast<std::size_t>(param)] + 1);
        work += closings * open * open * std::max(r, 1.0);
        open -= r;
    }
    return work;
}

// The integrator block as the parameter `index` (w = 1/s is a variable of the proof like the others).
ExactLfr integratorAsParameter(const ExactLfr& lfr, int index) {
    std::vector<Block> blocks = lfr.blocks();
    for (auto& b : blocks)
        if (b.isIntegrator()) static_cast<BlockLabel&>(b) = BlockLabel::real(index);
    return mergeBlocks(ExactLfr(lfr.M(), blocks, lfr.rows(), lfr.cols()));
}

}  // namespace

Proof proveEqual(const ExactLfr& given, const GiNaC::matrix& expected, const std::vector<GiNaC::symbol>& parameters,
                 double maxWork) {
    const auto start = std::chrono::steady_clock::now();
    LFRC_ASSERT(given.rows() == expected.rows() && given.cols() == expected.cols(), "the LFR has the model's size");
    LFRC_ASSERT(!parameters.empty() || given.integratorSize() == 0, "1/s has a symbol");
    const ExactLfr lfr =
        given.integratorSize() > 0 ? integratorAsParameter(given, static_cast<int>(parameters.size()) - 1) : given;
    Proof proof;
    proof.largestBits = cas::largestBits(lfr.M());
    const std::vector<long> bounds = degreeBounds(lfr, expected, parameters);
    std::vector<int> closingOrder(parameters.size());
    std::iota(closingOrder.begin(), closingOrder.end(), 0);
    std::stable_sort(closingOrder.begin(), closingOrder.end(),
                     [&](int x, int y) { return lfr.parameterSize(x) > lfr.parameterSize(y); });
    double points = 1;
    for (long D : bounds) {
        proof.gridSizes.push_back(D + 1);
        points *= static_cast<double>(D + 1);
    }
    const double work = walkWork(lfr, closingOrder, bounds);
    if (work > maxWork) {
        proof.failure = "its grid of " + cas::shortest(points) + " points at order " + std::to_string(lfr.n()) +
                        " is beyond the proof's limit (about " + cas::shortest(std::round(work / maxWork)) +
                        " times its work)";
        return proof;
    }
    proof.points = static_cast<long>(points);
    std::vector<ExactEntry> entries;
    for (unsigned k = 0; k < expected.nops(); ++k) {
        const cas::Fraction f = cas::laurentOrFraction(expected.op(k), parameters);
        entries.push_back({exactTerms(f.numerator, parameters),
                           f.denominator == 1 ? std::vector<ExactTerm>{} : exactTerms(f.denominator, parameters)});
    }
    const StagedModel staged = stagedModel(entries, closingOrder);
    // The grid: delta_i = c_i + 0 .. c_i + D_i. The LFR is first written in epsilon = delta - c
    // ([Hecker, Lemma 2.8] with delta = c + epsilon, exact), so that the closings of the walk, which
    // leave the open parameters at epsilon = 0, meet I - A Delta at points near the grid, not at
    // delta = 0 (where a model with 1/V has its pole). Where a point is singular (p, a closing or
    // a q vanishes there), the grid is moved past itself; a few moves find one free of zeros.
    for (int shift = 0; shift < 4; ++shift) {
        std::vector<Rational> center(parameters.size());
        std::vector<ExactNormalizationMap> maps;
        for (std::size_t i = 0; i < parameters.size(); ++i) {
            center[i] = 1 + shift * (bounds[i] + 1);
            maps.push_back({cas::numericOf(center[i]), 1, 0});
        }
        ExactLfr shifted;
        try {
            shifted = normalize(lfr, maps);
        } catch (const NumericalError&) {
            continue;  // the center itself is singular
        }
        GridWalk grid{staged, closingOrder, center, bounds};
        const GridWalk::Outcome outcome = grid.walk(shifted, 0, staged.coefficients);
        if (outcome == GridWalk::Outcome::Different) {
            proof.refuted = true;
            proof.failure = "Fu(M, Delta) differs from the model at an exact grid point";
            return proof;
        }
        if (outcome == GridWalk::Outcome::Equal) {
            proof.proved = true;
            proof.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            return proof;
        }
    }
    proof.failure = "every grid tried meets a zero of det(I - A Delta) or of a denominator of the model";
    return proof;
}

}  // namespace lfrc::realize
