// Global motion (docs/method.md section 9): the paper's stated limitation, a sequence that rotates
// as a whole, handled by removing each frame's rigid motion and re-applying it.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include <Eigen/Geometry>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/pipeline/held_out_evaluation.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/frame_reproduction.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

const MeshSequence& bone() {
    return test::dataSequence("dembones-bone");
}

// dembones-bone plus a rotation growing from 0 to 360 degrees about a tilted axis and a drift
// of half the bounding-box diagonal.
MeshSequence withGlobalMotion(const MeshSequence& s) {
    MeshSequence moved = s;
    const Eigen::RowVector3d lo = s.frames[0].colwise().minCoeff(), hi = s.frames[0].colwise().maxCoeff();
    const double diagonal = (hi - lo).norm();
    const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 1.0, 0.2).normalized();
    const Eigen::RowVector3d drift = 0.5 * diagonal * Eigen::RowVector3d(1, 0.5, -0.3).normalized();
    const int F = s.frameCount();
    for (int f = 0; f < F; ++f) {
        const double t = double(f) / (F - 1);
        const Eigen::Matrix3d R = Eigen::AngleAxisd(2 * M_PI * t, axis).toRotationMatrix();
        const Eigen::RowVector3d c = s.frames[f].colwise().mean();
        const Eigen::RowVector3d shift = c + t * drift;
        moved.frames[f] = ((s.frames[f].rowwise() - c) * R.transpose()).rowwise() + shift;
    }
    return moved;
}

EvaluationRow evaluateOne(const MeshSequence& s, Toggle globalMotion) {
    EvaluationSettings e;
    e.trainEvery = 10;
    e.componentCounts = {10};
    e.methods = {Method::DeformationGradient};
    e.base.globalMotion = globalMotion;
    return evaluateHeldOut(s, e).at(0);
}

}  // namespace

TEST_CASE("global motion: a rotating, drifting bone is decomposed as well as the still one", "[global-motion][slow]") {
    const MeshSequence moved = withGlobalMotion(bone());
    const EvaluationRow still = evaluateOne(bone(), Toggle::On);
    const EvaluationRow on = evaluateOne(moved, Toggle::On);
    const EvaluationRow off = evaluateOne(moved, Toggle::Off);
    std::printf("dembones-bone K=10 held-out, E_rms / STED: without added motion %.4f / %.5f; with 360 deg rotation "
                "+ drift, global motion on %.4f / %.5f, off %.4f / %.5f\n",
                still.erms, still.sted, on.erms, on.sted, off.erms, off.sted);
    CHECK(std::abs(on.erms - still.erms) <= 0.1 * still.erms);
    CHECK(std::abs(on.sted - still.sted) <= 0.1 * still.sted);
    CHECK(off.erms >= 2 * on.erms);
}

TEST_CASE("global motion: frames are reproduced in the input placement", "[global-motion][slow]") {
    MeshSequence s = withGlobalMotion(bone());
    s.frames.resize(40);
    s.frameNames.resize(40);
    DecompositionSettings settings;
    settings.solver.components = 20;
    const Decomposition d = decompose(s, settings);
    REQUIRE(d.globalMotionApplied);
    REQUIRE(d.frameMotions.size() == 40);
    const PoseModel model(d);
    const double diagonal = (s.frames[0].colwise().maxCoeff() - s.frames[0].colwise().minCoeff()).norm();
    // The last frame has turned by almost 360 degrees and drifted: it must still be reproduced
    // where it was, to a fraction of the diagonal.
    for (int f : {0, 20, 39}) {
        const double centroidOffset = (reproduceFrame(model, f).colwise().mean() - s.frames[f].colwise().mean()).norm();
        CHECK(centroidOffset < 1e-6 * diagonal);
        CHECK((reproduceFrame(model, f) - s.frames[f]).rowwise().norm().mean() < 0.05 * diagonal);
    }
}

