#pragma once
// Handles: a few vertices with targets (`sparsedg fit --handles`, the Python module's
// Result.fit(handles=)). fitHandles fits the weights in the reference placement; fitHandlesLocally
// a local edit around the handles on top of them (`--falloff`); fitHandlesRigidly
// is for targets that are not in the reference placement (motion-capture markers, points of a
// scan): the weights and a rigid motion of the whole pose are fitted together, by alternation.
// The motion starts as the one that takes the rest pose's handle vertices onto the targets
// (Kabsch; a translation only for fewer than 3 handles, whose rotation is not determined); then,
// in turn, the weights are fitted to the targets taken back by the motion (WeightFit, Reference
// placement) and the motion is fitted again to the posed handles, until the motion changes by
// less than 1e-9 of the diagonal or `maxRounds` rounds have run. Both report the worst handle.
#include <Eigen/Core>

#include "sparsedg/core/mesh.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/fit/weight_fit.h"

namespace sdg {

class PoseModel;

struct HandleFit {
    WeightFitResult fit;        // the weights and the fit's counts (summed over the rounds)
    RigidMotion motion;         // pose (reference placement) -> the targets' placement; identity without
    Positions pose;             // the fitted pose (moved by `motion`), input units
    int rounds = 0;             // rigid: alternations run
    double worstDistance = 0;   // the largest handle distance to its target, input units
    int worstVertex = -1;       // its vertex
    double worstShare = 0;      // worstDistance over the reference's bounding-box diagonal
    // fitHandlesLocally: the local edit's weight changes (fit.weights are then the start's,
    // unchanged); empty otherwise.
    Eigen::VectorXd localChange;
    double componentShare = 1;  // fitHandlesLocally: LocalEditFit::componentShare
    double falloff = 0;         // fitHandlesLocally: the edit's radius (the data's with kDataFalloff)
};

// `targets` in input units (targets.normalised must be false); `fit` is the model's.
HandleFit fitHandles(const PoseModel& model, WeightFit& fit, const VertexTargets& targets, const Eigen::VectorXd& start,
                     const WeightFitOptions& options);
// A local edit around the handles (fit/local_editor.h) of radius `falloff` (share of the
// diagonal) on top of the weights `start`; kDataFalloff (fit/handle_defaults.h): the largest reach
// in the data (fit/data_reach.h) of the handles that move, kDragFalloff where no component moves them.
HandleFit fitHandlesLocally(const PoseModel& model, const VertexTargets& targets, const Eigen::VectorXd& start,
                            double falloff, const WeightFitOptions& options);
HandleFit fitHandlesRigidly(const PoseModel& model, WeightFit& fit, const VertexTargets& targets,
                            const Eigen::VectorXd& start, const WeightFitOptions& options, int maxRounds = 30);

}  // namespace sdg
