// The drag-locality measure (evaluation/drag_locality.h) on hand-built poses with known answers,
// and on real drags: with the stillness term a drag deforms less far from its handle.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "../support.h"
#include "sparsedg/evaluation/drag_locality.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/fit/data_reach.h"
#include "sparsedg/pipeline/held_out_evaluation.h"

using namespace sdg;

namespace {

// A strip of n unit squares along x (vertices (i, 0, 0) and (i, 1, 0), i = 0..n), two triangles
// per square split along (i, 0)-(i+1, 1).
void strip(int n, Positions& x, Triangles& faces) {
    x.resize(2 * (n + 1), 3);
    for (int i = 0; i <= n; ++i) {
        x.row(2 * i) << i, 0, 0;
        x.row(2 * i + 1) << i, 1, 0;
    }
    faces.resize(2 * n, 3);
    for (int i = 0; i < n; ++i) {
        faces.row(2 * i) << 2 * i, 2 * i + 2, 2 * i + 3;
        faces.row(2 * i + 1) << 2 * i, 2 * i + 3, 2 * i + 1;
    }
}

}  // namespace

TEST_CASE("drag locality of hand-built poses: a rigid move deforms nothing, a fold one edge", "[drag]") {
    Positions rest;
    Triangles faces;
    strip(100, rest, faces);
    const double diag = std::sqrt(100.0 * 100.0 + 1.0);
    DragLocalitySettings s;
    // Far: beyond 0.302 x 100.005 = 30.20 from vertex 0: horizontal edges from x = 30 on (both
    // rows, 70 each), vertical edges from x = 31 (70), diagonals from x = 30 (70): 280 edges;
    // vertices from x = 31 on, both rows: 140.
    s.farShare = 0.302;
    const Eigen::RowVector3d target(0, 0, 5);

    SECTION("a rigid translation") {
        Positions moved = rest;
        moved.col(2).array() += 2.0;  // 2 > 1% of the diagonal
        const DragOutcome o = measureDragOutcome(rest, moved, faces, 0, target, diag, s);
        CHECK(o.farDeformedShare == 0.0);
        CHECK(o.farMovedShare == 1.0);
        CHECK(o.handleError == Approx(3.0 / diag));
    }
    SECTION("a fold of the part beyond x = 80 by 10 degrees") {
        Positions folded = rest;
        const double angle = 10.0 * M_PI / 180.0;
        for (Eigen::Index v = 0; v < rest.rows(); ++v) {
            const double r = rest(v, 0) - 80.0;
            if (r <= 0) continue;
            folded(v, 0) = 80.0 + r * std::cos(angle);
            folded(v, 2) = r * std::sin(angle);
        }
        const DragOutcome o = measureDragOutcome(rest, folded, faces, 0, target, diag, s);
        // Only the hinge edge (80, 0)-(80, 1) changes its dihedral angle; no length changes.
        CHECK(o.farDeformedShare == Approx(1.0 / 280.0));
        // A vertex r beyond the hinge moves 2 r sin(5 deg) = 0.1743 r: past 1.00005 from r = 6 on
        // (x = 86..100, both rows).
        CHECK(o.farMovedShare == Approx(30.0 / 140.0));
        CHECK(o.handleError == Approx(5.0 / diag));
    }
    SECTION("a stretch beyond x = 50 along x by 2%") {
        Positions stretched = rest;
        for (Eigen::Index v = 0; v < rest.rows(); ++v)
            if (rest(v, 0) > 50.0) stretched(v, 0) = 50.0 + 1.02 * (rest(v, 0) - 50.0);
        const DragOutcome o = measureDragOutcome(rest, stretched, faces, 0, target, diag, s);
        // Horizontal edges from x = 50 on (50 per row) stretch by 2%; diagonals by less than 1%
        // (sqrt(1.02^2 + 1) / sqrt(2) - 1 = 1.0%: just above), verticals not at all.
        const double diagonalChange = std::sqrt(1.02 * 1.02 + 1.0) / std::sqrt(2.0) - 1.0;
        const double expected = (100.0 + (diagonalChange > 0.01 ? 50.0 : 0.0)) / 280.0;
        CHECK(o.farDeformedShare == Approx(expected));
    }
    SECTION("bad input is refused") {
        CHECK_THROWS(measureDragOutcome(rest, rest, faces, -1, target, diag, s));
        CHECK_THROWS(measureDragOutcome(rest, rest.topRows(3), faces, 0, target, diag, s));
        CHECK_THROWS(measureDragOutcome(rest, rest, faces, 0, target, 0.0, s));
    }
}

