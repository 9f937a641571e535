// The held-out protocol on several sequences (docs/method.md section 8): every n-th frame counted
// within each sequence, errors per sequence, pooled frame-weighted.
#include <catch2/catch.hpp>

#include "sparsedg/core/errors.h"
#include "sparsedg/pipeline/held_out_evaluation.h"
#include "sparsedg/io/training_set.h"
#include "../support.h"

using namespace sdg;
using Catch::Matchers::WithinRel;

TEST_CASE("held-out evaluation of two sequences: per-sequence errors and frame-weighted pooled STED", "[evaluation]") {
    const MeshSequence a = test::articulatedTube(13, 16, 20), b = test::articulatedTube(9, 16, 20);
    const MeshSequence set = concatenateSequences({a, b}, {"a", "b"});
    EvaluationSettings settings;
    settings.trainEvery = 3;
    settings.componentCounts = {3};
    settings.methods = {Method::DeformationGradient};
    settings.base.solver.iterations = 5;
    settings.base.solver.tolerance = 0;
    const std::vector<EvaluationRow> rows = evaluateHeldOut(set, settings);
    REQUIRE(rows.size() == 1);
    const EvaluationRow& row = rows[0];
    REQUIRE(row.sequences.size() == 2);
    CHECK(row.sequences[0].name == "a");
    CHECK(row.sequences[1].name == "b");
    // a: frames 0, 3, 6, 9, 12 train (8 test); b: 0, 3, 6 (6 test).
    CHECK(row.sequences[0].frames == 8);
    CHECK(row.sequences[1].frames == 6);
    CHECK_THAT(row.stedTemporal,
               WithinRel((8 * row.sequences[0].stedTemporal + 6 * row.sequences[1].stedTemporal) / 14, 1e-12));
    CHECK_THAT(row.stedSpatial,
               WithinRel((8 * row.sequences[0].stedSpatial + 6 * row.sequences[1].stedSpatial) / 14, 1e-12));
    CHECK(row.sequences[0].stedTemporal > 0);
    // E_rms over all test frames is the root of the frame-weighted mean of the squares.
    const double squares = (8 * std::pow(row.sequences[0].erms, 2) + 6 * std::pow(row.sequences[1].erms, 2)) / 14;
    CHECK_THAT(row.erms, WithinRel(std::sqrt(squares), 1e-12));

    // One sequence: no per-sequence rows.
    CHECK(evaluateHeldOut(a, settings).at(0).sequences.empty());
}

TEST_CASE("held-out evaluation with a fit pull: E_rms between the vertex fit's and the feature fit's", "[evaluation]") {
    const MeshSequence tube = test::articulatedTube(13, 16, 20);
    EvaluationSettings settings;
    settings.trainEvery = 3;
    settings.componentCounts = {3};
    settings.base.solver.iterations = 5;
    for (Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO(methodName(method));
        settings.methods = {method};
        settings.fit = HeldOutFit::Vertex;
        settings.fitPull = 0;
        const double plain = evaluateHeldOut(tube, settings).at(0).erms;
        settings.fitPull = 1;
        const double pulled = evaluateHeldOut(tube, settings).at(0).erms;
        settings.fit = HeldOutFit::Features;
        const double features = evaluateHeldOut(tube, settings).at(0).erms;
        CHECK(plain <= pulled * (1 + 1e-9));
        CHECK(pulled <= features * (1 + 1e-9));
        if (method == Method::DeformationGradient) CHECK(pulled > plain * (1 + 1e-6));  // the pull acts
    }
    settings.fitPull = -0.5;
    CHECK_THROWS_WITH(evaluateHeldOut(tube, settings), Catch::Contains("--fit-pull must be finite and >= 0"));
}
