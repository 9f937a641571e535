#pragma once
// `sparsedg fit --handles --falloff R` (Python's fit(handles=, falloff=R), the marker measure's
// edit column): mesh IK's fit (fit/mesh_ik.h), then what its blend leaves carried over a local
// edit's region, mesh IK's pose beyond it (editHandlesLocally, fit/handle_fit.h). Its own unit:
// mesh IK's header needs HandleFit, so handle_fit cannot include it.
#include <Eigen/Core>

#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/mesh_ik.h"

namespace sdg {

// The default handle fit (fit/handle_plate.h), then near the handles what its blend leaves carried
// like a surface within a radius: the weights of fitHandlesMeshIk(model, targets, ik, start) (the
// blend that reaches the handles as far as the components allow, with the training frames'
// prior), held; their blend laid on the handles by their best rigid motion (three or more
// handles, not on one line); the offsets of a local edit (fit/local_editor.h) of radius `falloff`
// (share of the diagonal) take them the rest of the way, carried like a thin plate over the
// region the edit reaches, its border held; and where the carry reaches only in part, the rest of
// the default fit's own correction of the blend (editHandlesLocally, fit/handle_fit.h). So beyond
// the radius of every handle the pose is the default fit's plate before its rotation rounds
// (carryHandlesThinPlate with 0 rounds), and as the radius goes to 0 the fit tends to it. Not
// the turned plate: the local edit's own carry does not turn the blend's one-rings, and with the
// turned plate beyond the radius the pose changed with the radius by more than the rounds gain
// (dembones-bone trained on five frames, 12 markers: 0.50 at 0.1, 0.65 at 0.2-0.8; with the
// plate alone beyond it, 0.65 at every radius; docs/quality.md, "The turned plate").
// Before, the pose beyond the radius was the blend's (until issue 30's sixth session: at falloff
// 0.1 up to 4.3 times farther from unseen frames than at 0.3), then mesh IK's own (until its
// eleventh: the bundled example at 0.1 1.7 times farther than at 0.2; docs/quality.md, the
// falloff range).
// A handles file poses the whole figure this way; a drag (fit/local_drag.h) is a local edit from
// the pose it starts on and moves nothing beyond its radius. kDataFalloff
// (fit/handle_defaults.h): the radius is the largest reach in the data (fit/data_reach.h) of the
// handles that move from `start`'s pose (the rest's without one), kDragFalloff where no component
// moves them. `start` (optional) is also mesh IK's one start.
HandleFit fitHandlesLocally(const PoseModel& model, const VertexTargets& targets, double falloff, const MeshIkOptions& ik,
                            const Eigen::VectorXd* start = nullptr);

}  // namespace sdg
