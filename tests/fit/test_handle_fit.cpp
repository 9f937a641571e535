// Handle fits (fit/handle_fit.h): handles taken from a pose of known weights give those weights
// back (--falloff 0) and land on their targets, also with the rigid motion of targets that are
// not in the reference placement; bad handles are refused. (--falloff R: test_handle_edit.)
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"
#include "tube_handles.h"

using namespace sdg;

using namespace sdg::test_tube;

TEST_CASE("handles from a training frame's pose give back that frame's weights", "[handle_fit]") {
    for (Method method : {Method::Vertex, Method::DeformationGradient}) {
        INFO(methodName(method));
        const Decomposition& d = tubeDecomposition(method);
        const PoseModel model(d);
        const Eigen::VectorXd truth = d.solution.weights.row(6).transpose();
        // The fit moves the preview pose (the plain solve, weight_fit.h): handles taken from it
        // are reachable exactly. (Vertex SPLOCS: the preview is the pose.)
        const Positions preview = model.previewPose(truth);
        const VertexTargets handles = handlesOf(preview);
        WeightFit fit(model);
        const HandleFit h = fitHandles(model, fit, handles, Eigen::VectorXd::Zero(3), WeightFitOptions{});
        CHECK((h.fit.weights - truth).norm() < 1e-4 * truth.norm());
        // The result's pose is the model's (stiffened) pose, and the worst handle is measured on it.
        const Positions pose = model.pose(h.fit.weights);
        CHECK((h.pose - pose).cwiseAbs().maxCoeff() < 1e-12 * diagonal(pose));
        double worst = 0;
        for (size_t i = 0; i < handles.vertices.size(); ++i)
            worst = std::max(worst, (pose.row(handles.vertices[i]) - handles.positions.row(static_cast<Eigen::Index>(i))).norm());
        CHECK(h.worstDistance == Approx(worst).epsilon(1e-9));
        CHECK(isHandle(handles, h.worstVertex));
        CHECK(h.worstShare == Approx(h.worstDistance / diagonal(model.pose(Eigen::VectorXd::Zero(3)))).epsilon(1e-9));
        if (method == Method::Vertex) CHECK(h.worstShare < 1e-6);
        CHECK(h.motion.rotation == Eigen::Matrix3d::Identity());
    }
}

TEST_CASE("with the handle-fit options the handles land within the reach", "[handle_fit]") {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const VertexTargets handles = handlesOf(model.pose(d.solution.weights.row(8).transpose()));
    WeightFit fit(model);
    const HandleFit h = fitHandles(model, fit, handles, d.solution.weights.row(2).transpose(), handleFitOptions());
    // kHandleReach is in normalised units (longest side 1); the diagonal is longer than that side.
    CHECK(h.worstShare < kHandleReach);
}

TEST_CASE("targets moved rigidly: the weights and the motion are both recovered", "[handle_fit]") {
    const Decomposition& d = tubeDecomposition(Method::Vertex);
    const PoseModel model(d);
    const Eigen::VectorXd truth = d.solution.weights.row(6).transpose();
    const Positions pose = model.pose(truth);
    RigidMotion motion;
    motion.rotation = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 0, 1).normalized()).toRotationMatrix();
    motion.translation = Eigen::RowVector3d(0.4, -0.3, 1.0);
    const Positions moved = motion.apply(pose);
    const VertexTargets handles = handlesOf(moved);
    WeightFit fit(model);
    // From the rest weights, a turn of 34 degrees. Alternating the weights and the motion converged
    // linearly here: about 130 rounds, and after the default 30 the handles were still 1.5% of the
    // diagonal off. The joint step (the motion projected out) settles within the default rounds.
    const HandleFit h = fitHandlesRigidly(model, fit, handles, Eigen::VectorXd::Zero(3), WeightFitOptions{});
    INFO("rounds " << h.rounds);
    CHECK(h.rounds < 30);  // stopped because the pose no longer moved, not at the limit
    CHECK((h.fit.weights - truth).norm() < 1e-4 * truth.norm());
    CHECK((h.motion.rotation - motion.rotation).norm() < 1e-5);
    CHECK(h.worstShare < 1e-5);
    CHECK((h.pose - moved).rowwise().norm().maxCoeff() < 1e-4 * diagonal(pose));
    // Started at the answer: the first round, and at most one joint step (round-off), change nothing.
    const HandleFit there = fitHandlesRigidly(model, fit, handles, truth, WeightFitOptions{});
    CHECK(there.rounds <= 2);
    CHECK((there.fit.weights - truth).norm() < 1e-12);
    CHECK(there.worstShare < 1e-12);
}

