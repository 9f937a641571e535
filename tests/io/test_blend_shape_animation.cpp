// A decomposition as blend shapes with animated weights and node motion
// (io/blend_shape_animation.h), what the glTF export writes.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "sparsedg/core/errors.h"
#include "sparsedg/evaluation/metrics.h"
#include "sparsedg/io/blend_shape_animation.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/frame_reproduction.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/pose/pose_model.h"
#include "../support.h"

using namespace sdg;

namespace {

// A bending tube that also turns and slides, so that frames carry a rigid motion.
const MeshSequence& movingTube() {
    static const MeshSequence s = [] {
        MeshSequence t = test::articulatedTube(8, 12, 20);
        for (int f = 0; f < t.frameCount(); ++f) {
            const Eigen::Matrix3d R = Eigen::AngleAxisd(0.15 * f, Eigen::Vector3d(0.2, 1.0, 0.3).normalized()).toRotationMatrix();
            Positions& x = t.frames[static_cast<size_t>(f)];
            x = ((x * R.transpose()).rowwise() + Eigen::RowVector3d(0.05 * f, 0.0, -0.03 * f)).eval();
        }
        return t;
    }();
    return s;
}

Decomposition decomposeTube(Method method, bool align, Toggle globalMotion) {
    DecompositionSettings s;
    s.method = method;
    s.solver.components = 4;
    s.solver.iterations = 8;
    s.solver.tolerance = 0;
    s.align = align;
    s.globalMotion = globalMotion;
    return decompose(movingTube(), s);
}

double worstDistance(const Positions& a, const Positions& b) { return (a - b).rowwise().norm().maxCoeff(); }

double diagonal(const Decomposition& d) {
    const Positions rest = d.normalization.toInput(d.reference);
    return (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
}

}  // namespace

TEST_CASE("vertex components as blend shapes reproduce the frame rule exactly, with and without frame motions") {
    for (const bool align : {false, true}) {
        INFO("align " << align);
        const Decomposition d = decomposeTube(Method::Vertex, align, Toggle::Off);
        REQUIRE(hasFrameMotions(d) == align);
        const PoseModel model(d);
        const BlendShapeAnimation a = componentBlendShapes(model, 30.0);
        CHECK(a.exact);
        CHECK(a.framesPerSecond == 30.0);
        REQUIRE(a.targetCount() == d.componentCount());
        CHECK(a.targets[3].name == "component_03");
        CHECK(a.motions.empty() == !align);  // no motion: no node animation at all
        // The targets are the components in input units.
        const Eigen::RowVectorXd c1 = d.solution.components.row(1);
        CHECK(worstDistance(a.targets[1].delta, Eigen::Map<const Positions>(c1.data(), d.reference.rows(), 3) * d.normalization.scale) < 1e-12);
        double worst = 0;
        for (int f = 0; f < d.frameCount(); ++f) worst = std::max(worst, worstDistance(a.frame(f), reproduceFrame(model, f)));
        CHECK(worst < 1e-10 * diagonal(d));
        CHECK(a.linearisationErms < 1e-9);
    }
}

TEST_CASE("deformation-gradient components: targets are edited poses at weight 1, frames a rigidly placed linear blend") {
    const Decomposition d = decomposeTube(Method::DeformationGradient, false, Toggle::On);
    REQUIRE(hasFrameMotions(d));
    const PoseModel model(d);
    const BlendShapeAnimation a = componentBlendShapes(model, kDefaultFramesPerSecond);
    CHECK_FALSE(a.exact);
    REQUIRE(a.motions.size() == static_cast<size_t>(d.frameCount()));
    const Positions rest = d.normalization.toInput(d.reference);
    for (int k = 0; k < d.componentCount(); ++k) {
        Eigen::VectorXd w = Eigen::VectorXd::Zero(d.componentCount());
        w(k) = 1.0;
        CHECK(worstDistance(a.targets[static_cast<size_t>(k)].delta, model.pose(w) - rest) < 1e-12);
    }
    // Written out here: the blend of the frame's weights, its centroid moved onto the aligned
    // reconstruction's, then the stored motion undone.
    std::vector<Positions> truth, blended;
    for (int f = 0; f < d.frameCount(); ++f) {
        Positions blend = rest;
        for (int k = 0; k < d.componentCount(); ++k) blend += d.solution.weights(f, k) * a.targets[static_cast<size_t>(k)].delta;
        const Positions aligned = d.normalization.toInput(reproduceFrameNormalised(model, f));
        blend.rowwise() += aligned.colwise().mean() - blend.colwise().mean();
        const Positions expected = d.frameMotions[static_cast<size_t>(f)].applyInverse(blend);
        CHECK(worstDistance(a.frame(f), expected) < 1e-10 * diagonal(d));
        // The motion is rigid: a rotation and a translation.
        const Eigen::Matrix3d& R = a.motions[static_cast<size_t>(f)].rotation;
        CHECK((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
        CHECK(R.determinant() == Approx(1.0));
        truth.push_back(reproduceFrame(model, f) / d.normalization.scale);
        blended.push_back(a.frame(f) / d.normalization.scale);
    }
    // The linearisation's cost, in evaluate's units, and it is not zero on a bending tube.
    CHECK(a.linearisationErms == Approx(ermsError(truth, blended)).epsilon(1e-12));
    CHECK(a.linearisationErms > 0.01);
    CHECK(a.description.find("linearis") != std::string::npos);
}

TEST_CASE("frames as blend shapes: one stepped target per frame, each frame exact") {
    const Decomposition d = decomposeTube(Method::DeformationGradient, false, Toggle::On);
    const PoseModel model(d);
    const BlendShapeAnimation a = frameBlendShapes(model, 25.0);
    CHECK(a.exact);
    CHECK(a.steppedWeights);
    CHECK(a.motions.empty());
    REQUIRE(a.targetCount() == d.frameCount());
    CHECK(a.targets[5].name == "frame_0005");
    for (int f = 0; f < d.frameCount(); ++f) {
        CHECK(a.weights.row(f).sum() == 1.0);
        CHECK(a.weights(f, f) == 1.0);
        CHECK(worstDistance(a.frame(f), reproduceFrame(model, f)) < 1e-12 * diagonal(d));
    }
    CHECK_THROWS_AS(frameBlendShapes(model, 0.0), ParameterError);
}

TEST_CASE("named poses as blend shapes (the studio's pose library)") {
    const Decomposition d = decomposeTube(Method::DeformationGradient, false, Toggle::On);
    const PoseModel model(d);
    Eigen::VectorXd smile = Eigen::VectorXd::Zero(d.componentCount()), frown = smile;
    smile(0) = 0.7;
    frown(1) = 1.0;
    frown(2) = -0.4;
    const BlendShapeAnimation a = poseBlendShapes(model, {{"smile", smile}, {"frown", frown}});
    REQUIRE(a.targetCount() == 2);
    CHECK(a.targets[0].name == "smile");
    CHECK(a.targets[1].name == "frown");
    CHECK(worstDistance(a.rest + a.targets[1].delta, model.pose(frown)) < 1e-12);
    CHECK(a.frameCount() == 1);
    CHECK(a.weights.isZero());
    CHECK_THROWS_AS(poseBlendShapes(model, {{"short", Eigen::VectorXd::Zero(2)}}), ParameterError);
}

TEST_CASE("named edited poses as blend shapes: a pose's local edits are in its target") {
    const Decomposition d = decomposeTube(Method::Vertex, false, Toggle::On);
    const PoseModel model(d);
    const LocalEditor editor(model);
    EditedPose plain{Eigen::VectorXd::Constant(d.componentCount(), 0.3), {}};
    const Positions x = editor.pose(plain);
    VertexTargets target;
    target.vertices = {0};
    target.positions = x.row(0) + Eigen::RowVector3d(0.05 * diagonal(d), 0, 0);
    EditedPose edited = plain;
    edited.edits.push_back(editor.fit(target, plain, kDragFalloff, handleFitOptions()).edit);
    const BlendShapeAnimation a = poseBlendShapes(model, std::vector<std::pair<std::string, EditedPose>>{{"plain", plain}, {"edited", edited}});
    REQUIRE(a.targetCount() == 2);
    CHECK(worstDistance(a.rest + a.targets[0].delta, model.pose(plain.weights)) < 1e-12);
    CHECK(worstDistance(a.rest + a.targets[1].delta, editor.pose(edited)) < 1e-12);
    CHECK(worstDistance(a.rest + a.targets[1].delta, a.rest + a.targets[0].delta) > 0.01 * diagonal(d));
}

TEST_CASE("a target whose weights go below 0 becomes itself and its negation, the blend unchanged") {
    const TriangleMesh grid = test::grid(2.0, 1.0, 3, 2);
    BlendShapeAnimation a;
    a.faces = grid.faces;
    a.rest = grid.vertices;
    const Eigen::Index V = a.rest.rows();
    Positions up = Positions::Zero(V, 3), side = Positions::Zero(V, 3), twist = Positions::Zero(V, 3);
    up.col(2) = Eigen::VectorXd::LinSpaced(V, 0.0, 1.0);
    side.col(0) = Eigen::VectorXd::LinSpaced(V, -0.5, 0.25);
    twist.col(1) = Eigen::VectorXd::LinSpaced(V, 0.3, -0.7);
    a.targets = {{"up", up}, {"side", side}, {"twist", twist}};
    a.weights.resize(3, 3);
    a.weights << 0.0, 0.3, -1.0,   //
        0.5, -0.6, -0.2,           //
        1.0, 0.2, 0.0;
    BlendShapeAnimation split = a;
    splitNegativeWeights(split);
    REQUIRE(split.targetCount() == 5);
    CHECK(split.negativeTargetCount() == 2);
    CHECK(split.targets[0].name == "up");  // never below 0: one target, in place
    CHECK(split.targets[0].negativeOf == -1);
    CHECK(split.targets[1].negativeOf == -1);
    CHECK(split.targets[3].name == "side (negative)");
    CHECK(split.targets[3].negativeOf == 1);
    CHECK(split.targets[4].name == "twist (negative)");
    CHECK(split.targets[4].negativeOf == 2);
    CHECK(worstDistance(split.targets[4].delta, -twist) == 0.0);
    CHECK(split.weights.minCoeff() >= 0.0);
    CHECK(split.weights.col(0) == a.weights.col(0));
    CHECK(split.weights(1, 1) == 0.0);
    CHECK(split.weights(1, 3) == 0.6);
    CHECK(split.weights(0, 1) == 0.3);
    CHECK(split.weights(0, 3) == 0.0);
    // The same blend at every frame, and between frames as a viewer interpolates the weights.
    const auto blendOf = [](const BlendShapeAnimation& b, const Eigen::RowVectorXd& w) {
        Positions p = b.rest;
        for (int k = 0; k < b.targetCount(); ++k) p += w(k) * b.targets[static_cast<size_t>(k)].delta;
        return p;
    };
    for (int f = 0; f < 3; ++f) {
        CHECK(worstDistance(split.blend(f), a.blend(f)) < 1e-15);
        if (f == 2) break;
        for (const double t : {0.25, 0.5, 0.8}) {
            const Eigen::RowVectorXd original = (1 - t) * a.weights.row(f) + t * a.weights.row(f + 1);
            const Eigen::RowVectorXd lerped = (1 - t) * split.weights.row(f) + t * split.weights.row(f + 1);
            CHECK(worstDistance(blendOf(split, lerped), blendOf(a, original)) < 1e-15);
        }
    }
    // Nothing left to split.
    BlendShapeAnimation again = split;
    splitNegativeWeights(again);
    CHECK(again.targetCount() == 5);
}

TEST_CASE("signed components as blend shapes, both methods: negatives split, frames and E_rms as without the split") {
    for (const Method method : {Method::DeformationGradient, Method::Vertex}) {
        INFO("method " << (method == Method::Vertex ? "vertex" : "dg"));
        DecompositionSettings s;
        s.method = method;
        s.solver.components = 4;
        s.solver.iterations = 8;
        s.solver.tolerance = 0;
        s.solver.constraint = WeightConstraint::Signed;
        s.globalMotion = Toggle::On;
        const Decomposition d = decompose(movingTube(), s);
        const PoseModel model(d);
        const int K = d.componentCount();
        std::vector<int> negativeComponents;
        for (int k = 0; k < K; ++k)
            if (d.solution.weights.col(k).minCoeff() < 0) negativeComponents.push_back(k);
        REQUIRE(!negativeComponents.empty());
        const BlendShapeAnimation a = componentBlendShapes(model, kDefaultFramesPerSecond);
        REQUIRE(a.targetCount() == K + static_cast<int>(negativeComponents.size()));
        CHECK(a.weights.minCoeff() >= 0.0);
        for (size_t i = 0; i < negativeComponents.size(); ++i) {
            const BlendShape& negative = a.targets[static_cast<size_t>(K) + i];
            CHECK(negative.negativeOf == negativeComponents[i]);
            CHECK(negative.name == a.targets[static_cast<size_t>(negativeComponents[i])].name + " (negative)");
        }
        CHECK(a.description.find("(negative)") != std::string::npos);
        // The same animation with the K signed targets alone: the same frames and E_rms.
        BlendShapeAnimation unsplit = a;
        unsplit.targets.resize(static_cast<size_t>(K));
        unsplit.weights = d.solution.weights;
        double worst = 0;
        for (int f = 0; f < d.frameCount(); ++f) worst = std::max(worst, worstDistance(a.frame(f), unsplit.frame(f)));
        CHECK(worst < 1e-12 * diagonal(d));
        CHECK(a.linearisationErms == Approx(blendErms(unsplit, reproduceFrames(model), d.normalization)).epsilon(1e-9).margin(1e-12));
        if (method == Method::Vertex) CHECK(a.linearisationErms < 1e-9);
    }
}
