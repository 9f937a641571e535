#pragma once
// The articulated tube with capture-like noise on every vertex of every frame (seeded), as the
// lambda choice sees captured data, and the small settings its tests decompose it with
// (test_lambda_choice, test_decompose).
#include <random>

#include "sparsedg/decompose/decomposition.h"
#include "../support.h"

namespace sdg::test {

inline MeshSequence noisyTube(int frames, unsigned seed) {
    MeshSequence tube = articulatedTube(frames, 16, 20);
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, 0.002);
    for (Positions& frame : tube.frames)
        for (Eigen::Index i = 0; i < frame.size(); ++i) frame.data()[i] += noise(random);
    return tube;
}

inline DecompositionSettings smallNoisyTubeSettings() {
    DecompositionSettings s;
    s.solver.components = 3;
    s.solver.iterations = 15;
    s.globalMotion = Toggle::Off;
    s.threads = 1;
    return s;
}

}  // namespace sdg::test