TEST_CASE("drags of dembones-bone deform less far away with the stillness term", "[drag][slow]") {
    // As `evaluate --align -K 10` trains: every 10th frame.
    DecompositionSettings settings;
    settings.align = true;
    settings.solver.components = 10;
    const PreparedSequence all = prepareSequence(test::dataSequence("dembones-bone"), settings);
    std::vector<int> train;
    for (int f = 0; f < static_cast<int>(all.frames.size()); f += 10) train.push_back(f);
    const Decomposition d = decomposePrepared(selectFrames(all, train), settings);
    const PoseModel model(d);
    DragLocalitySettings drags;
    drags.drags = 6;
    WeightFitOptions plain = handleFitOptions();
    plain.stillness = 0;
    const DragLocality without = measureDragLocality(model, drags, plain);
    const DragLocality with = measureDragLocality(model, drags);
    std::printf("dembones-bone K = 10, 6 drags: far deformed %.3f -> %.3f, far moved %.3f -> %.3f, handle error %.5f -> %.5f, "
                "weights changed %.1f -> %.1f\n",
                without.medianFarDeformedShare, with.medianFarDeformedShare, without.medianFarMovedShare, with.medianFarMovedShare,
                without.medianHandleError, with.medianHandleError, without.medianWeightsChanged, with.medianWeightsChanged);
    REQUIRE(with.drags.size() == 6);
    CHECK(with.medianFarDeformedShare < 0.8 * without.medianFarDeformedShare);
    CHECK(with.medianFarMovedShare < without.medianFarMovedShare);
    CHECK(with.medianHandleError <= 0.005);  // the reach: the handle is where it was asked to be
    CHECK(with.medianWeightsChanged <= without.medianWeightsChanged);
    // The same seed, the same drags.
    const DragLocality again = measureDragLocality(model, drags);
    for (size_t i = 0; i < with.drags.size(); ++i) CHECK(again.drags[i].vertex == with.drags[i].vertex);
}

TEST_CASE("drags with the data's reach take each dragged vertex's DataReach radius", "[drag]") {
    DecompositionSettings settings;
    settings.solver.components = 4;
    settings.solver.iterations = 8;
    const Decomposition d = decompose(test::articulatedTube(12, 16, 40), settings);
    const PoseModel model(d);
    DragLocalitySettings drags;
    drags.drags = 3;
    const DragLocality fromData = measureDragLocality(model, drags, handleFitOptions(), kDataFalloff);
    const DataReach reach(model);
    REQUIRE(fromData.drags.size() == 3);
    for (const DragOutcome& o : fromData.drags) {
        const double expected = std::isfinite(reach.radius(o.vertex)) ? reach.radius(o.vertex) : kDragFalloff;
        std::printf("drag at vertex %d: reach %.3f of the diagonal, far deformed %.3f, handle error %.2e\n", o.vertex, o.falloff,
                    o.farDeformedShare, o.handleError);
        CHECK(o.falloff == expected);
        CHECK(o.handleError < 1e-6);
    }
    // A fixed falloff is that falloff (the held-out evaluation's default: kDragFalloff), 0 the weights alone.
    const DragLocality fixed = measureDragLocality(model, drags, handleFitOptions(), 0.2);
    for (const DragOutcome& o : fixed.drags) CHECK(o.falloff == 0.2);
    CHECK(std::isnan(measureDragLocality(model, drags, handleFitOptions(), 0.0).medianComponentShare));
    CHECK(EvaluationSettings{}.dragFalloff == kDragFalloff);
    CHECK_THROWS_AS(measureDragLocality(model, drags, handleFitOptions(), -0.5), ParameterError);
}
