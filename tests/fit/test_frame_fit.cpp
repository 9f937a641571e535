// The weights of a whole unseen frame (fit/frame_fit.h): a pose of the model is fitted back
// exactly, in the frame's own placement (translation free; a rigid motion removed as decompose
// removed it), never worse than its start; bad sizes are refused.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/fit/frame_fit.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

DecompositionSettings small(Method method) {
    DecompositionSettings s;
    s.method = method;
    s.solver.components = 3;
    s.solver.iterations = 15;
    s.threads = 1;
    return s;
}

// Weights no training frame has: a mix of frames 3 and 7's.
Eigen::VectorXd unseenWeights(const Decomposition& d) {
    return (0.6 * d.solution.weights.row(3) + 0.5 * d.solution.weights.row(7)).transpose();
}

double worst(const Positions& a, const Positions& b) { return (a - b).rowwise().norm().maxCoeff(); }

}  // namespace

TEST_CASE("a vertex-SPLOCS pose of unseen weights is fitted back exactly, wherever it is moved to", "[frame_fit]") {
    const MeshSequence tube = test::articulatedTube(10, 16, 20);
    const Decomposition d = decompose(tube, small(Method::Vertex));
    const PoseModel model(d);
    const Eigen::VectorXd truth = unseenWeights(d);
    const Positions frame = model.pose(truth);
    const FrameFit fit = fitFrame(model, frame, nullptr, wholeFrameFitOptions());
    CHECK((fit.fit.weights - truth).norm() < 1e-6 * truth.norm());
    CHECK(fit.erms < 1e-6);
    CHECK(fit.erms <= fit.startErms);
    CHECK(worst(fit.pose, frame) < 1e-8);
    // Translated: the translation is free, the pose follows the frame.
    const Positions shifted = frame.rowwise() + Eigen::RowVector3d(0.5, -0.2, 0.1);
    const FrameFit moved = fitFrame(model, shifted, nullptr, wholeFrameFitOptions());
    CHECK((moved.fit.weights - truth).norm() < 1e-6 * truth.norm());
    CHECK(worst(moved.pose, shifted) < 1e-8);
}

TEST_CASE("with stored frame motions a rigidly moved frame is fitted alike and posed in its own placement", "[frame_fit]") {
    // The tube turned and shifted more and more over the frames: decompose removes the motion.
    MeshSequence tube = test::articulatedTube(10, 16, 20);
    for (int f = 1; f < tube.frameCount(); ++f) {
        const Eigen::Matrix3d r = Eigen::AngleAxisd(0.08 * f, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
        tube.frames[f] = (tube.frames[f] * r.transpose()).rowwise() + Eigen::RowVector3d(0.02 * f, 0, 0);
    }
    DecompositionSettings s = small(Method::DeformationGradient);
    s.globalMotion = Toggle::On;
    const Decomposition d = decompose(tube, s);
    REQUIRE_FALSE(d.frameMotions.empty());
    const PoseModel model(d);
    const Positions frame = model.pose(unseenWeights(d));
    const FrameFit here = fitFrame(model, frame, nullptr, wholeFrameFitOptions());
    // The start (feature-space least squares) is not exact for gradients; the fit improves on it.
    CHECK(here.erms <= here.startErms);
    // The same frame moved rigidly: its motion is removed first, so the fit is the same, and the
    // pose comes back moved as the frame was.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.5, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
    const Eigen::RowVector3d t(-0.3, 0.4, 0.2);
    const Positions movedFrame = (frame * r.transpose()).rowwise() + t;
    const FrameFit there = fitFrame(model, movedFrame, nullptr, wholeFrameFitOptions());
    CHECK((there.fit.weights - here.fit.weights).norm() < 1e-6 * here.fit.weights.norm());
    CHECK(there.erms == Approx(here.erms).epsilon(1e-6));
    const Positions expected = (here.pose * r.transpose()).rowwise() + t;
    CHECK(worst(there.pose, expected) < 1e-6 * (frame.colwise().maxCoeff() - frame.colwise().minCoeff()).norm());
}

TEST_CASE("a given start is used as given, and a frame or start of the wrong size is refused", "[frame_fit]") {
    const Decomposition d = decompose(test::articulatedTube(10, 16, 20), small(Method::Vertex));
    const PoseModel model(d);
    const Positions frame = model.pose(unseenWeights(d));
    const Eigen::VectorXd start = Eigen::VectorXd::Constant(3, 0.25);
    const FrameFit fit = fitFrame(model, frame, &start, wholeFrameFitOptions());
    CHECK(fit.start == start);
    CHECK(fit.erms <= fit.startErms);
    const Positions fewer = frame.topRows(frame.rows() - 1);
    CHECK_THAT(test::inputErrorOf([&] { fitFrame(model, fewer, nullptr); }), Catch::Contains("vertices, the decomposition"));
    const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(2);
    CHECK_THROWS_AS(fitFrame(model, frame, &wrong), ParameterError);
}
