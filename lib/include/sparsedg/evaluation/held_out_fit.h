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

// The vertex fit's pull towards the feature-space weights w_f it starts from (evaluate
// --fit-pull P, issue 31): the refinement minimises |x(w) - frame|^2 + mu |w - w_f|^2 with
// mu = P tr(J^T J) / K, J the Jacobian of the centred positions at w_f. tr(J^T J) / K is the data
// term's mean curvature per weight, so P is a share of it and scale-free: the same for any vertex
// count (both terms sum over the vertices), length unit (both scale with its square), component
// scale (w -> w / c, J -> c J) and K (a mean per weight). 0: no pull (the plain vertex fit);
// large P: the feature-space weights.
constexpr double kDefaultFitPull = 0;
void checkFitPull(double pull);  // throws ParameterError naming --fit-pull unless finite and >= 0
// mu for `pull` at w (the fit's targets set); exposed for its test.
double fitPullStrength(const WeightFit& fit, const PoseModel& model, const Eigen::VectorXd& w, double pull);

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
    // pull: the vertex fit's pull towards the feature-space weights (fitPullStrength; ignored by
    // the features fit).
    HeldOutFitter(const PoseModel& model, HeldOutFit fit = HeldOutFit::Vertex, double pull = kDefaultFitPull);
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
    double pull_;
    std::unique_ptr<WeightFit> vertexFit_;
};

}  // namespace sdg
