// Handle fits (fit/handle_fit.h): handles taken from a pose of known weights give those weights
// back (--falloff 0), land on their targets, with a local edit on top of the weights alone too
// (--falloff R: the weights alone's pose beyond its radius), and with the rigid motion of targets that are not in the reference placement; bad handles are refused.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

// One decomposition per method for the whole file.
const Decomposition& tubeDecomposition(Method method) {
    auto make = [](Method m) {
        DecompositionSettings s;
        s.method = m;
        s.solver.components = 3;
        s.solver.iterations = 15;
        s.threads = 1;
        return decompose(test::articulatedTube(10, 16, 20), s);
    };
    if (method == Method::Vertex) {
        static const Decomposition vertex = make(Method::Vertex);
        return vertex;
    }
    static const Decomposition dg = make(Method::DeformationGradient);
    return dg;
}

// Every 16th vertex (one per ring of the tube, turning around it) at its place in `pose`.
VertexTargets handlesOf(const Positions& pose) {
    VertexTargets t;
    for (int ring = 0; ring < 20; ++ring) t.vertices.push_back(16 * ring + (5 * ring) % 16);
    t.positions.resize(static_cast<Eigen::Index>(t.vertices.size()), 3);
    for (size_t i = 0; i < t.vertices.size(); ++i) t.positions.row(static_cast<Eigen::Index>(i)) = pose.row(t.vertices[i]);
    return t;
}

double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

bool isHandle(const VertexTargets& t, int v) { return std::find(t.vertices.begin(), t.vertices.end(), v) != t.vertices.end(); }

}  // namespace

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

TEST_CASE("weights first, then a local edit: beyond its radius the weights alone's pose, the handles on their targets", "[handle_fit]") {
    for (Method method : {Method::Vertex, Method::DeformationGradient}) {
        INFO(methodName(method));
        const Decomposition& d = tubeDecomposition(method);
        const PoseModel model(d);
        const Eigen::VectorXd start = d.solution.weights.row(2).transpose();
        // Two handles near the tube's free end moved to where frame 8 has them.
        const Positions target = model.pose(d.solution.weights.row(8).transpose());
        VertexTargets handles;
        handles.vertices = {16 * 19 + 3, 16 * 18 + 11};
        handles.positions.resize(2, 3);
        for (int i = 0; i < 2; ++i) handles.positions.row(i) = target.row(handles.vertices[static_cast<size_t>(i)]);
        WeightFit fit(model);
        const HandleFit alone = fitHandles(model, fit, handles, start, handleFitOptions());
        const Positions startPose = model.pose(start);
        const double diag = diagonal(startPose);
        const LocalEditor editor(model);
        for (const double falloff : {0.1, 0.3, 0.5}) {
            INFO("falloff " << falloff);
            const HandleFit h = fitHandlesLocally(model, handles, start, falloff, handleFitOptions());
            // The weights are the weights alone's and stay so: the carried offsets take the
            // handles the rest of the way (exactly: the carry holds each handle's offset).
            CHECK(h.fit.weights == alone.fit.weights);
            CHECK(h.weightsWorstShare == alone.worstShare);
            CHECK(h.fit.iterations == alone.fit.iterations);
            CHECK(h.falloff == falloff);
            CHECK(h.worstShare < 1e-9);
            CHECK(h.worstShare <= alone.worstShare);
            // Beyond the radius of both handles: the weights alone's pose, not the start's.
            const Eigen::MatrixXd f = editor.vertexFalloffs(handles.vertices, falloff);
            int beyond = 0;
            double fromAlone = 0, aloneFromStart = 0;
            for (Eigen::Index v = 0; v < f.rows(); ++v) {
                if (f.row(v).maxCoeff() > 0) continue;
                ++beyond;
                fromAlone = std::max(fromAlone, (h.pose.row(v) - alone.pose.row(v)).norm());
                aloneFromStart = std::max(aloneFromStart, (alone.pose.row(v) - startPose.row(v)).norm());
            }
            CHECK(beyond > 0);
            CHECK(fromAlone < 1e-9 * diag);
            CHECK(aloneFromStart > 1e-3 * diag);  // so staying at the start would fail the check above
        }
        // The radius from the data goes the same way: the weights alone first.
        const HandleFit data = fitHandlesLocally(model, handles, start, kDataFalloff, handleFitOptions());
        CHECK(data.fit.weights == alone.fit.weights);
        CHECK(data.falloff > 0);
        CHECK(data.worstShare < 1e-3);
    }
}

TEST_CASE("weights first: at every falloff the worst vertex stays within the weights alone's plus 1% of the diagonal", "[handle_fit]") {
    // Issue 30's falloff criterion on a pose the weights can hold: handles on every ring from a
    // training frame, fitted from the rest weights.
    for (Method method : {Method::Vertex, Method::DeformationGradient}) {
        INFO(methodName(method));
        const Decomposition& d = tubeDecomposition(method);
        const PoseModel model(d);
        const Positions frame = model.pose(d.solution.weights.row(6).transpose());
        const VertexTargets handles = handlesOf(frame);
        const Eigen::VectorXd rest = Eigen::VectorXd::Zero(3);
        const double diag = diagonal(frame);
        WeightFit fit(model);
        const HandleFit alone = fitHandles(model, fit, handles, rest, handleFitOptions());
        const double aloneWorst = (alone.pose - frame).rowwise().norm().maxCoeff();
        const double restWorst = (model.pose(rest) - frame).rowwise().norm().maxCoeff();
        REQUIRE(restWorst > aloneWorst + 0.01 * diag);  // the rest pose misses it: the check can fail
        for (const double falloff : {0.1, 0.2, 0.3, 0.5, 0.8}) {
            INFO("falloff " << falloff);
            const HandleFit h = fitHandlesLocally(model, handles, rest, falloff, handleFitOptions());
            const double worst = (h.pose - frame).rowwise().norm().maxCoeff();
            CHECK(worst <= aloneWorst + 0.01 * diag);
            CHECK(h.worstShare <= alone.worstShare);
        }
    }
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

TEST_CASE("handles in normalised units, no handles, or no round are refused", "[handle_fit]") {
    const Decomposition& d = tubeDecomposition(Method::Vertex);
    const PoseModel model(d);
    WeightFit fit(model);
    const Eigen::VectorXd start = Eigen::VectorXd::Zero(3);
    VertexTargets normalised = handlesOf(model.pose(start));
    normalised.normalised = true;
    CHECK_THROWS_AS(fitHandles(model, fit, normalised, start, {}), ParameterError);
    CHECK_THROWS_AS(fitHandlesLocally(model, normalised, start, 0.2, {}), ParameterError);
    CHECK_THROWS_AS(fitHandlesRigidly(model, fit, normalised, start, {}), ParameterError);
    VertexTargets none;
    none.positions.resize(0, 3);
    CHECK_THAT(test::inputErrorOf([&] { fitHandles(model, fit, none, start, {}); }), Catch::Contains("no handles"));
    CHECK_THROWS_AS(fitHandlesRigidly(model, fit, handlesOf(model.pose(start)), start, {}, 0), ParameterError);
}
