#pragma once
// sparsedg bench: one case (a data set or a synthetic grid with its settings) and its rows: the
// stages one by one, whole decompositions per component solver, poses and the weight fit.
#include <string>
#include <vector>

#include "sparsedg/decompose/decomposition.h"

namespace sdg::cli::bench {

struct Case {
    std::string label;
    std::string folder;       // empty: synthetic
    int synthTriangles = 0, synthFrames = 0;
    DecompositionSettings settings;
    std::vector<ComponentSolver> solvers;  // of the whole decompositions
    bool stages = true;
};

// The decomposition of a case: a fixed schedule (tolerance 0, every run does all iterations).
DecompositionSettings makeSettings(Method method, int K, double dMin, double dMax, int iterations, bool compat);
void runCase(const Case& c, int repeats, int decomposeRepeats);

}  // namespace sdg::cli::bench
