// Posing held-out frames from markers (pipeline/held_out_markers.h): the test frames spread as
// their definition says, and evaluate's rows carry one marker fit per count on those frames.
#include <catch2/catch.hpp>

#include "../support.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/pipeline/held_out_evaluation.h"
#include "sparsedg/pipeline/held_out_markers.h"

using namespace sdg;

namespace {

const MeshSequence& tube() {
    static const MeshSequence sequence = test::articulatedTube(24, 16, 40);
    return sequence;
}

}  // namespace

TEST_CASE("test frames spread evenly", "[markers]") {
    const std::vector<int> test = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    CHECK(spreadTestFrames(test, 3) == std::vector<int>{2, 5, 8});
    CHECK(spreadTestFrames(test, 1) == std::vector<int>{5});
    CHECK(spreadTestFrames(test, 0) == test);
    CHECK(spreadTestFrames(test, 20) == test);
}

TEST_CASE("evaluate with markers: one marker fit per count under each row, on the spread test frames", "[markers]") {
    EvaluationSettings settings;
    settings.trainEvery = 4;
    settings.componentCounts = {3};
    settings.methods = {Method::Vertex};
    settings.base.solver.iterations = 5;
    settings.markers.counts = {4, 12};
    settings.markers.frames = 3;
    const auto rows = evaluateHeldOut(tube(), settings);
    REQUIRE(rows.size() == 1u);
    REQUIRE(rows[0].markers.size() == 2u);
    const MarkerFit& twelve = rows[0].markers[1];
    CHECK(twelve.markers.size() == 12u);
    const HeldOutSplit split = heldOutSplit({}, tube().frameCount(), 4);
    const std::vector<int> spread = spreadTestFrames(split.test, 3);
    REQUIRE(twelve.frames.size() == 3u);
    for (size_t i = 0; i < 3; ++i) CHECK(twelve.frames[i].frame == spread[i]);
    // Twelve markers hold the shape better than four without data; the components beat the rest.
    CHECK(twelve.arap.median.rms < rows[0].markers[0].arap.median.rms);
    CHECK(twelve.weights.median.rms < twelve.rest.median.rms);
    CHECK(twelve.floor.median.rms < twelve.rest.median.rms);
}

TEST_CASE("held-out markers: counts or vertices, not both and not neither", "[markers]") {
    HeldOutMarkers both;
    both.counts = {4};
    both.vertices = {1, 2};
    CHECK_THROWS_AS(validate(both), ParameterError);
    CHECK_THROWS_AS(validate(HeldOutMarkers{}), ParameterError);
    HeldOutMarkers zero;
    zero.counts = {0};
    CHECK_THROWS_AS(validate(zero), ParameterError);
}
