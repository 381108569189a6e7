// Pictures a user reads: the rewritten form as a tree (Graphviz) and the orders of `compare` as bars
// (cairo). The format follows the file's extension: .svg, .png or .pdf (the tree also .dot).
#pragma once
#include <string>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/reduce/form.hpp"

namespace lfrc::realize {

// Each node of the form (sum, product, concatenation, fraction, inverse, leaf) with the order it
// realizes to, per parameter {m 2, V 3} (reduce::writtenOrder); lfrc::Error when it cannot be drawn.
// `method` names the method in the caption.
void drawFormTree(const reduce::Form& form, const cas::Model& model, const std::string& method,
                  const std::string& path);

// One pair of bars per verified row: the order and the minimized order, each stacked by parameter;
// the lower bound as a dashed line; the best row's name marked with *.
void plotComparison(const Comparison& comparison, const cas::Model& model, const std::string& path);

}  // namespace lfrc::realize
