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
