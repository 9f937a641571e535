#pragma once
// Handles: a few vertices with targets (`sparsedg fit --handles`, the Python module's
// Result.fit(handles=)). fitHandles fits the weights in the reference placement; fitHandlesLocally
// fits them first the same way and then takes the handles the rest of the way with a local edit
// around them (`--falloff R`); fitHandlesRigidly
// is for targets that are not in the reference placement (motion-capture markers, points of a
// scan): the weights and a rigid motion of the whole pose are fitted together. Round 1: the
// motion that takes the start pose's handle vertices onto the targets (Kabsch; a translation only
// for fewer than 3 handles, whose rotation is not determined), then the weights fitted to the
// targets taken back by it (WeightFit, Reference placement, its stillness relaxed as the handles
// need). Each further round is one Gauss-Newton step of the weights at that stillness with the
// motion projected out of the handles' Jacobian (for any weights the best motion is Kabsch's), the
// motion then fitted again; alternating the two instead converges linearly and slowly where the
// weights can mimic part of a turn. It stops when a round moves the pose by less than 1e-5 of the
// diagonal (1% of kHandleReach, the handle distance the weight fit itself settles for), when no
// step lowers the objective, or after `maxRounds` rounds. Both report the worst handle.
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
    double weightsWorstShare = 0;  // fitHandlesLocally: worstShare of the weights alone, before the edit
};

// `targets` in input units (targets.normalised must be false); `fit` is the model's.
HandleFit fitHandles(const PoseModel& model, WeightFit& fit, const VertexTargets& targets, const Eigen::VectorXd& start,
                     const WeightFitOptions& options);
// Weights first, then what they leave carried like a surface: the weights alone exactly as
// fitHandles fits them from `start` (with the options' stillness), then, the weights held, the
// offsets of a local edit (fit/local_editor.h) of radius `falloff` (share of the diagonal)
// around the handles take them the rest of the way (the offsets carried over the region the
// edit reaches, its border held). Beyond the radius of every handle the pose is the weights alone's, so as the radius
// goes to 0 the fit tends to the weights alone (`--falloff 0`). A handles file poses the whole
// figure this way; a drag (fit/local_drag.h) is a local edit from the pose it starts on and
// moves nothing beyond its radius. kDataFalloff (fit/handle_defaults.h): the radius is the
// largest reach in the data (fit/data_reach.h) of the handles that move from `start`'s pose,
// kDragFalloff where no component moves them.
HandleFit fitHandlesLocally(const PoseModel& model, const VertexTargets& targets, const Eigen::VectorXd& start,
                            double falloff, const WeightFitOptions& options);
// fitHandlesLocally's local edit on top of `weightsAlone`, fitHandles' result from `start` for
// the same targets and options, with the caller's editor of `model` (kept across fits: its
// falloffs are cached). fitHandlesLocally is fitHandles and then this.
HandleFit editHandlesLocally(const PoseModel& model, const LocalEditor& editor, const VertexTargets& targets,
                             const Eigen::VectorXd& start, const HandleFit& weightsAlone, double falloff,
                             const WeightFitOptions& options);
HandleFit fitHandlesRigidly(const PoseModel& model, WeightFit& fit, const VertexTargets& targets,
                            const Eigen::VectorXd& start, const WeightFitOptions& options, int maxRounds = 30);

}  // namespace sdg
