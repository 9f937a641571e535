#pragma once
// How unseen frames are fitted and reproduced, the one rule of the held-out protocol
// (docs/method.md section 8) that `evaluate` (pipeline/held_out_evaluation.h) and the choice of
// lambda by validation (pipeline/lambda_choice.h) both follow.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/sequence_ranges.h"

namespace sdg {

class PoseModel;
class WeightFit;

// How an unseen frame's weights are fitted: least squares in the solver's scaled feature space
// (the paper's), or that fit refined in vertex space, where the errors are measured (WeightFit:
// unbounded, the translation free as the measurement's centring, never worse than its start).
enum class HeldOutFit { Vertex, Features };
const char* heldOutFitName(HeldOutFit fit);        // "vertex" / "features"
HeldOutFit parseHeldOutFit(const std::string& name);  // throws ParameterError

// The frames that train and those that are measured: frames 0, n, 2n, ... of each sequence train
// (counted from its own first frame; `ranges` empty: one sequence), the others are the test
// frames; with n = 1 every frame trains and is measured. Ascending frame indices of the set.
struct HeldOutSplit {
    std::vector<int> train, test;
};
HeldOutSplit heldOutSplit(const std::vector<SequenceRange>& ranges, int frameCount, int trainEvery);

// Fits unseen frames of one model, one after the other (the vertex fit's factorisation is kept).
class HeldOutFitter {
public:
    HeldOutFitter(const PoseModel& model, HeldOutFit fit = HeldOutFit::Vertex);
    ~HeldOutFitter();
    HeldOutFitter(const HeldOutFitter&) = delete;
    HeldOutFitter& operator=(const HeldOutFitter&) = delete;

    // The weights of `frame` (the decomposition's normalised, aligned space).
    Eigen::VectorXd weights(const Positions& frame);
    // Its reproduction, same space: the pose at weights(frame), each connected component
    // translated onto the frame's centroid (both methods).
    Positions reproduce(const Positions& frame);

private:
    const PoseModel& model_;
    HeldOutFit fit_;
    std::unique_ptr<WeightFit> vertexFit_;
};

}  // namespace sdg
