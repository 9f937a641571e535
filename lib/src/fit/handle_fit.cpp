// Handle fits, in the reference placement or with a rigid motion (see the header).
#include "sparsedg/fit/handle_fit.h"

#include "sparsedg/core/errors.h"
#include "sparsedg/fit/data_reach.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"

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

void checkTargets(const VertexTargets& targets) {
    if (targets.normalised) throw ParameterError("handle targets are in input units");
    if (targets.vertices.empty()) throw InputError("no handles");
}

// The worst handle of out.pose, in input units and as a share of the reference's diagonal.
void measureHandles(const PoseModel& model, const VertexTargets& targets, HandleFit& out) {
    const Eigen::VectorXd distance = (rowsOf(out.pose, targets.vertices) - targets.positions).rowwise().norm();
    Eigen::Index worst = 0;
    out.worstDistance = distance.maxCoeff(&worst);
    out.worstVertex = targets.vertices[static_cast<size_t>(worst)];
    const Decomposition& d = model.decomposition();
    const Positions reference = d.normalization.toInput(d.reference);
    out.worstShare = out.worstDistance / (reference.colwise().maxCoeff() - reference.colwise().minCoeff()).norm();
}

}  // namespace

HandleFit fitHandles(const PoseModel& model, WeightFit& fit, const VertexTargets& targets, const Eigen::VectorXd& start,
                     const WeightFitOptions& options) {
    checkTargets(targets);
    HandleFit out;
    fit.setTargets(targets);
    out.fit = fit.solve(start, options);
    out.pose = fit.pose(out.fit.weights);
    measureHandles(model, targets, out);
    return out;
}

HandleFit fitHandlesLocally(const PoseModel& model, const VertexTargets& targets, const Eigen::VectorXd& start,
                            double falloff, const WeightFitOptions& options) {
    checkTargets(targets);
    WeightFit fit(model);
    const HandleFit weightsAlone = fitHandles(model, fit, targets, start, options);
    return editHandlesLocally(model, LocalEditor(model), targets, start, weightsAlone, falloff, options);
}

HandleFit editHandlesLocally(const PoseModel& model, const LocalEditor& editor, const VertexTargets& targets,
                             const Eigen::VectorXd& start, const HandleFit& weightsAlone, double falloff,
                             const WeightFitOptions& options) {
    checkTargets(targets);
    if (!(falloff > 0 || falloff == kDataFalloff) || !std::isfinite(falloff))
        throw ParameterError("the falloff must be > 0 or kDataFalloff, got " + std::to_string(falloff));
    if (weightsAlone.fit.weights.size() != start.size() || weightsAlone.pose.rows() != model.decomposition().reference.rows())
        throw ParameterError("the weights-alone fit is not of this model");
    HandleFit out;
    if (falloff == kDataFalloff) {
        // The reach of the handles the user moves from the start (all of them when none does),
        // the largest: the weights' fit moves every handle a little, pins too.
        const Positions now = editor.pose(EditedPose{start, {}});
        const double diagonal = (now.colwise().maxCoeff() - now.colwise().minCoeff()).norm();
        std::vector<int> moving;
        for (size_t i = 0; i < targets.vertices.size(); ++i)
            if ((targets.positions.row(static_cast<Eigen::Index>(i)) - now.row(targets.vertices[i])).norm() > 1e-9 * diagonal)
                moving.push_back(targets.vertices[i]);
        if (moving.empty()) moving = targets.vertices;
        const DataReach reach(model);
        falloff = 0;
        for (const int v : moving) {
            const double r = reach.radius(v);
            if (std::isfinite(r)) falloff = std::max(falloff, r);
        }
        if (!(falloff > 0)) falloff = kDragFalloff;  // no component moves them
    }
    out.falloff = falloff;
    const LocalEditFit edit = editor.fit(targets, EditedPose{weightsAlone.fit.weights, {}}, falloff, options);
    out.fit = weightsAlone.fit;  // the weights and the weights' fit; its counts with the edit's
    out.fit.iterations += edit.fit.iterations;
    out.fit.rejectedSteps += edit.fit.rejectedSteps;
    out.weightsWorstShare = weightsAlone.worstShare;
    out.localChange = edit.edit.change;
    out.componentShare = edit.componentShare;
    out.pose = edit.pose;
    measureHandles(model, targets, out);
    return out;
}

HandleFit fitHandlesRigidly(const PoseModel& model, WeightFit& fit, const VertexTargets& targets,
                            const Eigen::VectorXd& start, const WeightFitOptions& options, int maxRounds) {
    checkTargets(targets);
    if (maxRounds < 1) throw ParameterError("at least one round");
    HandleFit out;
    out.fit.weights = start;
    Positions pose = model.pose(start);
    out.motion = motionOnto(rowsOf(pose, targets.vertices), targets.positions);
    const double diagonal = (pose.colwise().maxCoeff() - pose.colwise().minCoeff()).norm();
    for (out.rounds = 1; out.rounds <= maxRounds; ++out.rounds) {
        VertexTargets local = targets;
        local.positions = out.motion.applyInverse(targets.positions);
        fit.setTargets(local);
        WeightFitOptions o = options;
        o.anchor = start;  // every round measures the change from where the user started
        const WeightFitResult round = fit.solve(out.fit.weights, o);
        out.fit.weights = round.weights;
        out.fit.objective = round.objective;
        out.fit.iterations += round.iterations;
        out.fit.rejectedSteps += round.rejectedSteps;
        pose = model.pose(out.fit.weights);
        const RigidMotion next = motionOnto(rowsOf(pose, targets.vertices), targets.positions);
        const double change = (next.apply(pose) - out.motion.apply(pose)).rowwise().norm().maxCoeff();
        out.motion = next;
        if (change < 1e-9 * diagonal) break;
    }
    out.rounds = std::min(out.rounds, maxRounds);
    out.pose = out.motion.apply(pose);
    measureHandles(model, targets, out);
    return out;
}

}  // namespace sdg
