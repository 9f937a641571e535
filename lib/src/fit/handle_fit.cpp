// Handle fits, in the reference placement or with a rigid motion (see the header).
#include "sparsedg/fit/handle_fit.h"

#include <Eigen/SVD>

#include "sparsedg/core/errors.h"
#include "sparsedg/fit/data_reach.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

namespace {

Positions rowsOf(const Positions& x, const std::vector<int>& vertices) {
    Positions out(static_cast<Eigen::Index>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = x.row(vertices[i]);
    return out;
}

// Three or more points off one line (kOneLineRatio, as kabsch decides it): a spin about the line
// they lie on would be arbitrary.
bool fixesRotation(const Positions& points) {
    if (points.rows() < 3) return false;
    const Eigen::MatrixXd centred = points.rowwise() - points.colwise().mean();
    const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
    return s(1) > kOneLineRatio * s(0);
}

void checkTargets(const VertexTargets& targets) {
    if (targets.normalised) throw ParameterError("handle targets are in input units");
    if (targets.vertices.empty()) throw InputError("no handles");
}

}  // namespace

void checkHandleTargets(const VertexTargets& targets) {
    checkTargets(targets);
    if (targets.positions.rows() != static_cast<Eigen::Index>(targets.vertices.size()))
        throw InputError(std::to_string(targets.vertices.size()) + " handles but " + std::to_string(targets.positions.rows()) +
                         " target positions");
}

void measureHandles(const PoseModel& model, const VertexTargets& targets, HandleFit& out) {
    const Eigen::VectorXd distance = (rowsOf(out.pose, targets.vertices) - targets.positions).rowwise().norm();
    Eigen::Index worst = 0;
    out.worstDistance = distance.maxCoeff(&worst);
    out.worstVertex = targets.vertices[static_cast<size_t>(worst)];
    const Decomposition& d = model.decomposition();
    const Positions reference = d.normalization.toInput(d.reference);
    out.worstShare = out.worstDistance / (reference.colwise().maxCoeff() - reference.colwise().minCoeff()).norm();
}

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

HandleFit blendOfFit(const PoseModel& model, const VertexTargets& targets, const HandleFit& fit) {
    checkTargets(targets);
    HandleFit out;
    out.fit = fit.fit;
    out.pose = model.pose(fit.fit.weights);
    measureHandles(model, targets, out);
    return out;
}

HandleFit editHandlesLocally(const PoseModel& model, const LocalEditor& editor, const VertexTargets& targets,
                             const Eigen::VectorXd& start, const HandleFit& fit, double falloff,
                             const WeightFitOptions& options) {
    checkTargets(targets);
    if (!(falloff > 0 || falloff == kDataFalloff) || !std::isfinite(falloff))
        throw ParameterError("the falloff must be > 0 or kDataFalloff, got " + std::to_string(falloff));
    if (fit.fit.weights.size() != start.size() || fit.pose.rows() != model.decomposition().reference.rows())
        throw ParameterError("the weights' fit is not of this model");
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
    const LaidBlend laid = layBlendOnHandles(model, targets, fit);
    const HandleFit& blend = laid.blend;
    const RigidMotion& motion = laid.motion;
    VertexTargets onBlend = targets;
    onBlend.positions = motion.applyInverse(targets.positions);
    // The weights held: the edit's offsets alone take the handles the rest of the way. Refitting
    // the masked components from the weights' pose traded the far mesh for the markers
    // (docs/quality.md, the falloff range: worse at large radii on cloth-figure and the creature).
    WeightFitOptions held = options;
    held.maxIterations = 0;
    const LocalEditFit edit = editor.fit(onBlend, EditedPose{fit.fit.weights, {}}, falloff, held);
    // Where the carry reaches only in part (share s < 1), the rest of `fit`'s own correction of
    // the blend: s = 1 at the handles (the carry's pose), 0 beyond the radius (`fit`'s pose), and
    // each vertex a blend of the two corrections, so no vertex moves farther than they do.
    const Eigen::ArrayXd share = editor.carriedShare(edit.edit).array();
    out.fit = fit.fit;
    out.weightsWorstShare = blend.worstShare;
    out.pose = motion.apply(edit.pose) + (1.0 - share).matrix().asDiagonal() * (fit.pose - motion.apply(blend.pose));
    measureHandles(model, targets, out);
    return out;
}

LaidBlend layBlendOnHandles(const PoseModel& model, const VertexTargets& targets, const HandleFit& fit) {
    LaidBlend out;
    out.blend = blendOfFit(model, targets, fit);
    // The blend's own placement keeps its undeformed region where the reference has it, where the
    // targets (a frame laid onto the reference as a whole) need not: laid on them, a carry takes
    // only what no motion of the blend does. Only for handles that fix a rotation.
    const Positions onPose = rowsOf(out.blend.pose, targets.vertices);
    if (fixesRotation(onPose)) out.motion = kabsch(onPose, targets.positions);
    return out;
}

HandleFit fitHandlesRigidly(const PoseModel& model, WeightFit& fit, const VertexTargets& targets,
                            const Eigen::VectorXd& start, const WeightFitOptions& options, int maxRounds) {
    checkTargets(targets);
    if (maxRounds < 1) throw ParameterError("at least one round");
    const Normalization& units = model.decomposition().normalization;
    const Eigen::Index n = static_cast<Eigen::Index>(targets.vertices.size());
    const Eigen::Index K = start.size();
    const Eigen::VectorXd handleWeights = targets.weights.size() ? targets.weights : Eigen::VectorXd::Ones(n);
    HandleFit out;

    // Round 1: the motion of the start pose's handles onto the targets, then the weights fitted to
    // the targets taken back by it (WeightFit, with its stillness relaxed as the handles need).
    Positions pose = model.pose(start);
    out.motion = kabsch(rowsOf(pose, targets.vertices), targets.positions);
    const double diagonal = (pose.colwise().maxCoeff() - pose.colwise().minCoeff()).norm();
    VertexTargets local = targets;
    local.positions = out.motion.applyInverse(targets.positions);
    fit.setTargets(local);
    WeightFitOptions o = options;
    o.anchor = start;  // the change is measured from where the user started
    out.fit = fit.solve(start, o);
    out.rounds = 1;

    // Then the weights and the motion together, at the stillness round 1 ended with: Gauss-Newton
    // on the weights with the motion projected out (for any weights the best motion is Kabsch's,
    // so the step ignores what a motion can do and the motion follows each step). Alternating
    // instead converges linearly and slowly where the weights can mimic part of a rotation.
    // Normalised units (WeightFit's): x_h(w) + motion ~ targets / scale.
    const Positions goal = targets.positions / units.scale;
    const double S = out.fit.stillness;
    const Eigen::MatrixXd penalty =
        (S > 0 ? Eigen::MatrixXd(S * fit.stillnessMetric()) : Eigen::MatrixXd::Zero(K, K)) + options.mu * Eigen::MatrixXd::Identity(K, K);
    const auto clamp = [&](Eigen::VectorXd w) {
        if (options.lower.size()) w = w.cwiseMax(options.lower);
        if (options.upper.size()) w = w.cwiseMin(options.upper);
        return w;
    };
    const auto motionOf = [&](const Positions& x) { return weightedKabsch(x, goal, handleWeights); };
    const auto objective = [&](const Eigen::VectorXd& w, const Positions& x, const RigidMotion& m) {
        const Eigen::VectorXd change = w - start;
        return (handleWeights.array() * (m.apply(x) - goal).rowwise().squaredNorm().array()).sum() + change.dot(penalty * change);
    };
    Eigen::VectorXd w = out.fit.weights;
    Eigen::MatrixXd J;
    Positions x = fit.targetPositions(w, &J);
    RigidMotion m = motionOf(x);
    double F = objective(w, x, m);
    double damping = 1e-6;
    // The motion's directions at the handles: translations, and rotations about the origin.
    const Eigen::Index rigid = n >= 2 ? 6 : 3;
    bool settled = false;
    while (!settled && out.rounds < maxRounds) {
        Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3 * n, rigid);
        Eigen::VectorXd W(3 * n), e(3 * n);
        const Positions back = m.applyInverse(goal);  // the targets in the pose's frame
        for (Eigen::Index h = 0; h < n; ++h) {
            B.block<3, 3>(3 * h, 0).setIdentity();
            if (rigid == 6) {
                const Eigen::Vector3d p = x.row(h).transpose();
                B.block<3, 3>(3 * h, 3) << 0, p.z(), -p.y(), -p.z(), 0, p.x(), p.y(), -p.x(), 0;  // -[p]x
            }
            W.segment<3>(3 * h).setConstant(handleWeights[h]);
            e.segment<3>(3 * h) = (x.row(h) - back.row(h)).transpose();
        }
        const Eigen::MatrixXd WJ = W.asDiagonal() * J, WB = W.asDiagonal() * B;
        const Eigen::MatrixXd BWJ = WB.transpose() * J;
        // (A ridge keeps B^T W B invertible where the handles are collinear: a turn about their line.)
        Eigen::MatrixXd BWB = B.transpose() * WB;
        BWB.diagonal().array() += 1e-12 * BWB.trace();
        const Eigen::MatrixXd H = J.transpose() * WJ - BWJ.transpose() * BWB.ldlt().solve(BWJ) + penalty;
        const Eigen::VectorXd g = WJ.transpose() * e + penalty * (w - start);
        bool accepted = false;
        for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
            Eigen::MatrixXd A = H;
            A.diagonal() += damping * (H.diagonal().array() + 1e-12).matrix();
            const Eigen::VectorXd trial = clamp(w - A.ldlt().solve(g));
            const Positions xt = fit.targetPositions(trial);
            const RigidMotion mt = motionOf(xt);
            const double Ft = objective(trial, xt, mt);
            if (Ft < F) {
                accepted = true;
                damping = std::max(damping / 3, 1e-12);
                const double moved = (units.toInput(mt.apply(xt)) - units.toInput(m.apply(x))).rowwise().norm().maxCoeff();
                const double relative = (F - Ft) / std::max(F, 1e-300);
                w = trial;
                F = Ft;
                x = fit.targetPositions(w, &J);
                m = mt;
                ++out.fit.iterations;
                // Stop below what the fit resolves (see the header) or when the objective no longer falls.
                settled = moved < 1e-2 * kHandleReach * diagonal || relative < options.tolerance;
            } else {
                damping *= 4;
                ++out.fit.rejectedSteps;
            }
        }
        if (accepted) ++out.rounds;
        settled = settled || !accepted;  // no step lowers it: a minimum (within round-off)
    }
    out.fit.weights = w;
    out.fit.objective = F;
    // The motion in input units: targets ~ R (s x + o) + t with s (R x + t^) the normalised fit.
    out.motion.rotation = m.rotation;
    out.motion.translation = units.scale * m.translation - units.offset * m.rotation.transpose();
    out.pose = out.motion.apply(fit.pose(w));
    measureHandles(model, targets, out);
    return out;
}

}  // namespace sdg
