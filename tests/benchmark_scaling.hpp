// lfrc-bench --scaling (tests/benchmark_scaling.cpp).
#pragma once

namespace lfrc::bench {
int runScaling();
}  // namespace lfrc::bench
