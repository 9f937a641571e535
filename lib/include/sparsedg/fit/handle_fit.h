#pragma once
// Handles: a few vertices with targets (`sparsedg fit --handles`, the Python module's
// Result.fit(handles=)). fitHandles fits the weights in the reference placement; fitHandlesLocally
// (fit/handle_edit.h) takes mesh IK's weights and then the handles the rest of the way with a local
// edit around them, the default fit's plate beyond it (`--falloff R`, editHandlesLocally below);
// fitHandlesRigidly is for targets that are not in the reference placement (motion-capture markers,
// points of a scan): the weights and a rigid motion of the whole pose are fitted together. Round 1:
// the motion that takes the start pose's handle vertices onto the targets (Kabsch; two handles, or
// any on one line, fix no spin about their line, which is turned the shortest way; one handle, a
// translation), then the weights fitted to the targets taken back by it (WeightFit, Reference
// placement, its stillness relaxed as the handles need). Each further round is one Gauss-Newton
// step of the weights at that stillness with the motion projected out of the handles' Jacobian (for
// any weights the best motion is Kabsch's), the motion then fitted again; alternating the two
// instead converges linearly and slowly where the weights can mimic part of a turn. It stops when a
// round moves the pose by less than 1e-5 of the diagonal (1% of kHandleReach, the handle distance
// the weight fit itself settles for), when no step lowers the objective, or after `maxRounds`
// rounds. Both report the worst handle.
#include <Eigen/Core>

#include "sparsedg/core/mesh.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/fit/weight_fit.h"

namespace sdg {

class LocalEditor;
class PoseModel;

struct HandleFit {
    WeightFitResult fit;        // the weights and the fit's counts (summed over the rounds)
    RigidMotion motion;         // pose (reference placement) -> the targets' placement; identity without
    Positions pose;             // the fitted pose (moved by `motion`), input units
    int rounds = 0;             // rigid: rounds run (the first, then each accepted joint step)
    double worstDistance = 0;   // the largest handle distance to its target, input units
    int worstVertex = -1;       // its vertex
    double worstShare = 0;      // worstDistance over the reference's bounding-box diagonal
    double falloff = 0;         // fitHandlesLocally: the edit's radius (the data's with kDataFalloff)
    double weightsWorstShare = 0;  // fitHandlesLocally: worstShare of the blend of its weights, before the edit
};

// `targets` in input units (targets.normalised must be false); `fit` is the model's.
HandleFit fitHandles(const PoseModel& model, WeightFit& fit, const VertexTargets& targets, const Eigen::VectorXd& start,
                     const WeightFitOptions& options);
// ParameterError for targets in normalised units; InputError for no handle or a position count
// that is not the vertex count.
void checkHandleTargets(const VertexTargets& targets);
// Sets out.worstDistance, worstVertex and worstShare from out.pose.
void measureHandles(const PoseModel& model, const VertexTargets& targets, HandleFit& out);
// The pose of `fit`'s weights alone (PoseModel::pose, reference placement) with its handle
// measures: what editHandlesLocally carries from.
HandleFit blendOfFit(const PoseModel& model, const VertexTargets& targets, const HandleFit& fit);
// That blend and the rigid motion that lays it on the handles (the identity unless they fix a
// rotation: three or more, not on one line; then Kabsch's of the blend's handles onto the targets).
struct LaidBlend {
    HandleFit blend;
    RigidMotion motion;
};
LaidBlend layBlendOnHandles(const PoseModel& model, const VertexTargets& targets, const HandleFit& fit);
// fitHandlesLocally's (fit/handle_edit.h) local edit of `fit` (mesh IK's, or any handle fit's:
// its weights are held, its pose is kept where the edit does not reach), with the caller's
// editor of `model` (kept across fits: its falloffs are cached); `start` as fitHandlesLocally's
// (the data's radius). The blend of the weights (blendOfFit), laid on the handles by their best
// rigid motion (three or more, not on one line), takes them the rest of the way by the edit's
// carried offsets; each vertex then gets the carry's pose where the carry's share s reaches it
// and `fit`'s own correction of the blend by the rest: pose = carried + (1 - s) (fit.pose -
// blend), s = 1 at the handles, 0 beyond the radius (LocalEditor::carriedShare).
// fitHandlesLocally is fitHandlesMeshIk and then this; with fitHandles' result (whose pose is its
// blend) the pose beyond the radius is the blend's.
HandleFit editHandlesLocally(const PoseModel& model, const LocalEditor& editor, const VertexTargets& targets,
                             const Eigen::VectorXd& start, const HandleFit& fit, double falloff,
                             const WeightFitOptions& options);
HandleFit fitHandlesRigidly(const PoseModel& model, WeightFit& fit, const VertexTargets& targets,
                            const Eigen::VectorXd& start, const WeightFitOptions& options, int maxRounds = 30);

}  // namespace sdg
