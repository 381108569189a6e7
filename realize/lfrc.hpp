// lfrc's public C++ interface in one include: #include <lfrc/lfrc.hpp>, link lfrc::lfrc (CMake) or
// `pkg-config --cflags --libs lfrc`. The layers, bottom up: a model of symbolic entries (cas), the
// rewritten forms (reduce), LFR objects and their algebra, the checks, the driver (realize, compare,
// linearize) and the exports. Each header can be included on its own as <lfrc/...> too.
#pragma once

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/model.hpp"
#include "lfrc/cas/nonlinear.hpp"
#include "lfrc/realize/check/bound.hpp"
#include "lfrc/realize/check/proof.hpp"
#include "lfrc/realize/check/verify.hpp"
#include "lfrc/realize/driver/best.hpp"
#include "lfrc/realize/driver/compare.hpp"
#include "lfrc/realize/driver/linearize.hpp"
#include "lfrc/realize/driver/methods.hpp"
#include "lfrc/realize/driver/options.hpp"
#include "lfrc/realize/driver/pipeline.hpp"
#include "lfrc/realize/driver/result_text.hpp"
#include "lfrc/realize/export/export.hpp"
#include "lfrc/realize/lfr/descriptor.hpp"
#include "lfrc/realize/lfr/lfr.hpp"
#include "lfrc/realize/lfr/minimize.hpp"
#include "lfrc/realize/lfr/normalize.hpp"
#include "lfrc/realize/lfr/system.hpp"
#include "lfrc/reduce/form.hpp"
