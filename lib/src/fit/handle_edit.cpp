// Mesh IK's weights, then a local edit (see the header).
#include "sparsedg/fit/handle_edit.h"

#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

HandleFit fitHandlesLocally(const PoseModel& model, const VertexTargets& targets, double falloff, const MeshIkOptions& ik,
                            const Eigen::VectorXd* start) {
    // (The targets are checked by fitHandlesMeshIk and editHandlesLocally.)
    const int K = model.decomposition().componentCount();
    const Eigen::VectorXd from = start ? *start : Eigen::VectorXd::Zero(K);
    if (from.size() != K) throw ParameterError("expected " + std::to_string(K) + " start weights, got " + std::to_string(from.size()));
    // Beyond the radius the default fit's plate, before its rotation rounds (see the header).
    return editHandlesLocally(model, LocalEditor(model), targets, from,
                              carryHandlesThinPlate(model, targets, fitHandlesMeshIk(model, targets, ik, start), 0), falloff,
                              handleFitOptions());
}

}  // namespace sdg
