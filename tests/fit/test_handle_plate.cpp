// fitHandlesThinPlate (fit/handle_plate.h, `fit --handles`' default): mesh IK's weights, their
// blend laid on the handles, what it leaves carried like a thin plate over the surface.
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/handle_plate.h"
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"
#include "tube_handles.h"

using namespace sdg;
using namespace sdg::test_tube;

TEST_CASE("the thin plate: mesh IK's weights, the handles exactly on their targets, no vertex beyond the farthest offset",
          "[handle_fit]") {
    for (Method method : {Method::Vertex, Method::DeformationGradient}) {
        const Decomposition& d = tubeDecomposition(method);
        const PoseModel model(d);
        const Eigen::VectorXd start = d.solution.weights.row(2).transpose();
        const Positions target = model.pose(d.solution.weights.row(8).transpose());
        // Two handles (no rigid lay: a rotation needs three off one line) and four.
        for (const std::vector<int>& vertices : {std::vector<int>{16 * 19 + 3, 16 * 18 + 11},
                                                 std::vector<int>{16 * 19 + 3, 16 * 18 + 11, 16 * 12 + 6, 16 * 15 + 1}}) {
            INFO(methodName(method) << ", " << vertices.size() << " handles");
            VertexTargets handles = targetsOf(target, vertices);
            handles.positions.col(0).array() += 0.03;  // beyond what the components hold
            const HandleFit ik = fitHandlesMeshIk(model, handles, MeshIkOptions{}, &start);
            const HandleFit h = fitHandlesThinPlate(model, handles, MeshIkOptions{}, &start);
            // The bound below is the plate's before its one-rings are turned (0 rounds).
            const HandleFit plain = carryHandlesThinPlate(model, handles, ik, 0);
            CHECK(plain.worstShare < 1e-9);
            CHECK((h.pose - plain.pose).rowwise().norm().maxCoeff() > 0);
            CHECK(h.fit.weights == ik.fit.weights);
            const LaidBlend laid = layBlendOnHandles(model, handles, ik);
            CHECK(h.weightsWorstShare == laid.blend.worstShare);
            REQUIRE(laid.blend.worstShare > 1e-3);  // the carry has something to do
            CHECK(h.worstShare < 1e-9);
            if (vertices.size() == 2) CHECK(laid.motion.rotation == Eigen::Matrix3d::Identity());
            const Positions blend = laid.motion.apply(laid.blend.pose);
            const double diag = diagonal(blend);
            double offset = 0;
            for (size_t i = 0; i < vertices.size(); ++i)
                offset = std::max(offset, (handles.positions.row(static_cast<Eigen::Index>(i)) - blend.row(vertices[i])).norm());
            const Eigen::VectorXd moved = (plain.pose - blend).rowwise().norm();
            CHECK(moved.maxCoeff() <= offset + 1e-12 * diag);
            // Not mesh IK's pose: its harmonic carry is pointed at each handle, the plate is not.
            CHECK((h.pose - ik.pose).rowwise().norm().maxCoeff() > 1e-4 * diag);
            // The field over the surface is smoother than mesh IK's correction of the same blend.
            const Positions rest = d.normalization.toInput(d.reference);
            const double ikCrease = test::creaseMeasure(ik.pose - blend, rest, d.faces, 0.5 * diag);
            CHECK(test::creaseMeasure(plain.pose - blend, rest, d.faces, 0.5 * diag) < ikCrease);
            CHECK(test::creaseMeasure(h.pose - blend, rest, d.faces, 0.5 * diag) < ikCrease);
        }
    }
}

