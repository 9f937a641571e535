#pragma once
// What the choice of lambda by validation tried and what it picked (pipeline/lambda_choice.h): a
// plain record, kept with the decomposition and in its result file, so that `sparsedg info`, the
// CLI and the studio can say what was chosen and why.
#include <vector>

namespace sdg {

struct LambdaCandidate {
    double lambda = 0;
    double validationErms = 0;  // E_rms (x1000, normalised units) on the validation frames
    double movingShare = 0;     // mean share of vertices a live component moves by > 1% of the diagonal
    int deadComponents = 0;     // components that move no vertex by 1% of the diagonal (evaluation/locality.h)
};

struct LambdaChoiceReport {
    std::vector<LambdaCandidate> candidates;  // in the order tried (ascending lambda)
    int chosen = -1;                          // index into candidates; -1: no choice was made
    int trainingFrames = 0;                   // frames the candidates were decomposed on
    int validationFrames = 0;                 // frames they were measured on

    bool empty() const { return candidates.empty(); }
    double chosenLambda() const { return candidates.at(static_cast<size_t>(chosen)).lambda; }
};

}  // namespace sdg
