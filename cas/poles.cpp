#include "lfrc/cas/poles.hpp"

#include <cmath>
#include <random>

#include "lfrc/cas/laurent.hpp"

namespace lfrc::cas {
using namespace GiNaC;

namespace {

// Beyond this degree in one parameter, Sturm sequences are not computed (their coefficients grow).
constexpr int kMaxSturmDegree = 60;
// Boxes the interval search may look at before it falls back on samples.
constexpr int kMaxBoxes = 4096;
constexpr int kFallbackSamples = 2000;

int sign(const numeric& v) { return v.is_zero() ? 0 : (v.is_positive() ? 1 : -1); }

numeric valueAt(const ex& p, const std::vector<symbol>& symbols, const std::vector<numeric>& point) {
    exmap at;
    for (std::size_t i = 0; i < symbols.size(); ++i) at[symbols[i]] = point[i];
    return ex_to<numeric>(p.subs(at));
}

// --- One parameter: the Sturm sequence counts the distinct real roots in (a, b] exactly ---

std::vector<ex> sturmSequence(const ex& p, const symbol& x) {
    std::vector<ex> sequence{p, p.diff(x)};
    while (!sequence.back().is_zero() && sequence.back().degree(x) > 0) {
        const ex r = rem(sequence[sequence.size() - 2], sequence.back(), x).expand();
        if (r.is_zero()) break;
        sequence.push_back(-r);
    }
    return sequence;
}

int signChanges(const std::vector<ex>& sequence, const symbol& x, const numeric& at) {
    int changes = 0, last = 0;
    for (const auto& q : sequence) {
        const int s = sign(ex_to<numeric>(q.subs(x == at)));
        if (s == 0) continue;
        if (last != 0 && s != last) ++changes;
        last = s;
    }
    return changes;
}

ZeroSearch univariateZero(const ex& p, const symbol& x, const numeric& lo, const numeric& hi) {
    ZeroSearch out;
    out.how = "Sturm sequence";
    for (const numeric& end : {lo, hi})
        if (ex_to<numeric>(p.subs(x == end)).is_zero()) {
            out.outcome = ZeroSearch::Outcome::Zero;
            out.point = {end};
            return out;
        }
    const auto sequence = sturmSequence(p, x);
    if (signChanges(sequence, x, lo) == signChanges(sequence, x, hi)) return out;
    // A root in (lo, hi): bisect on the root count to a short interval, report its midpoint.
    numeric a = lo, b = hi;
    for (int step = 0; step < 40; ++step) {
        const numeric mid = (a + b) / 2;
        if (ex_to<numeric>(p.subs(x == mid)).is_zero()) {
            a = b = mid;
            break;
        }
        if (signChanges(sequence, x, a) != signChanges(sequence, x, mid)) b = mid;
        else a = mid;
    }
    out.outcome = ZeroSearch::Outcome::Zero;
    out.point = {(a + b) / 2};
    return out;
}

// --- Several parameters: interval bounds of the expanded polynomial on sub-boxes ---

struct Interval {
    double lo, hi;
};

// Bounds of x^k for x in [lo, hi].
Interval powerBounds(const Interval& x, int k) {
    if (k == 0) return {1, 1};
    const double a = std::pow(x.lo, k), b = std::pow(x.hi, k);
    if (k % 2 == 1 || x.lo >= 0) return {std::min(a, b), std::max(a, b)};
    if (x.hi <= 0) return {std::min(a, b), std::max(a, b)};
    return {0, std::max(a, b)};
}

Interval multiply(const Interval& a, const Interval& b) {
    const double p[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

struct Term {
    double coefficient;
    std::vector<int> exponents;
};

// Sum of the monomials' bounds, widened by the rounding that doubles can have made.
Interval polynomialBounds(const std::vector<Term>& terms, const std::vector<Interval>& box) {
    double lo = 0, hi = 0, magnitude = 0;
    for (const auto& t : terms) {
        Interval v{t.coefficient, t.coefficient};
        for (std::size_t i = 0; i < box.size(); ++i) v = multiply(v, powerBounds(box[i], t.exponents[i]));
        lo += v.lo;
        hi += v.hi;
        magnitude += std::max(std::abs(v.lo), std::abs(v.hi));
    }
    const double slack = 1e-12 * magnitude + 1e-300;
    return {lo - slack, hi + slack};
}

ZeroSearch multivariateZero(const ex& p, const Box& box) {
    ZeroSearch out;
    out.how = "interval bounds";
    std::vector<Term> terms;
    for (const auto& t : laurentTerms(p, box.parameters))
        terms.push_back({ex_to<numeric>(t.coefficient).to_double(), t.exponents});
    const std::size_t k = box.parameters.size();
    int seenSign = 0;
    std::vector<numeric> seenPoint;
    // A sign change between two exact values is a zero on the segment joining them (the box is
    // convex): bisected to a point next to the zero.
    auto zeroBetween = [&](std::vector<numeric> a, std::vector<numeric> b) {
        const int signA = sign(valueAt(p, box.parameters, a));
        for (int step = 0; step < 40 && signA != 0; ++step) {
            std::vector<numeric> mid(k);
            for (std::size_t i = 0; i < k; ++i) mid[i] = (a[i] + b[i]) / 2;
            const int s = sign(valueAt(p, box.parameters, mid));
            if (s == 0) {
                a = mid;
                break;
            }
            (s == signA ? a : b) = mid;
        }
        out.outcome = ZeroSearch::Outcome::Zero;
        out.point = a;
    };
    auto signAt = [&](const std::vector<numeric>& point) -> bool {
        const int s = sign(valueAt(p, box.parameters, point));
        if (s == 0) {
            out.outcome = ZeroSearch::Outcome::Zero;
            out.point = point;
            return true;
        }
        if (seenSign != 0 && s != seenSign) {
            zeroBetween(seenPoint, point);
            return true;
        }
        seenSign = s;
        seenPoint = point;
        return false;
    };
    struct SubBox {
        std::vector<numeric> lo, hi;
    };
    std::vector<SubBox> pending{{box.min, box.max}};
    int examined = 0;
    while (!pending.empty() && examined < kMaxBoxes) {
        SubBox b = pending.back();
        pending.pop_back();
        ++examined;
        std::vector<Interval> bounds(k);
        std::vector<numeric> centre(k);
        for (std::size_t i = 0; i < k; ++i) {
            bounds[i] = {b.lo[i].to_double(), b.hi[i].to_double()};
            centre[i] = (b.lo[i] + b.hi[i]) / 2;
        }
        const Interval range = polynomialBounds(terms, bounds);
        if (range.lo > 0 || range.hi < 0) {  // no zero in this box; its centre has the box's sign
            if (signAt(centre)) return out;
            continue;
        }
        if (signAt(centre) || signAt(b.lo) || signAt(b.hi)) return out;
        std::size_t widest = 0;  // bisect the widest side, relative to the whole box
        double width = -1;
        for (std::size_t i = 0; i < k; ++i) {
            const double w = ((b.hi[i] - b.lo[i]) / (box.max[i] - box.min[i])).to_double();
            if (w > width) width = w, widest = i;
        }
        SubBox left = b, right = b;
        left.hi[widest] = right.lo[widest] = centre[widest];
        pending.push_back(left);
        pending.push_back(right);
    }
    if (pending.empty()) return out;
    // Undecided: random samples of the undecided boxes; a sign change still proves a zero.
    out.proven = false;
    out.how = "samples";
    std::mt19937_64 gen(1);
    std::uniform_int_distribution<int> step(0, 1024);
    for (int s = 0; s < kFallbackSamples; ++s) {
        const SubBox& b = pending[s % pending.size()];
        std::vector<numeric> point(k);
        for (std::size_t i = 0; i < k; ++i) point[i] = b.lo[i] + (b.hi[i] - b.lo[i]) * numeric(step(gen), 1024);
        if (signAt(point)) {
            out.proven = true;
            return out;
        }
    }
    out.outcome = ZeroSearch::Outcome::Undecided;
    return out;
}

}  // namespace

ZeroSearch findZero(const ex& p, const Box& box) {
    std::vector<std::size_t> used;
    for (std::size_t i = 0; i < box.parameters.size(); ++i)
        if (p.has(box.parameters[i])) used.push_back(i);
    ZeroSearch out;
    if (used.empty()) {
        out.how = "constant";
        if (p.is_zero()) out.outcome = ZeroSearch::Outcome::Zero;
        return out;
    }
    if (used.size() == 1 && p.degree(box.parameters[used[0]]) <= kMaxSturmDegree) {
        const std::size_t i = used[0];
        ZeroSearch one = univariateZero(p.expand(), box.parameters[i], box.min[i], box.max[i]);
        if (one.outcome == ZeroSearch::Outcome::Zero) {
            std::vector<numeric> point(box.parameters.size());
            for (std::size_t j = 0; j < point.size(); ++j) point[j] = (box.min[j] + box.max[j]) / 2;
            point[i] = one.point[0];
            one.point = point;
        }
        return one;
    }
    return multivariateZero(p.expand(), box);
}

}  // namespace lfrc::cas
