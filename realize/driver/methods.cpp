#include "lfrc/realize/driver/methods.hpp"

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/driver/best.hpp"
#include "lfrc/realize/lfr/nasa.hpp"
#include "lfrc/reduce/confrac.hpp"
#include "lfrc/reduce/direct.hpp"
#include "lfrc/reduce/etd.hpp"
#include "lfrc/reduce/horner.hpp"
#include "lfrc/reduce/lht.hpp"
#include "lfrc/reduce/morton.hpp"
#include "lfrc/reduce/parfrac.hpp"
#include "lfrc/reduce/vs.hpp"

namespace lfrc::realize {

const std::vector<Method>& methods() {
    static const std::vector<Method> list{
        {"none", "every entry expanded (a rational one as numerator over denominator): the order metric [Hecker, §3.2]",
         0, true, reduce::none, nullptr, nullptr, true, false, true},
        {"written", "the entries as written: sums in parallel, products in series, nothing expanded", 0, false,
         reduce::written, nullptr, nullptr, true, false, true},
        {"horner", "nested multivariate Horner forms [Hecker, §3.3.1], also of the rational factors",
         kTakesTryHard | kTakesOrder, true, reduce::horner, reduce::hornerSearch, nullptr, true},
        {"parfrac", "multivariate partial fractions [Hecker, §3.3.2]", kTakesTryHard | kTakesOrder, true,
         reduce::parfrac, reduce::parfracSearch, nullptr, true},
        {"confrac", "continued fractions w.r.t. the first parameter [Hecker, §3.3.3]", kTakesTryHard | kTakesOrder,
         true, reduce::confrac, reduce::confracSearch, nullptr, true},
        {"morton", "Morton's method: G0 + sum c_i(delta) L_i R_i from the SVD [Hecker, §3.4.1]", kTakesCoefficients,
         false, reduce::morton},
        {"td", "tree decomposition [Hecker, §3.4.2, Algorithm 1]", 0, false, reduce::td},
        {"etd", "enhanced tree decomposition [Hecker, §3.4.2, Algorithm 2]", kTakesBeam | kTakesExhaustive, false,
         reduce::etd},
        {"vs_etd", "variable splitting G = V U with condensation, both factors by the ETD [Hecker, §3.5]",
         kTakesTryHard | kTakesSplit | kTakesBeam, false, reduce::vsEtd, reduce::vsEtdSearch},
        {"vs_elementwise",
         "variable splitting of each entry on its own (its best split), the entries concatenated, each factor "
         "by the ETD [Hecker, §3.5, §4.2]",
         kTakesTryHard | kTakesBeam, false, reduce::vsElementwise, reduce::vsElementwiseSearch},
        {"lht",
         "Logic-Horner-Tree: metrics-driven affine factorizations and sum decompositions, no search "
         "[Marcos et al., §2.1]",
         kTakesTryHard, false, reduce::lht, reduce::lhtSearch},
        {"vs_lht",
         "variable splitting G = V U with condensation, both factors by the Logic-Horner-Tree "
         "[Marcos et al., §2.1, footnote 3]",
         kTakesTryHard | kTakesSplit, false, reduce::vsLht, reduce::vsLhtSearch},
        {"nasa",
         "numerical matrix method (NASA lft_model) from the coefficient matrices, rational matrices through a "
         "polynomial fraction [Belcastro et al., §2.1]",
         kTakesTryHard | kTakesOrder, false, nullptr, nasaSearch, nasa},
        {"best",
         "multi-start: every symbolic method's form, judged by its order after n-D reduction; --tryhard: the deep "
         "search, also every split, chain and tie-break of their searches [Hecker, §5.1, Table 5.8]",
         kTakesTryHard | kTakesBeam, false, best, bestSearch, nullptr, false, true},
    };
    return list;
}

std::string methodNames(const std::string& separator) {
    std::string out;
    for (const auto& m : methods()) out += (out.empty() ? "" : separator) + m.name;
    return out;
}

const Method& findMethod(const std::string& name) {
    if (name.empty()) return findMethod(kDefaultMethod);
    for (const auto& m : methods())
        if (name == m.name) return m;
    throw InputError("unknown method '" + name + "' (known: " + methodNames(", ") + ")");
}

std::string methodsTaking(MethodOption option) {
    std::string out;
    for (const auto& m : methods())
        if (m.accepts(option)) out += (out.empty() ? "" : ", ") + std::string(m.name);
    return out.empty() ? "no method" : out;
}

}  // namespace lfrc::realize
