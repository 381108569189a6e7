// The many-parameter model families of lfrc-bench --parameters (tests/benchmark_models.cpp), as
// model files' JSON text.
#pragma once
#include <string>

namespace lfrc::bench {

// A chain of `masses` masses m_i joined by springs k_i and dampers c_i (the first to a wall): 3n
// parameters. As a matrix, A of x' = A x (x positions and velocities); as a descriptor system,
// E = diag(I, M), the force on the last mass in, its position out.
std::string chainModel(int masses, bool descriptor);
// A size x size matrix, about a third of its entries polynomials of one to three terms of degree
// one or two in `parameters` parameters p1.. in [-1, 1] (each occurs), a quarter of those divided
// by 2 + p_j. The same text for the same arguments.
std::string randomSparseModel(int size, int parameters, unsigned seed);
// A transport aircraft's lateral motion with 14 uncertain derivatives and `modes` flexible modes of
// uncertain frequency sharing an uncertain damping: 15 + modes parameters, a descriptor system.
std::string flexibleAircraftModel(int modes);

}  // namespace lfrc::bench
