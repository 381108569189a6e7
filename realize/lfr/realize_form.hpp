// Object-oriented realization [Hecker, §2.3.3] of a rewritten form: every expression realized as
// written from elementary LFRs, entries joined by concatenation, blocks merged [Hecker, Lemma 2.4].
#pragma once
#include <ginac/ginac.h>

#include <functional>

#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/reduce/form.hpp"

namespace lfrc::realize {

// Largest order the realizer builds (a dense M of that size must fit in memory).
constexpr long kDefaultMaxOrder = 5000;
constexpr long kLargestMaxOrder = 100000;  // --max-order may not go beyond: M would need 80 GB

// A scalar expression as written: sums in parallel, products in series, positive powers as
// repeated products, factors with negative powers joined as a left fraction [Hecker, Lemma 2.6].
Lfr realizeExpression(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& parameters);

// How the Entries leaves of a form are realized: as written (the default), or by a numerical method.
using LeafRealizer = std::function<Lfr(const GiNaC::matrix& entries)>;
Lfr realizeAsWritten(const GiNaC::matrix& entries, const std::vector<GiNaC::symbol>& parameters);

// A whole form; refuses (lfrc::Error) a form whose order would exceed maxOrder.
Lfr realizeForm(const reduce::Form& form, const std::vector<GiNaC::symbol>& parameters,
                long maxOrder = kDefaultMaxOrder);
// A whole form whose leaves are realized by `leaf` (no written-order limit: the leaf decides).
Lfr realizeForm(const reduce::Form& form, const LeafRealizer& leaf);

// --reduce-nodes: an order reduction applied to the realization of every node of the form as it is
// built (leaves with parameters, and every node above them), as the Robust Control Toolbox's "full"
// AutoSimplify and the LFR toolbox's minlfr on objects do: redundancy removed where it is created.
using NodeReduction = std::function<Lfr(const Lfr& node)>;
Lfr realizeForm(const reduce::Form& form, const std::vector<GiNaC::symbol>& parameters, long maxOrder,
                const NodeReduction& reduceNode);

// --exact: the same realization in rationals, from the form's exact numbers (lfrc::Error where a
// constant of the form is known only in floating point).
ExactLfr realizeFormExactly(const reduce::Form& form, const std::vector<GiNaC::symbol>& parameters,
                            long maxOrder = kDefaultMaxOrder);

}  // namespace lfrc::realize
