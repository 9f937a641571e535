#pragma once
// `sparsedg fit --handles --falloff R` (Python's fit(handles=, falloff=R), the marker measure's
// edit column): mesh IK's weights (fit/mesh_ik.h), then what their blend leaves carried over a
// local edit's region (editHandlesLocally, fit/handle_fit.h). Its own unit: mesh IK's header
// needs HandleFit, so handle_fit cannot include it.
#include <Eigen/Core>

#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/mesh_ik.h"

namespace sdg {

// Mesh IK's weights, then what their blend leaves carried like a surface: the weights of
// fitHandlesMeshIk(model, targets, ik, start) (the blend that reaches the handles as far as the
// components allow, with the training frames' prior), then, those weights held, the offsets of a
// local edit (fit/local_editor.h) of radius `falloff` (share of the diagonal) around the handles
// take them the rest of the way (carried over the region the edit reaches, its border held).
// Beyond the radius of every handle the pose is the blend's (PoseModel::pose of the weights), so
// as the radius goes to 0 the fit tends to it. Mesh IK's own pose carries what the blend leaves
// over the whole surface harmonically; starting the edit from its weights instead of the weights
// alone (fitHandles, `--falloff 0`) brought the marker measure's rms 1.2-3.1 times nearer at
// falloffs 0.2-0.8 in five of its six rows, and within 0.01 in the sixth (docs/quality.md, the
// falloff range). A handles file poses the whole figure this way; a drag
// (fit/local_drag.h) is a local edit from the pose it starts on and moves nothing beyond its
// radius. kDataFalloff (fit/handle_defaults.h): the radius is the largest reach in the data
// (fit/data_reach.h) of the handles that move from `start`'s pose (the rest's without one),
// kDragFalloff where no component moves them. `start` (optional) is also mesh IK's one start.
HandleFit fitHandlesLocally(const PoseModel& model, const VertexTargets& targets, double falloff, const MeshIkOptions& ik,
                            const Eigen::VectorXd* start = nullptr);

}  // namespace sdg