TEST_CASE("the thin plate: one handle translates the blend, a blend off by a rigid motion is laid and not bent", "[handle_fit]") {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const Eigen::VectorXd w = d.solution.weights.row(5).transpose();
    HandleFit fit;
    fit.fit.weights = w;
    fit.pose = model.pose(w);
    const double diag = diagonal(fit.pose);
    // One handle: the field is the handle's offset everywhere (the coordinates sum to 1).
    VertexTargets one = targetsOf(fit.pose, {16 * 19 + 3});
    const Eigen::RowVector3d shift(0.02, -0.01, 0.05);
    one.positions.row(0) += shift;
    const HandleFit h1 = carryHandlesThinPlate(model, one, fit);
    CHECK((h1.pose - (fit.pose.rowwise() + shift)).rowwise().norm().maxCoeff() < 1e-9 * diag);
    // Handles on the blend turned and moved: the lay takes them there, nothing is left to carry.
    RigidMotion motion;
    motion.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1.0, 0.4).normalized()).toRotationMatrix();
    motion.translation = Eigen::RowVector3d(0.05, -0.02, 0.1);
    const Positions turned = motion.apply(fit.pose);
    const HandleFit h = carryHandlesThinPlate(model, handlesOf(turned), fit);
    CHECK((h.pose - turned).rowwise().norm().maxCoeff() < 1e-9 * diag);
}

TEST_CASE("the thin plate: a mesh piece without a handle keeps the fit's pose, bad handles are refused", "[handle_fit]") {
    // The tube and, beside it, a small still sheet of its own.
    MeshSequence s = test::articulatedTube(10, 16, 20);
    const TriangleMesh sheet = test::grid(0.2, 0.2, 2, 2);
    const Eigen::Index V0 = s.frames[0].rows(), S = sheet.vertices.rows();
    for (Positions& f : s.frames) {
        f.conservativeResize(V0 + S, 3);
        f.bottomRows(S) = sheet.vertices.rowwise() + Eigen::RowVector3d(1.0, 0, 0);
    }
    const Eigen::Index F0 = s.faces.rows();
    s.faces.conservativeResize(F0 + sheet.faces.rows(), 3);
    s.faces.bottomRows(sheet.faces.rows()) = sheet.faces.array() + static_cast<int>(V0);
    DecompositionSettings settings;
    settings.solver.components = 3;
    settings.solver.iterations = 10;
    settings.threads = 1;
    const Decomposition d = decompose(s, settings);
    const PoseModel model(d);
    HandleFit fit;
    fit.fit.weights = d.solution.weights.row(7).transpose();
    fit.pose = model.pose(fit.fit.weights);
    fit.pose.bottomRows(S).col(2).array() += 0.1;  // the fit's own pose of the sheet, wherever it is
    VertexTargets handles = targetsOf(model.pose(d.solution.weights.row(3).transpose()), {16 * 19 + 3, 16 * 10 + 7, 16 * 2 + 12});
    const HandleFit h = carryHandlesThinPlate(model, handles, fit);
    CHECK(h.worstShare < 1e-9);
    CHECK(h.pose.bottomRows(S) == fit.pose.bottomRows(S));
    CHECK((h.pose.topRows(V0) - fit.pose.topRows(V0)).rowwise().norm().maxCoeff() > 1e-3);
    // A vertex out of range and a count mismatch are input errors naming what is wrong.
    VertexTargets bad = handles;
    bad.vertices[1] = static_cast<int>(V0 + S);
    CHECK_THROWS_AS(carryHandlesThinPlate(model, bad, fit), InputError);
    bad = handles;
    bad.positions.conservativeResize(2, 3);
    CHECK_THROWS_AS(carryHandlesThinPlate(model, bad, fit), InputError);
}