namespace {

// A 3 x 0.3 x 0.3 bar over 12 frames, each frame bent by `bend(x, t)` (a rotation about the y
// axis through a point of the bar) and then moved by a rotation growing to 40 degrees.
MeshSequence bentBars(const std::function<Positions(const Positions&, double)>& bend, std::vector<Eigen::Matrix3d>* moves) {
    const TriangleMesh bar = test::box(3, 0.3, 0.3, 30, 3, 3);
    MeshSequence s;
    s.faces = bar.faces;
    for (int f = 0; f < 12; ++f) {
        const double t = f / 11.0;
        const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7 * t, Eigen::Vector3d(0.2, 1.0, 0.4).normalized()).toRotationMatrix();
        moves->push_back(R);
        s.frames.push_back(bend(bar.vertices, t) * R.transpose());
        s.frameNames.push_back("bar " + std::to_string(f));
    }
    return s;
}

Positions hinge(const Positions& rest, double at, double angleBelow, double angleAbove) {
    Positions x = rest;
    const Eigen::Vector3d pivot(at, 0.15, 0.15);
    for (Eigen::Index v = 0; v < rest.rows(); ++v) {
        const double angle = rest(v, 0) < at ? angleBelow : angleAbove;
        x.row(v) = (Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()) * (rest.row(v).transpose() - pivot) + pivot).transpose();
    }
    return x;
}

// Skinned rather than hinged: every cross-section turns by its own angle, growing with x (a
// smooth bend with no rigid part, as a skinned limb; curved more towards the tip).
Positions smoothBend(const Positions& rest, double angle) {
    Positions x = rest;
    const Eigen::Vector3d pivot(1.5, 0.15, -1.0);
    for (Eigen::Index v = 0; v < rest.rows(); ++v) {
        const double s = rest(v, 0) / 3.0;
        const double a = angle * (s + s * s);
        x.row(v) = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) * (rest.row(v).transpose() - pivot) + pivot).transpose();
    }
    return x;
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return Eigen::AngleAxisd(a * b.transpose()).angle(); }

}  // namespace

TEST_CASE("global motion: the dominant part's motion is removed only when there is a dominant part", "[global-motion]") {
    DecompositionSettings s;  // dg, global motion auto, dominant-part fit
    s.globalMotion = Toggle::On;
    SECTION("a trunk (two thirds of the bar) with a bending limb: the trunk's motion") {
        std::vector<Eigen::Matrix3d> moves;
        const MeshSequence seq = bentBars([](const Positions& r, double t) { return hinge(r, 2.0, 0.0, 1.2 * t); }, &moves);
        const PreparedSequence p = prepareSequence(seq, s);
        REQUIRE(p.frameMotions.size() == 12);
        for (int f = 0; f < 12; ++f) {
            // frameMotions map the frame onto frame 0: their rotation undoes the move.
            INFO("frame " << f);
            CHECK(angleBetween(p.frameMotions[f].rotation.transpose(), moves[f] * moves[0].transpose()) < 1e-3);
        }
    }
    SECTION("a smooth bend with no rigid part: the whole-mesh fit") {
        std::vector<Eigen::Matrix3d> moves;
        const MeshSequence seq = bentBars([](const Positions& r, double t) { return smoothBend(r, 0.8 * t); }, &moves);
        const PreparedSequence p = prepareSequence(seq, s);
        REQUIRE(p.frameMotions.size() == 12);
        double dominantOff = 0;
        for (int f = 0; f < 12; ++f) {
            INFO("frame " << f);
            CHECK(angleBetween(p.frameMotions[f].rotation, kabsch(seq.frames[f], seq.frames[0]).rotation) < 1e-9);
            dominantOff = std::max(dominantOff, angleBetween(dominantRigidMotion(seq.frames[f], seq.frames[0]).rotation,
                                                             kabsch(seq.frames[f], seq.frames[0]).rotation));
        }
        // The dominant fit alone would settle on some stretch of the bar.
        INFO("dominant fit off the whole-mesh fit by up to " << dominantOff << " rad");
        CHECK(dominantOff > 0.05);
    }
}
