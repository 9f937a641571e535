#include "sparsedg/evaluation/held_out_fit.h"

#include "sparsedg/core/errors.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

const char* heldOutFitName(HeldOutFit fit) { return fit == HeldOutFit::Vertex ? "vertex" : "features"; }

HeldOutFit parseHeldOutFit(const std::string& name) {
    if (name == "vertex") return HeldOutFit::Vertex;
    if (name == "features") return HeldOutFit::Features;
    throw ParameterError("--fit expects vertex or features, got '" + name + "'");
}

HeldOutSplit heldOutSplit(const std::vector<SequenceRange>& ranges, int frameCount, int trainEvery) {
    if (trainEvery < 1) throw ParameterError("--train-every must be at least 1 (1: all frames train and are measured)");
    HeldOutSplit split;
    for (const SequenceRange& r : sequenceRangesOrWhole(ranges, frameCount))
        for (int f = 0; f < r.frameCount; ++f) (f % trainEvery == 0 ? split.train : split.test).push_back(r.firstFrame + f);
    if (trainEvery == 1) split.test = split.train;  // training error of a set of poses
    return split;
}

HeldOutFitter::HeldOutFitter(const PoseModel& model, HeldOutFit fit) : model_(model), fit_(fit) {
    if (fit_ == HeldOutFit::Vertex) vertexFit_ = std::make_unique<WeightFit>(model_);
}

HeldOutFitter::~HeldOutFitter() = default;

Eigen::VectorXd HeldOutFitter::weights(const Positions& frame) {
    Eigen::VectorXd w = model_.fitWeights(frame);
    if (fit_ == HeldOutFit::Vertex) {
        // From the feature-space fit, minimising the centred error the protocol measures.
        vertexFit_->setWholeFrame(frame);
        w = vertexFit_->solve(w, wholeFrameFitOptions()).weights;
    }
    return w;
}

Positions HeldOutFitter::reproduce(const Positions& frame) { return model_.poseNormalised(weights(frame), &frame); }

}  // namespace sdg
