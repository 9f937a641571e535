// Several sequences as one training set (io/training_set.h): concatenation, connectivity checks
// naming the input, the sequences' names and origins through a result file, alignment of every
// sequence onto frame 0 of the first.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/training_set.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "../support.h"

using namespace sdg;

namespace {

// A small tube (16 x 20 vertices) bending over `frames` frames, its frame names tagged.
MeshSequence tube(int frames, const std::string& tag) {
    MeshSequence s = test::articulatedTube(frames, 16, 20);
    for (std::string& name : s.frameNames) name = tag + "/" + name;
    return s;
}

// Every frame moved by one rigid motion: a quarter turn about an oblique axis and a shift.
MeshSequence movedRigidly(MeshSequence s) {
    RigidMotion m;
    m.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    m.translation = Eigen::RowVector3d(3.0, -1.0, 0.5);
    for (Positions& frame : s.frames) frame = m.apply(frame);
    return s;
}

DecompositionSettings smallSettings() {
    DecompositionSettings s;
    s.solver.components = 3;
    s.solver.iterations = 5;
    s.solver.tolerance = 0;
    return s;
}

}  // namespace

TEST_CASE("training set: sequences follow each other, each with its name, origin and frames", "[training_set]") {
    const MeshSequence a = tube(7, "a"), b = tube(5, "b");
    const MeshSequence set = concatenateSequences({a, b}, {"data/walk/", "more/run.h5"});
    REQUIRE(set.frameCount() == 12);
    REQUIRE(set.sequences.size() == 2);
    CHECK(set.sequences[0].name == "walk");  // the trailing separator names the folder
    CHECK(set.sequences[0].origin == "data/walk/");
    CHECK(set.sequences[0].firstFrame == 0);
    CHECK(set.sequences[0].frameCount == 7);
    CHECK(set.sequences[1].name == "run.h5");
    CHECK(set.sequences[1].origin == "more/run.h5");
    CHECK(set.sequences[1].firstFrame == 7);
    CHECK(set.sequences[1].frameCount == 5);
    CHECK(set.frameNames[7] == b.frameNames[0]);
    CHECK(set.frames[7] == b.frames[0]);
    CHECK(set.frames[6] == a.frames[6]);

    // A set joined to one more sequence keeps its ranges (the studio's Add Sequence Folder).
    const MeshSequence three = concatenateSequences({set, a}, {"ignored", "third"});
    REQUIRE(three.sequences.size() == 3);
    CHECK(three.sequences[1].name == "run.h5");
    CHECK(three.sequences[2].name == "third");
    CHECK(three.sequences[2].firstFrame == 12);

    // One input is one sequence, as before: no ranges.
    CHECK(concatenateSequences({a}, {"a"}).sequences.empty());
}

TEST_CASE("training set: another vertex count or other faces is an error naming that input", "[training_set]") {
    const MeshSequence a = tube(4, "a");
    const MeshSequence fewer = test::articulatedTube(4, 16, 18);
    const std::string counts = test::inputErrorOf([&] { concatenateSequences({a, a, fewer}, {"first", "second", "third"}); });
    CHECK_THAT(counts, Catch::StartsWith("third: has 288 vertices but first has 320"));

    MeshSequence flipped = a;
    flipped.faces.row(5) = a.faces.row(5).reverse();
    const std::string faces = test::inputErrorOf([&] { concatenateSequences({a, flipped}, {"first", "second"}); });
    CHECK_THAT(faces, Catch::StartsWith("second: has other faces than first"));
}

TEST_CASE("training set: two folders load as one set, names and origins survive the result file", "[training_set]") {
    const test::TempDir dir;
    const MeshSequence a = tube(6, "a"), b = movedRigidly(tube(4, "b"));
    test::writeObjFrames(a, dir.file("first"));
    test::writeObjFrames(b, dir.file("second"));
    const MeshSequence set = loadTrainingSet({dir.file("first"), dir.file("second")});
    REQUIRE(set.frameCount() == 10);
    REQUIRE(set.sequences.size() == 2);
    CHECK(set.sequences[1].origin == dir.file("second"));

    const Decomposition d = decompose(set, smallSettings());
    REQUIRE(d.sequences.size() == 2);
    saveDecomposition(dir.file("r.h5"), d);
    const Decomposition loaded = loadDecomposition(dir.file("r.h5"));
    REQUIRE(loaded.sequences.size() == 2);
    for (int s = 0; s < 2; ++s) {
        CHECK(loaded.sequences[s].name == set.sequences[s].name);
        CHECK(loaded.sequences[s].origin == set.sequences[s].origin);
        CHECK(loaded.sequences[s].firstFrame == set.sequences[s].firstFrame);
        CHECK(loaded.sequences[s].frameCount == set.sequences[s].frameCount);
    }
    CHECK(loaded.frameNames == set.frameNames);
    CHECK(loaded.solution.weights == d.solution.weights);

    // One sequence: no /sequences group, and it loads as one sequence (as files of version 1 do).
    const Decomposition one = decompose(a, smallSettings());
    saveDecomposition(dir.file("one.h5"), one);
    CHECK(loadDecomposition(dir.file("one.h5")).sequences.empty());

    // Ranges that do not cover the frames are refused on saving.
    Decomposition broken = d;
    broken.sequences[1].frameCount = 3;
    CHECK_THROWS_AS(saveDecomposition(dir.file("broken.h5"), broken), ParameterError);
}

TEST_CASE("training set: frames of the second sequence, moved rigidly, are aligned like the first's", "[training_set]") {
    const MeshSequence a = tube(6, "a");
    const MeshSequence set = concatenateSequences({a, movedRigidly(a)}, {"a", "moved"});
    for (const bool align : {true, false}) {
        DecompositionSettings s = smallSettings();
        s.align = align;
        s.globalMotion = align ? Toggle::Off : Toggle::On;
        const PreparedSequence prepared = prepareSequence(set, s);
        REQUIRE(prepared.sequences.size() == 2);
        for (int f = 0; f < 6; ++f) {
            INFO("align " << align << ", frame " << f);
            CHECK((prepared.frames[6 + f] - prepared.frames[f]).cwiseAbs().maxCoeff() < 1e-9);
        }
    }
}
