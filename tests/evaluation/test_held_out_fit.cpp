// How unseen frames are fitted (evaluation/held_out_fit.h): the split, the fit's name, and the
// fitter's reproductions (the vertex refinement never worse than the feature-space fit it starts
// from; a frame the components span is reproduced).
#include <catch2/catch.hpp>

#include <algorithm>

#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/held_out_fit.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

TEST_CASE("held-out split: every n-th frame of each sequence trains, counted from its first frame", "[evaluation]") {
    const std::vector<SequenceRange> ranges = {{"a", "a", 0, 25}, {"b", "b", 25, 17}};
    const HeldOutSplit split = heldOutSplit(ranges, 42, 10);
    // Counted over the concatenation, frames 30 and 40 would train instead of 25 and 35.
    CHECK(split.train == std::vector<int>{0, 10, 20, 25, 35});
    CHECK(split.test.size() == 37);
    CHECK(std::find(split.test.begin(), split.test.end(), 30) != split.test.end());
    // One sequence: frames 0, n, 2n, ... as before.
    CHECK(heldOutSplit({}, 42, 10).train == std::vector<int>{0, 10, 20, 30, 40});
    CHECK(heldOutSplit(ranges, 42, 1).test.size() == 42);
}

TEST_CASE("held-out split and fit names: bad values are refused with the option's name", "[evaluation]") {
    CHECK_THROWS_WITH(heldOutSplit({}, 10, 0), Catch::Contains("--train-every must be at least 1"));
    CHECK(parseHeldOutFit("vertex") == HeldOutFit::Vertex);
    CHECK(parseHeldOutFit(heldOutFitName(HeldOutFit::Features)) == HeldOutFit::Features);
    CHECK_THROWS_WITH(parseHeldOutFit("both"), Catch::Contains("--fit expects vertex or features, got 'both'"));
}

TEST_CASE("the held-out fitter: the vertex fit is never worse than the feature fit, and reproduces spanned frames", "[evaluation]") {
    const MeshSequence tube = test::articulatedTube(12, 16, 20);
    const HeldOutSplit split = heldOutSplit({}, tube.frameCount(), 3);
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO(methodName(method));
        DecompositionSettings settings;
        settings.method = method;
        settings.solver.components = 4;
        settings.solver.iterations = 10;
        const PreparedSequence prepared = prepareSequence(tube, settings);
        const Decomposition d = decomposePrepared(selectFrames(prepared, split.train), settings);
        const PoseModel model(d);
        HeldOutFitter vertexFit(model, HeldOutFit::Vertex), featureFit(model, HeldOutFit::Features);
        for (int f : split.test) {
            const Positions& frame = prepared.frames[static_cast<size_t>(f)];
            const double vertexError = (vertexFit.reproduce(frame) - frame).squaredNorm();
            const double featureError = (featureFit.reproduce(frame) - frame).squaredNorm();
            CHECK(vertexError <= featureError * (1 + 1e-9) + 1e-18);
            // The features' weights are the ridge least squares of PoseModel::fitWeights.
            CHECK(featureFit.weights(frame) == model.fitWeights(frame));
        }
        // A training frame is near the components' span: reproduced far closer than the rest pose.
        const Positions& trained = prepared.frames[static_cast<size_t>(split.train[2])];
        const double restError = (d.reference - trained).squaredNorm();
        CHECK((vertexFit.reproduce(trained) - trained).squaredNorm() < 0.1 * restError);
    }
}

TEST_CASE("the held-out fit's pull: 0 is the vertex fit, larger pulls go towards the feature-space weights", "[evaluation]") {
    const MeshSequence tube = test::articulatedTube(12, 16, 20);
    const HeldOutSplit split = heldOutSplit({}, tube.frameCount(), 3);
    CHECK_THROWS_WITH(checkFitPull(-1), Catch::Contains("--fit-pull must be finite and >= 0"));
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO(methodName(method));
        DecompositionSettings settings;
        settings.method = method;
        settings.solver.components = 4;
        settings.solver.iterations = 10;
        const PreparedSequence prepared = prepareSequence(tube, settings);
        const Decomposition d = decomposePrepared(selectFrames(prepared, split.train), settings);
        const PoseModel model(d);
        HeldOutFitter plain(model, HeldOutFit::Vertex), none(model, HeldOutFit::Vertex, 0);
        HeldOutFitter weak(model, HeldOutFit::Vertex, 0.1), strong(model, HeldOutFit::Vertex, 10),
            rigid(model, HeldOutFit::Vertex, 1e8);
        bool somePullMatters = false;
        for (int f : split.test) {
            const Positions& frame = prepared.frames[static_cast<size_t>(f)];
            const Eigen::VectorXd wf = model.fitWeights(frame);
            CHECK(none.weights(frame) == plain.weights(frame));
            const Eigen::VectorXd w0 = plain.weights(frame), w1 = weak.weights(frame), w2 = strong.weights(frame);
            // The pull trades the vertex error for closeness to w_f, the more the stronger it is.
            const double e0 = (plain.reproduce(frame) - frame).squaredNorm();
            const double e1 = (weak.reproduce(frame) - frame).squaredNorm();
            const double e2 = (strong.reproduce(frame) - frame).squaredNorm();
            CHECK(e0 <= e1 * (1 + 1e-9) + 1e-18);
            CHECK(e1 <= e2 * (1 + 1e-9) + 1e-18);
            CHECK((w2 - wf).norm() <= (w1 - wf).norm() * (1 + 1e-9) + 1e-15);
            CHECK((w1 - wf).norm() <= (w0 - wf).norm() * (1 + 1e-9) + 1e-15);
            // A pull far above the data term's curvature keeps the feature-space weights.
            CHECK((rigid.weights(frame) - wf).norm() <= 1e-5 * (w0 - wf).norm() + 1e-12);
            if ((w0 - wf).norm() > 1e-3 && (w1 - wf).norm() < 0.99 * (w0 - wf).norm()) somePullMatters = true;
        }
        CHECK(somePullMatters);
    }
}

TEST_CASE("the held-out fit's pull is scale-free: components twice as large give half the weights, the same poses", "[evaluation]") {
    // With mu in weight units (not a share of tr(J^T J) / K) the doubled components' pull would
    // be four times as strong and the poses would differ.
    const MeshSequence tube = test::articulatedTube(12, 16, 20);
    const HeldOutSplit split = heldOutSplit({}, tube.frameCount(), 3);
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO(methodName(method));
        DecompositionSettings settings;
        settings.method = method;
        settings.solver.components = 4;
        settings.solver.iterations = 10;
        const PreparedSequence prepared = prepareSequence(tube, settings);
        const Decomposition d = decomposePrepared(selectFrames(prepared, split.train), settings);
        Decomposition doubled = d;
        doubled.solution.components *= 2;
        doubled.solution.weights /= 2;
        const PoseModel model(d), model2(doubled);
        HeldOutFitter fitter(model, HeldOutFit::Vertex, 1), fitter2(model2, HeldOutFit::Vertex, 1);
        HeldOutFitter plain(model, HeldOutFit::Vertex);
        for (int f : split.test) {
            const Positions& frame = prepared.frames[static_cast<size_t>(f)];
            const Eigen::VectorXd w = fitter.weights(frame), w2 = fitter2.weights(frame);
            // How far the pull moved the weights: the scale the tolerance is measured against.
            const double moved = (w - plain.weights(frame)).norm();
            CHECK((2 * w2 - w).norm() <= 1e-3 * moved + 1e-9);
        }
    }
}