TEST_CASE("a kept plate gives the bits of a new one, as its handles move and change", "[handle_fit]") {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    const HandlePlate kept(model);
    const Positions target = model.pose(d.solution.weights.row(8).transpose());
    const std::vector<int> four = {16 * 19 + 3, 16 * 18 + 11, 16 * 12 + 6, 16 * 15 + 1};
    // Three fits on the same vertices with the targets moving (a drag), then other vertices, then
    // the first ones again: each the same bits as a plate made for it alone.
    int step = 0;
    for (const std::vector<int>& vertices : {four, four, four, std::vector<int>{16 * 19 + 3, 16 * 5 + 9}, four}) {
        VertexTargets handles = targetsOf(target, vertices);
        handles.positions.col(1).array() += 0.01 * ++step;
        const HandleFit ik = fitHandlesMeshIk(model, handles);
        const HandleFit reused = kept.carry(handles, ik);
        const HandleFit fresh = carryHandlesThinPlate(model, handles, ik);
        CHECK(reused.pose == fresh.pose);
        CHECK(reused.worstShare < 1e-9);
        CHECK(fitHandlesThinPlate(model, handles, MeshIkOptions{}, nullptr, {}, &kept).pose == fresh.pose);
    }
}

TEST_CASE("the turned plate: a limb the handles swing keeps the blend's shape, where the plate alone shears it", "[handle_fit]") {
    const Decomposition& d = tubeDecomposition(Method::DeformationGradient);
    const PoseModel model(d);
    HandleFit fit;  // the weights 0: the blend is the straight rest tube
    fit.fit.weights = Eigen::VectorXd::Zero(d.componentCount());
    fit.pose = model.pose(fit.fit.weights);
    const Positions& rest = fit.pose;
    const double diag = diagonal(rest);
    // The truth: the rings past the middle swung rigidly by 40 degrees about the middle ring's
    // centre, across the tube.
    auto centre = [&](int ring) { return Eigen::RowVector3d(rest.middleRows(16 * ring, 16).colwise().mean()); };
    const Eigen::Vector3d along = (centre(19) - centre(0)).normalized().transpose();
    const Eigen::Vector3d across = along.unitOrthogonal();
    const Eigen::Matrix3d swing = Eigen::AngleAxisd(40.0 * EIGEN_PI / 180.0, across).toRotationMatrix();
    Positions truth = rest;
    const Eigen::RowVector3d joint = centre(10);
    for (int v = 16 * 11; v < 16 * 20; ++v) truth.row(v) = joint + (rest.row(v) - joint) * swing.transpose();
    // Handles: three on the first ring, two on ring 15, three on the last.
    const VertexTargets handles = targetsOf(truth, {0, 5, 10, 16 * 15 + 2, 16 * 15 + 10, 16 * 19, 16 * 19 + 5, 16 * 19 + 10});
    auto rms = [&](const Positions& x) { return std::sqrt((x - truth).rowwise().squaredNorm().mean()) / diag; };
    const HandleFit plain = carryHandlesThinPlate(model, handles, fit, 0);
    const HandleFit turned = carryHandlesThinPlate(model, handles, fit);
    const HandleFit longer = carryHandlesThinPlate(model, handles, fit, 10);
    INFO("rms to the swung tube: plate " << rms(plain.pose) << ", turned " << rms(turned.pose) << ", 10 rounds " << rms(longer.pose));
    CHECK(turned.worstShare < 1e-9);
    CHECK(longer.worstShare < 1e-9);
    // The swung half's one-rings turn with it: the pose comes closer to the truth with each
    // round of rotations, which a plate that only translates cannot do.
    CHECK(rms(turned.pose) < 0.75 * rms(plain.pose));  // measured 0.61 times, and 0.39 times with 10 rounds
    CHECK(rms(longer.pose) < rms(turned.pose));
    // Rigid handles give a rigid pose: the lay takes them there, the rounds leave it.
    RigidMotion motion;
    motion.rotation = Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.3, 1.0, -0.2).normalized()).toRotationMatrix();
    motion.translation = Eigen::RowVector3d(0.1, 0.0, -0.05);
    const HandleFit rigid = carryHandlesThinPlate(model, targetsOf(motion.apply(rest), handles.vertices), fit);
    CHECK((rigid.pose - motion.apply(rest)).rowwise().norm().maxCoeff() < 1e-9 * diag);
    CHECK_THROWS_AS(carryHandlesThinPlate(model, handles, fit, -1), ParameterError);
}
