// fitHandlesLocally (fit/handle_edit.h, `fit --handles --falloff R`): mesh IK's weights, then a
// local edit that takes the handles the rest of the way from their blend; beyond its radius the
// default fit's plate before its rotation rounds (fit/handle_plate.h), at every falloff no vertex
// beyond the weights alone's worst plus 1% of the diagonal.
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/handle_edit.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"
#include "tube_handles.h"

using namespace sdg;
using namespace sdg::test_tube;

TEST_CASE("mesh IK's weights, then a local edit: the handles on their targets, beyond its radius the default fit's pose", "[handle_fit]") {
    for (Method method : {Method::Vertex, Method::DeformationGradient}) {
        INFO(methodName(method));
        const Decomposition& d = tubeDecomposition(method);
        const PoseModel model(d);
        const Eigen::VectorXd start = d.solution.weights.row(2).transpose();
        // Two handles near the tube's free end moved to where frame 8 has them (two: the blend is
        // not laid on them by a rigid motion, which needs three).
        const Positions target = model.pose(d.solution.weights.row(8).transpose());
        VertexTargets handles;
        handles.vertices = {16 * 19 + 3, 16 * 18 + 11};
        handles.positions.resize(2, 3);
        for (int i = 0; i < 2; ++i) handles.positions.row(i) = target.row(handles.vertices[static_cast<size_t>(i)]);
        const HandleFit ik = fitHandlesMeshIk(model, handles, MeshIkOptions{}, &start);
        // The default fit's plate before its rotation rounds: what the edit keeps beyond its radius.
        const HandleFit plate = carryHandlesThinPlate(model, handles, ik, 0);
        const HandleFit blend = blendOfFit(model, handles, ik);
        CHECK(blend.fit.weights == ik.fit.weights);
        CHECK(blend.pose == model.pose(ik.fit.weights));
        const double diag = diagonal(model.pose(start));
        double handleOffset = 0;  // the farthest handle from the blend
        for (size_t i = 0; i < handles.vertices.size(); ++i)
            handleOffset = std::max(handleOffset, (handles.positions.row(static_cast<Eigen::Index>(i)) -
                                                   blend.pose.row(handles.vertices[i])).norm());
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
            // Beyond the radius of both handles the default fit's plate (before its rounds), not the
            // blend's or mesh IK's; and every vertex's correction of the blend a blend of the
            // handles' offsets and the default fit's own correction there, so no larger than the
            // larger of the two.
            const Eigen::MatrixXd f = editor.vertexFalloffs(handles.vertices, falloff);
            int beyond = 0;
            double fromPlate = 0, plateFromBlend = 0, plateFromIk = 0, overshoot = 0;
            for (Eigen::Index v = 0; v < f.rows(); ++v) {
                const double plateCorrection = (plate.pose.row(v) - blend.pose.row(v)).norm();
                overshoot = std::max(overshoot, (h.pose.row(v) - blend.pose.row(v)).norm() - std::max(handleOffset, plateCorrection));
                if (f.row(v).maxCoeff() > 0) continue;
                ++beyond;
                fromPlate = std::max(fromPlate, (h.pose.row(v) - plate.pose.row(v)).norm());
                plateFromBlend = std::max(plateFromBlend, plateCorrection);
                plateFromIk = std::max(plateFromIk, (plate.pose.row(v) - ik.pose.row(v)).norm());
            }
            CHECK(beyond > 0);
            CHECK(fromPlate < 1e-9 * diag);
            // So staying at the blend or at mesh IK's pose would fail the check above.
            CHECK(plateFromBlend > 1e-3 * diag);
            CHECK(plateFromIk > 1e-5 * diag);  // 6.2e-5 for vertex SPLOCS at 0.5
            CHECK(overshoot < 1e-9 * diag);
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

TEST_CASE("a local edit lays the blend on three or more handles first: a blend off by a rigid motion is not bent", "[handle_fit]") {
    // A fit whose pose is its blend turned and moved, and handles on that pose: a rigid motion of
    // the blend takes every handle onto its target, so there is nothing to carry and the edit is
    // that pose at every falloff. Carried from the blend where it lies, the offsets (the motion at
    // each handle) would bend the pose between the handles.
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const Eigen::VectorXd w = d.solution.weights.row(5).transpose();
    RigidMotion motion;
    motion.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1.0, 0.4).normalized()).toRotationMatrix();
    motion.translation = Eigen::RowVector3d(0.05, -0.02, 0.1);
    HandleFit moved;
    moved.fit.weights = w;
    moved.pose = motion.apply(model.pose(w));
    const double diag = diagonal(moved.pose);
    const LocalEditor editor(model);
    for (const int count : {3, 20}) {
        VertexTargets handles = handlesOf(moved.pose);
        handles.vertices.resize(static_cast<size_t>(count));
        handles.positions.conservativeResize(count, 3);
        for (const double falloff : {0.1, 0.5}) {
            INFO(count << " handles, falloff " << falloff);
            const HandleFit h = editHandlesLocally(model, editor, handles, w, moved, falloff, handleFitOptions());
            // Within 1e-3 of the diagonal: inside the region the edit's pose is the reconstruction
            // with the vertices beyond held (local_editor.h), which differs from the blend's
            // global solve by up to 2e-4 here; carried from where the blend lies, 0.015-0.032.
            CHECK((h.pose - moved.pose).rowwise().norm().maxCoeff() < 1e-3 * diag);
        }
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
