// What the single-element conversions of [Hecker, §3.3] share: each rewrites one entry for a given
// ordering of its parameters; scalarPass applies one to every entry and never makes an entry worse,
// orderingSearch describes the try-hard search over the orderings of every entry.
#pragma once
#include <functional>

#include "lfrc/reduce/pass.hpp"

namespace lfrc::reduce {

using EntryRewrite = std::function<GiNaC::ex(const GiNaC::ex& entry, const Ordering& order)>;

// Beyond this many parameters in an entry, only the orderings of the ones with the highest
// powers are searched; the others follow them in model order.
constexpr std::size_t kMaxPermutedParameters = 8;

// k! and the rank-th permutation of `items` in lexicographic order of their positions (rank < k!).
long factorial(std::size_t k);
Ordering nthPermutation(Ordering items, long rank);
// The rank-th permutation in an order whose first position changes fastest: ranks 0..k-1 put each
// item first once (rank 0 is `items` itself). For one-group searches cut by a budget: the first
// candidates lead with every item, rather than all leading with the first one.
Ordering nthPermutationLeadingFirst(Ordering items, long rank);

// The parameters that occur in an entry, in model order.
Ordering entryParameters(const GiNaC::ex& entry, const std::vector<GiNaC::symbol>& parameters);
// The default ordering: highest power first (ties in model order), as [Hecker, §3.3.1] advises.
Ordering defaultOrdering(const GiNaC::ex& entry, const std::vector<GiNaC::symbol>& parameters);
// A user ordering restricted to the entry's parameters; the entry's others follow in model order.
Ordering restrictOrdering(const Ordering& preferred, const GiNaC::ex& entry,
                          const std::vector<GiNaC::symbol>& parameters);

// No LFR of the entry is of lower order: per parameter, the degree of the entry as a rational
// function of it (max of numerator and denominator degree; of a Laurent polynomial, its highest
// power plus its lowest reciprocal power). An entry written at this floor is kept as written.
std::vector<long> entryOrderFloors(const GiNaC::ex& entry, const std::vector<GiNaC::symbol>& parameters);
long entryOrderFloor(const GiNaC::ex& entry, const std::vector<GiNaC::symbol>& parameters);
// No LFR of the matrix is of lower order: per parameter, the largest of its entries' floors (the
// simple bound of [Hecker, §3.6], without fixing the other parameters).
long matrixOrderFloor(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& parameters);

// The smallest of: the entry as written, its expanded form, the rewritten form (ties: earlier).
GiNaC::ex smallestForm(const GiNaC::ex& entry, const GiNaC::ex& rewritten,
                       const std::vector<GiNaC::symbol>& parameters);

// The entry as written when it is at its floor (the rewrite is not tried: GiNaC's factor() alone
// can take a minute on (x + y)^30 + 1), else smallestForm of it and its rewrite by `order`.
GiNaC::ex smallestRewrite(const GiNaC::ex& entry, const EntryRewrite& rewrite, const Ordering& order,
                          const std::vector<GiNaC::symbol>& parameters);

// The pass on a whole matrix, each entry with options.ordering (restricted to the entry) or,
// without one, its default ordering.
Rewritten scalarPass(const GiNaC::matrix& m, const EntryRewrite& rewrite, const PassOptions& options);

// --tryhard: every ordering of each entry's parameters, independently per entry (one group each).
SearchSpace orderingSearch(const GiNaC::matrix& m, const EntryRewrite& rewrite, const PassOptions& options);

}  // namespace lfrc::reduce
