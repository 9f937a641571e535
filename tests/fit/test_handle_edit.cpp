// fitHandlesLocally (fit/handle_edit.h, `fit --handles --falloff R`): mesh IK's weights, then a
// local edit that takes the handles the rest of the way; beyond its radius the blend's pose, at
// every falloff no vertex beyond the weights alone's worst plus 1% of the diagonal.
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/handle_edit.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"
#include "tube_handles.h"

using namespace sdg;
using namespace sdg::test_tube;

TEST_CASE("mesh IK's weights, then a local edit: beyond its radius their blend's pose, the handles on their targets", "[handle_fit]") {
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
        const HandleFit ik = fitHandlesMeshIk(model, handles, MeshIkOptions{}, &start);
        const HandleFit blend = blendOfFit(model, handles, ik);
        CHECK(blend.fit.weights == ik.fit.weights);
        CHECK(blend.pose == model.pose(ik.fit.weights));
        const Positions startPose = model.pose(start);
        const double diag = diagonal(startPose);
        const LocalEditor editor(model);
        for (const double falloff : {0.1, 0.3, 0.5}) {
            INFO("falloff " << falloff);
            const HandleFit h = fitHandlesLocally(model, handles, falloff, MeshIkOptions{}, &start);
            // The weights are mesh IK's and stay so: the carried offsets take the handles the
            // rest of the way (exactly: the carry holds each handle's offset).
            CHECK(h.fit.weights == ik.fit.weights);
            CHECK(h.weightsWorstShare == blend.worstShare);
            CHECK(h.falloff == falloff);
            CHECK(h.worstShare < 1e-9);
            CHECK(h.worstShare <= blend.worstShare);
            // Beyond the radius of both handles: the blend's pose, not the start's.
            const Eigen::MatrixXd f = editor.vertexFalloffs(handles.vertices, falloff);
            int beyond = 0;
            double fromBlend = 0, blendFromStart = 0;
            for (Eigen::Index v = 0; v < f.rows(); ++v) {
                if (f.row(v).maxCoeff() > 0) continue;
                ++beyond;
                fromBlend = std::max(fromBlend, (h.pose.row(v) - blend.pose.row(v)).norm());
                blendFromStart = std::max(blendFromStart, (blend.pose.row(v) - startPose.row(v)).norm());
            }
            CHECK(beyond > 0);
            CHECK(fromBlend < 1e-9 * diag);
            CHECK(blendFromStart > 1e-3 * diag);  // so staying at the start would fail the check above
        }
        // The radius from the data goes the same way: mesh IK's weights first.
        const HandleFit data = fitHandlesLocally(model, handles, kDataFalloff, MeshIkOptions{}, &start);
        CHECK(data.fit.weights == ik.fit.weights);
        CHECK(data.falloff > 0);
        CHECK(data.worstShare < 1e-3);
        // Without a start mesh IK chooses its own (the prior's mean, the best training frames).
        const HandleFit own = fitHandlesLocally(model, handles, 0.3, MeshIkOptions{});
        CHECK(own.fit.weights == fitHandlesMeshIk(model, handles).fit.weights);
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
            const HandleFit h = fitHandlesLocally(model, handles, falloff, MeshIkOptions{});
            const double worst = (h.pose - frame).rowwise().norm().maxCoeff();
            CHECK(worst <= aloneWorst + 0.01 * diag);
            CHECK(h.worstShare <= alone.worstShare);
        }
    }
}

TEST_CASE("a local handle fit refuses handles in normalised units", "[handle_fit]") {
    const Decomposition& d = tubeDecomposition(Method::Vertex);
    const PoseModel model(d);
    VertexTargets normalised = handlesOf(model.pose(Eigen::VectorXd::Zero(3)));
    normalised.normalised = true;
    CHECK_THROWS_AS(fitHandlesLocally(model, normalised, 0.2, MeshIkOptions{}), ParameterError);
    const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(2);
    normalised.normalised = false;
    CHECK_THROWS_AS(fitHandlesLocally(model, normalised, 0.2, MeshIkOptions{}, &wrong), ParameterError);
}
