// Handles in another placement: weights and a rigid motion by alternation (see the header).
#include "sparsedg/model/rigid_handle_fit.h"

#include "sparsedg/core/errors.h"
#include "sparsedg/model/pose_model.h"

namespace sdg {

namespace {

Positions rowsOf(const Positions& x, const std::vector<int>& vertices) {
    Positions out(static_cast<Eigen::Index>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = x.row(vertices[i]);
    return out;
}

// Kabsch for three or more points; the mean offset alone for fewer.
RigidMotion motionOnto(const Positions& from, const Positions& to) {
    if (from.rows() >= 3) return kabsch(from, to);
    RigidMotion m;
    m.translation = to.colwise().mean() - from.colwise().mean();
    return m;
}

}  // namespace

RigidHandleFit fitHandlesRigidly(const PoseModel& model, WeightFit& fit, const VertexTargets& targets,
                                 const Eigen::VectorXd& start, const WeightFitOptions& options, int maxRounds) {
    if (targets.normalised) throw ParameterError("rigid handle targets are in input units");
    if (targets.vertices.empty()) throw InputError("no handles");
    if (maxRounds < 1) throw ParameterError("at least one round");
    RigidHandleFit out;
    out.weights = start;
    Positions pose = model.pose(start);
    out.motion = motionOnto(rowsOf(pose, targets.vertices), targets.positions);
    const double diagonal = (pose.colwise().maxCoeff() - pose.colwise().minCoeff()).norm();
    for (out.rounds = 1; out.rounds <= maxRounds; ++out.rounds) {
        VertexTargets local = targets;
        local.positions = out.motion.applyInverse(targets.positions);
        fit.setTargets(local);
        WeightFitOptions o = options;
        o.anchor = start;  // every round measures the change from where the user started
        out.weights = fit.solve(out.weights, o).weights;
        pose = model.pose(out.weights);
        const RigidMotion next = motionOnto(rowsOf(pose, targets.vertices), targets.positions);
        const double change = (next.apply(pose) - out.motion.apply(pose)).rowwise().norm().maxCoeff();
        out.motion = next;
        if (change < 1e-9 * diagonal) break;
    }
    out.rounds = std::min(out.rounds, maxRounds);
    out.pose = out.motion.apply(pose);
    out.worstDistance = (rowsOf(out.pose, targets.vertices) - targets.positions).rowwise().norm().maxCoeff();
    return out;
}

}  // namespace sdg
