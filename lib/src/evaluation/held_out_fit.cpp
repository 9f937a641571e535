#include "sparsedg/evaluation/held_out_fit.h"

#include <cmath>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/pose_reconstructor.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

const char* heldOutFitName(HeldOutFit fit) { return fit == HeldOutFit::Vertex ? "vertex" : "features"; }

HeldOutFit parseHeldOutFit(const std::string& name) {
    if (name == "vertex") return HeldOutFit::Vertex;
    if (name == "features") return HeldOutFit::Features;
    throw ParameterError("--fit expects vertex or features, got '" + name + "'");
}

void checkFitPull(double pull) {
    if (!(pull >= 0) || !std::isfinite(pull)) throw ParameterError("--fit-pull must be finite and >= 0 (0: no pull)");
}

double fitPullStrength(const WeightFit& fit, const PoseModel& model, const Eigen::VectorXd& w, double pull) {
    checkFitPull(pull);
    const int K = static_cast<int>(w.size());
    if (pull == 0 || K == 0) return 0;
    Eigen::MatrixXd J;  // rows 3 v + axis, the positions before the free translation
    fit.targetPositions(w, &J);
    // The free translation takes out each group's mean, as the fit's residuals do: per connected
    // component for deformation gradients, the whole mesh for vertex SPLOCS (weight_fit.h).
    const int V = static_cast<int>(J.rows() / 3);
    const PoseReconstructor* r = model.reconstructor();
    std::vector<int> group(static_cast<size_t>(V), 0);
    int groups = 1;
    if (r) {
        group = r->vertexComponentIds();
        groups = r->componentCount();
    }
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(3 * groups, K);
    Eigen::VectorXd count = Eigen::VectorXd::Zero(groups);
    for (int v = 0; v < V; ++v) {
        mean.middleRows<3>(3 * group[v]) += J.middleRows<3>(3 * v);
        count(group[v]) += 1;
    }
    for (int g = 0; g < groups; ++g)
        if (count(g) > 0) mean.middleRows<3>(3 * g) /= count(g);
    double trace = 0;  // tr(J^T J) of the centred J, summed in vertex order (one thread)
    for (int v = 0; v < V; ++v) trace += (J.middleRows<3>(3 * v) - mean.middleRows<3>(3 * group[v])).squaredNorm();
    return pull * trace / K;
}

HeldOutSplit heldOutSplit(const std::vector<SequenceRange>& ranges, int frameCount, int trainEvery) {
    if (trainEvery < 1) throw ParameterError("--train-every must be at least 1 (1: all frames train and are measured)");
    HeldOutSplit split;
    for (const SequenceRange& r : sequenceRangesOrWhole(ranges, frameCount))
        for (int f = 0; f < r.frameCount; ++f) (f % trainEvery == 0 ? split.train : split.test).push_back(r.firstFrame + f);
    if (trainEvery == 1) split.test = split.train;  // training error of a set of poses
    return split;
}

HeldOutFitter::HeldOutFitter(const PoseModel& model, HeldOutFit fit, double pull) : model_(model), fit_(fit), pull_(pull) {
    checkFitPull(pull_);
    if (fit_ == HeldOutFit::Vertex) vertexFit_ = std::make_unique<WeightFit>(model_);
}

HeldOutFitter::~HeldOutFitter() = default;

Eigen::VectorXd HeldOutFitter::weights(const Positions& frame) {
    Eigen::VectorXd w = model_.fitWeights(frame);
    if (fit_ == HeldOutFit::Vertex) {
        // From the feature-space fit, minimising the centred error the protocol measures.
        vertexFit_->setWholeFrame(frame);
        WeightFitOptions options = wholeFrameFitOptions();
        options.mu = fitPullStrength(*vertexFit_, model_, w, pull_);  // towards w, the start
        w = vertexFit_->solve(w, options).weights;
    }
    return w;
}

Positions HeldOutFitter::reproduce(const Positions& frame) { return model_.poseNormalised(weights(frame), &frame); }

}  // namespace sdg
