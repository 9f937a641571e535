// Global motion (docs/method.md section 9): the paper's stated limitation, a sequence that rotates
// as a whole, handled by removing each frame's rigid motion and re-applying it.
#include <catch2/catch.hpp>

#include <cmath>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/evaluation/evaluation.h"
#include "sparsedg/model/pose_model.h"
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
        const double centroidOffset = (model.frame(f).colwise().mean() - s.frames[f].colwise().mean()).norm();
        CHECK(centroidOffset < 1e-6 * diagonal);
        CHECK((model.frame(f) - s.frames[f]).rowwise().norm().mean() < 0.05 * diagonal);
    }
}
