// The kinds of block Delta may hold, one entry each, in the order mergeBlocks puts them (the
// integrator first [Hecker, (2.52)], then the constant block of (2.37), then the parameters' blocks by
// parameter). Everything that names, evaluates, normalizes, reduces or exports a block reads this
// list; adding a kind is an entry here plus its value in blockValue (realize/lfr/lfr.hpp).
//
// LFRC_BLOCK_KIND(Kind, word, ofParameter, scalar, name, mussvSign)
//   word:        how JSON, reports and exports name the kind
//   ofParameter: its blocks belong to a parameter (normalized with it, uncertain in mu analysis, named
//                by it); the others are fixed values, closed before mu analysis, named by `name`
//   scalar:      a block is delta I_r, a repeated scalar (its coordinates may be scaled, transformed and
//                reduced apart: the n-D reduction); otherwise an r x r matrix (unmodelled dynamics),
//                whose coordinates stay as they are, and two occurrences of which are two blocks
//   mussvSign:   mussv's blk row: [sign * r, 0] for a scalar block, [r r] for a full one (0: not an
//                uncertainty)
LFRC_BLOCK_KIND(Integrator, "integrator", false, true, "1/s", 0)
LFRC_BLOCK_KIND(Constant, "constant", false, true, "1", 0)
LFRC_BLOCK_KIND(Real, "real", true, true, "", -1)
LFRC_BLOCK_KIND(Complex, "complex", true, true, "", 1)  // a complex scalar, repeated (RCT's ucomplex)
LFRC_BLOCK_KIND(Full, "full", true, false, "", 1)       // a full complex matrix, ||Delta|| <= 1 (RCT's ultidyn)
