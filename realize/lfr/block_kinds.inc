// The kinds of block Delta may hold, one entry each, in the order mergeBlocks puts them (the
// integrator first [Hecker, (2.52)], then the constant block of (2.37), then the parameters' blocks by
// parameter). Everything that names, evaluates, normalizes, reduces or exports a block reads this
// list; adding a kind is an entry here plus its value in blockValue (realize/lfr/lfr.hpp).
//
// LFRC_BLOCK_KIND(Kind, word, ofParameter, name, mussvSign)
//   word:        how JSON, reports and exports name the kind
//   ofParameter: its blocks belong to a parameter (normalized with it, reduced by the n-D reduction,
//                uncertain in mu analysis, named by it); the others are fixed values, closed before mu
//                analysis, named by `name`
//   mussvSign:   the sign of the block's row [sign * r, 0] in mussv's blk (0: not an uncertainty)
LFRC_BLOCK_KIND(Integrator, "integrator", false, "1/s", 0)
LFRC_BLOCK_KIND(Constant, "constant", false, "1", 0)
LFRC_BLOCK_KIND(Real, "real", true, "", -1)
LFRC_BLOCK_KIND(Complex, "complex", true, "", 1)  // a complex scalar, repeated (RCT's ucomplex)