TEST_CASE("two targets moved rigidly: the turn of their line goes to the motion, not the weights", "[handle_fit]") {
    const Decomposition& d = tubeDecomposition(Method::Vertex);
    const PoseModel model(d);
    const Eigen::VectorXd truth = d.solution.weights.row(6).transpose();
    const Positions pose = model.pose(truth);
    VertexTargets handles;
    handles.vertices = {16 * 2, 16 * 17 + 8};
    const Eigen::Vector3d line = (pose.row(handles.vertices[1]) - pose.row(handles.vertices[0])).transpose();
    // A turn about an axis across the line: the shortest turn of the line, which two points fix.
    RigidMotion motion;
    motion.rotation = Eigen::AngleAxisd(0.5, line.cross(Eigen::Vector3d(0.3, 1, -0.2)).normalized()).toRotationMatrix();
    motion.translation = Eigen::RowVector3d(0.4, -0.3, 1.0);
    const Positions moved = motion.apply(pose);
    handles.positions.resize(2, 3);
    for (Eigen::Index i = 0; i < 2; ++i) handles.positions.row(i) = moved.row(handles.vertices[static_cast<size_t>(i)]);
    WeightFit fit(model);
    // Started at the weights: the motion alone meets the targets. (A translation alone, the rule
    // for fewer than three handles before, left the weights to bend the tube through the turn.)
    const HandleFit there = fitHandlesRigidly(model, fit, handles, truth, WeightFitOptions{});
    INFO("rounds " << there.rounds << ", weights off by " << (there.fit.weights - truth).norm());
    CHECK((there.motion.rotation - motion.rotation).norm() < 1e-6);
    CHECK((there.fit.weights - truth).norm() < 1e-6 * truth.norm());
    CHECK((there.pose - moved).rowwise().norm().maxCoeff() < 1e-6 * diagonal(pose));
    // From the rest weights the handles still land, and the motion carries the turn.
    const HandleFit rest = fitHandlesRigidly(model, fit, handles, Eigen::VectorXd::Zero(3), WeightFitOptions{});
    CHECK(rest.worstShare < 1e-5);
    CHECK(Eigen::AngleAxisd(rest.motion.rotation).angle() > 0.25);
}

TEST_CASE("handles in normalised units, no handles, or no round are refused", "[handle_fit]") {
    const Decomposition& d = tubeDecomposition(Method::Vertex);
    const PoseModel model(d);
    WeightFit fit(model);
    const Eigen::VectorXd start = Eigen::VectorXd::Zero(3);
    VertexTargets normalised = handlesOf(model.pose(start));
    normalised.normalised = true;
    CHECK_THROWS_AS(fitHandles(model, fit, normalised, start, {}), ParameterError);
    CHECK_THROWS_AS(fitHandlesRigidly(model, fit, normalised, start, {}), ParameterError);
    VertexTargets none;
    none.positions.resize(0, 3);
    CHECK_THAT(test::inputErrorOf([&] { fitHandles(model, fit, none, start, {}); }), Catch::Contains("no handles"));
    CHECK_THROWS_AS(fitHandlesRigidly(model, fit, handlesOf(model.pose(start)), start, {}, 0), ParameterError);
}
